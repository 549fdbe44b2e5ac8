// RobSim Studio's picking: an ID buffer (faces, edges, path points and the move gizmo drawn in id colours
// offscreen) read under the cursor, and the shader the studio also draws its thick highlight lines with.
// It defines one global, RobSimPick, for studio.js.
"use strict";
const RobSimPick = (function () {
  const { program } = RobSimGL;
  const PICK_PX = 5;  // how far (CSS px) from the cursor an edge or a point is still picked
  const ID_VS = `#version 300 es
in vec3 aPos; in vec3 aCol;
uniform mat4 uViewProj; uniform float uPointSize; uniform float uLift; uniform vec2 uOffset;
out vec3 vC;
void main() {
  vC = aCol; gl_Position = uViewProj * vec4(aPos, 1.0); gl_PointSize = uPointSize;
  gl_Position.z -= uLift * gl_Position.w; gl_Position.xy += uOffset * gl_Position.w;
}`;
  const ID_FS = `#version 300 es
precision highp float;
in vec3 vC; out vec4 outColor;
void main() { outColor = vec4(vC, 1.0); }`;
  const GIZMO = 250;  // id types 250..252: the move gizmo's x, y, z arrows
  const code = (type, id) => [(id & 255) / 255, ((id >> 8) & 255) / 255, type / 255];

  // Two id targets: layer 0 holds the faces and edges, layer 1 the faces (for depth) and the path points, so
  // that points lying on an edge (a path along it) do not hide the edge from the pick.
  class Picker {
    constructor(R) {
      this.R = R; const gl = R.gl;
      this.prog = program(gl, ID_VS, ID_FS);
      this.targets = [0, 1].map(() => ({ fbo: gl.createFramebuffer(), color: gl.createRenderbuffer(), depth: gl.createRenderbuffer() }));
      this.items = []; this.w = 0; this.h = 0; this.dirty = true;
    }
    vao(P, C) {
      const gl = this.R.gl, vao = gl.createVertexArray(), buffers = {};
      gl.bindVertexArray(vao);
      for (const [name, data] of [["aPos", P], ["aCol", C]]) {
        const b = gl.createBuffer(), loc = gl.getAttribLocation(this.prog.p, name);
        gl.bindBuffer(gl.ARRAY_BUFFER, b);
        gl.bufferData(gl.ARRAY_BUFFER, data, gl.DYNAMIC_DRAW);
        gl.enableVertexAttribArray(loc);
        gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0);
        buffers[name] = b;
      }
      gl.bindVertexArray(null);
      return { vao, buffers, count: P.length / 3 };
    }
    // layers: [0, 1] for the faces, [0] for edges, [1] for path points
    add(P, C, mode, size, lift, layers) {
      const it = { ...this.vao(P, C), mode, size: size || 1, lift: lift || 0, visible: true, layers };
      this.items.push(it);
      return it;
    }
    size() {
      const gl = this.R.gl, c = this.R.canvas;
      if (c.width === this.w && c.height === this.h) return;
      this.w = c.width; this.h = c.height;
      for (const t of this.targets) {
        gl.bindRenderbuffer(gl.RENDERBUFFER, t.color);
        gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, this.w, this.h);
        gl.bindRenderbuffer(gl.RENDERBUFFER, t.depth);
        gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, this.w, this.h);
        gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbo);
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, t.color);
        gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, t.depth);
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      this.dirty = true;
    }
    render() {
      const gl = this.R.gl;
      this.size();
      if (!this.dirty || !this.R.VP) return;
      gl.useProgram(this.prog.p);
      gl.uniformMatrix4fv(this.prog.u.uViewProj, false, this.R.VP);
      gl.uniform2f(this.prog.u.uOffset, 0, 0);
      gl.clearColor(0, 0, 0, 0);
      this.targets.forEach((t, layer) => {
        gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbo);
        gl.viewport(0, 0, this.w, this.h);
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
        for (const it of this.items) {
          if (!it.visible || !it.layers.includes(layer)) continue;
          gl.uniform1f(this.prog.u.uPointSize, it.size);
          gl.uniform1f(this.prog.u.uLift, it.lift);
          gl.bindVertexArray(it.vao);
          if (it.always) gl.depthFunc(gl.ALWAYS);
          gl.drawArrays(it.mode, 0, it.count);
          if (it.always) gl.depthFunc(gl.LESS);
        }
      });
      gl.bindVertexArray(null);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.clearColor(0.965, 0.97, 0.975, 1);
      this.dirty = false;
    }
    read(layer, px, py, r) {
      const gl = this.R.gl, n = 2 * r + 1, buf = new Uint8Array(n * n * 4);
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.targets[layer].fbo);
      gl.readPixels(px - r, py - r, n, n, gl.RGBA, gl.UNSIGNED_BYTE, buf);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      return buf;
    }
    // what lies under canvas pixel (x, y) (CSS px): the face at it, the nearest edge and path point within PICK_PX
    at(x, y) {
      this.render();
      const dpr = this.R.canvas.width / this.R.canvas.clientWidth, r = Math.ceil(PICK_PX * dpr), n = 2 * r + 1;
      const px = Math.round(x * dpr), py = this.h - 1 - Math.round(y * dpr);
      const out = { face: null, edge: null, point: null, gizmo: null }, best = { edge: Infinity, point: Infinity, gizmo: Infinity };
      for (const layer of [0, 1]) {
        const buf = this.read(layer, px, py, r);
        for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
          const o = (j * n + i) * 4, type = buf[o + 2], id = buf[o] + 256 * buf[o + 1], d = Math.hypot(i - r, j - r);
          if (!buf[o + 3] || type === 0) continue;
          if (layer === 0 && i === r && j === r && type === 1) out.face = id;
          if (layer === 0 && type === 2 && d < best.edge) { best.edge = d; out.edge = id; }
          if (layer === 0 && type >= GIZMO && d < best.gizmo) { best.gizmo = d; out.gizmo = type - GIZMO; }
          if (layer === 1 && type >= 3 && d < best.point) { best.point = d; out.point = { path: type - 3, k: id }; }
        }
      }
      return out;
    }
  }

  return { Picker, code, GIZMO };
})();
