"""Collision-check speed: full robot (6 links + tool) against a 100,000-triangle workpiece and two fixtures.

Run: ``OMP_NUM_THREADS=1 PYTHONPATH=src python benchmarks/bench_collision.py`` (one core).

States are realistic for a job: the TCP over a wavy open surface (100,352 triangles, not
watertight), the tool along the surface normal, either approaching (TCP 5..50 mm above the
surface, everything checked with near-miss reporting at 10 mm) or working it (TCP on the surface,
process states: the tool tip within the contact zone may touch). Prints states per second for
``check`` (clearances exact below 10 mm) and ``is_free`` with the tool modelled as capsules
(closed-form distances to the mesh) and, for comparison, as cylinders (coal GJK near the mesh),
the time to check a raster job (process rows joined by approach and retract moves) at 2 mm /
1 degree, the roadmap build and query times, and the time to check the demo job's trajectory.
Target (issue 7, ``targets.yaml``): ``check`` and ``is_free`` at least 20,000 states/s with the
capsule tool, approaching and working; exit 1 when one is missed.
"""

from __future__ import annotations

import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import robsim.robots as robots  # noqa: E402
from _targets import Scorecard  # noqa: E402
from robsim.collision import CollisionWorld, Obstacle, Tool  # noqa: E402
from robsim.motion.roadmap import Roadmap, plan_transition  # noqa: E402
from robsim.robots.geometry import Shape  # noqa: E402
from robsim.spatial import pose, rot_y, transl  # noqa: E402

PLATE_X, PLATE_Z, HALF = 0.95, 0.35, 0.3


def surface(n: int = 225) -> tuple[np.ndarray, np.ndarray]:
    """A wavy 0.6 m x 0.6 m sheet in the world frame: (V, 3), (F, 3) with 2 (n-1)^2 triangles."""
    u = np.linspace(-HALF, HALF, n)
    X, Y = np.meshgrid(u, u, indexing="ij")
    Z = PLATE_Z + 0.03 * np.sin(2 * np.pi * X / 0.3) * np.cos(2 * np.pi * Y / 0.4)
    V = np.stack([PLATE_X + X, Y, Z], axis=-1).reshape(-1, 3)
    i = np.arange(n - 1)
    a = (i[:, None] * n + i[None, :]).reshape(-1)
    F = np.concatenate([np.stack([a, a + n, a + 1], 1), np.stack([a + 1, a + n, a + n + 1], 1)])
    return V, F


def height(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Surface height and unit normal at world (x, y)."""
    X, Y = x - PLATE_X, y
    k1, k2 = 2 * np.pi / 0.3, 2 * np.pi / 0.4
    z = PLATE_Z + 0.03 * np.sin(k1 * X) * np.cos(k2 * Y)
    zx = 0.03 * k1 * np.cos(k1 * X) * np.cos(k2 * Y)
    zy = -0.03 * k2 * np.sin(k1 * X) * np.sin(k2 * Y)
    nrm = np.stack([-zx, -zy, np.ones_like(z)], -1)
    return z, nrm / np.linalg.norm(nrm, axis=-1, keepdims=True)


def tool_states(robot, X_FT, n: int, standoff: tuple[float, float], seed: int) -> np.ndarray:
    """Joint states with the TCP over the surface at a standoff, tool z into the surface."""
    rng = np.random.default_rng(seed)
    x = PLATE_X + rng.uniform(-0.8 * HALF, 0.8 * HALF, n)
    y = rng.uniform(-0.8 * HALF, 0.8 * HALF, n)
    z, nrm = height(x, y)
    h = rng.uniform(*standoff, n)
    zt = -nrm
    xt = np.cross(np.array([0.0, 1.0, 0.0]), zt)
    xt /= np.linalg.norm(xt, axis=-1, keepdims=True)
    R = np.stack([xt, np.cross(zt, xt), zt], axis=-1)
    X_WT = pose(R, np.stack([x, y, z], -1) + h[:, None] * nrm)
    sols = robot.ik(X_WT @ np.linalg.inv(X_FT), near=np.radians([0, 20, 20, 0, 50, 0]))
    ok = np.isfinite(sols).all(-1)
    first = np.argmax(ok, axis=1)
    keep = ok.any(1)
    return sols[np.arange(n), first][keep]


def rate(fn, q, repeat: int = 3) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn(q)
        best = min(best, time.perf_counter() - t0)
    return len(q) / best


def main() -> int:
    card = Scorecard(__file__)
    robot = robots.load("abb_irb2400_10")
    V, F = surface()
    # a spindle and a 10 mm tip as capsules (closed-form distances to meshes), TCP at the tip
    tool = Tool(shapes=[Shape("capsule", p0=(0, 0, 0.03), p1=(0, 0, 0.2), radius=0.03),
                        Shape("capsule", p0=(0, 0, 0.23), p1=(0, 0, 0.295), radius=0.005)],
                X_FT=transl([0, 0, 0.3]), margin=0.001)
    t0 = time.perf_counter()
    world = CollisionWorld(
        robot, tool=tool, workpiece=Obstacle("sheet", mesh=(V, F)),
        fixtures=[Obstacle.box("table", (0.7, 0.7, 0.25), transl([PLATE_X, 0.0, PLATE_Z - 0.18]), margin=0.005),
                  Obstacle.box("clamp", (0.1, 0.05, 0.08), transl([PLATE_X, -HALF - 0.04, PLATE_Z + 0.04]),
                               margin=0.005)])
    print(f"world: {len(F)} workpiece triangles, {len(world.pairs)} checked pairs, built in "
          f"{time.perf_counter() - t0:.2f} s")

    q_app = tool_states(robot, tool.X_FT, 20000, (0.005, 0.05), seed=1)
    q_proc = tool_states(robot, tool.X_FT, 20000, (0.0, 0.0), seed=2)
    for label, q, proc in (("approach (TCP 5-50 mm above)", q_app, False), ("process (tip on the surface)", q_proc, True)):
        res = world.check(q[:2000], process=proc)
        near = np.mean([bool(res.near_misses(i)) for i in range(len(res.clearance))])
        print(f"{label}: {len(q)} states, {100 * res.in_collision.mean():.1f} % colliding, {100 * near:.1f} % near misses")
        for figure, fn in (("check", world.check), ("is_free", world.is_free)):
            states_s = rate(lambda qq, f=fn, p=proc: f(qq, process=p), q)
            print(f"  {figure:8s}: {states_s:10.0f} states/s")
            card.add(figure, states_s, label.split(" (")[0])

    # the same tool as cylinders: near the mesh these go to coal's GJK (exact, slower)
    cyl = Tool(shapes=[Shape("cylinder", p0=(0, 0, 0.085), axis=(0, 0, 1), radius=0.03, length=0.17),
                       Shape("cylinder", p0=(0, 0, 0.2625), axis=(0, 0, 1), radius=0.005, length=0.075)],
               X_FT=tool.X_FT, margin=tool.margin)
    cworld = CollisionWorld(robot, tool=cyl, workpiece=world.obstacles[0], fixtures=world.obstacles[1:])
    for label, q, proc in (("approach", q_app[:5000], False), ("process", q_proc[:5000], True)):
        print(f"cylinder tool, {label}: check {rate(lambda qq, p=proc: cworld.check(qq, process=p), q, 1):10.0f} states/s")

    # a raster job over the sheet: 20 rows of process moves joined by approach moves
    rows = []
    for k, y in enumerate(np.linspace(-0.2, 0.2, 20)):
        xs = np.linspace(PLATE_X - 0.2, PLATE_X + 0.2, 41)[:: 1 if k % 2 == 0 else -1]
        rows.append((xs, np.full_like(xs, y)))
    X_WT = []
    proc = []
    for xs, ys in rows:
        z, nrm = height(xs, ys)
        zt = -nrm
        xt = np.cross(np.array([0.0, 1.0, 0.0]), zt)
        xt /= np.linalg.norm(xt, axis=-1, keepdims=True)
        R = np.stack([xt, np.cross(zt, xt), zt], axis=-1) @ rot_y(np.radians(30.0))  # 30 deg lead, off the wrist singularity
        pts = np.stack([xs, ys, z], -1)
        X_WT.append(pose(R[:1], pts[:1] + 0.05 * nrm[:1]))
        proc.append([False])
        X_WT.append(pose(R, pts))
        proc.append([True] * len(xs))
        X_WT.append(pose(R[-1:], pts[-1:] + 0.05 * nrm[-1:]))
        proc.append([False])
    X_WT = np.concatenate(X_WT)
    proc = np.concatenate(proc)
    X_BF = X_WT @ np.linalg.inv(tool.X_FT)
    q = [np.radians([0.0, 20.0, 20.0, 0.0, 50.0, 0.0])]
    for X in X_BF:  # stay on the branch: the solution nearest the previous sample
        s = robot.ik(X, near=q[-1])
        s = s[np.isfinite(s).all(-1)]
        q.append(s[np.argmin(np.abs(s - q[-1]).max(axis=1))])
    q = np.stack(q[1:])
    seg_len = np.linalg.norm(np.diff(X_WT[:, :3, 3], axis=0), axis=1)
    t = np.concatenate([[0.0], np.cumsum(seg_len / 0.1)])  # 100 mm/s
    t0 = time.perf_counter()
    tc = world.check_trajectory(t, q, process=proc)
    dt = time.perf_counter() - t0
    print(f"raster job: {len(q)} samples, {tc.states_checked} states checked at 2 mm / 1 deg in {dt:.2f} s "
          f"({tc.states_checked / dt:.0f} states/s); ok={tc.ok}, min clearance {tc.min_clearance_m * 1e3:.1f} mm, "
          f"{len(tc.near_misses)} near-miss events")
    for e in tc.collisions[:5]:
        print(f"  collision {e.pair[0]}-{e.pair[1]} at sample {e.sample} (process {bool(proc[e.sample])}), "
              f"depth {e.value_m * 1e3:.1f} mm")

    # roadmap: a pillar across the direct J1 sweep
    pw = CollisionWorld(robot, tool=tool, fixtures=[Obstacle.box("pillar", (0.15, 0.15, 3.0), transl([1.0, 0.0, 1.5]))])
    qs = np.radians([-40.0, 30.0, 0.0, 0.0, 40.0, 0.0])
    qg = np.radians([40.0, 30.0, 0.0, 0.0, 40.0, 0.0])
    t0 = time.perf_counter()
    rm = Roadmap(pw, seed=0)
    t_build = time.perf_counter() - t0
    t0 = time.perf_counter()
    plan = plan_transition(pw, qs, qg, roadmap=rm)
    t_query = time.perf_counter() - t0
    t0 = time.perf_counter()
    plan_transition(pw, qs, qg, roadmap=rm)
    t_again = time.perf_counter() - t0
    print(f"roadmap: {len(rm.nodes)} nodes built in {t_build:.2f} s; query {t_query:.2f} s "
          f"({plan.method}, {len(plan.waypoints)} waypoints, {plan.edge_checks} edge checks), repeated {t_again:.2f} s")

    demo_job()
    return card.finish()


def demo_job() -> None:
    """Check the demo job's whole trajectory."""
    import tempfile
    from pathlib import Path

    from robsim import pipeline

    demo = Path(__file__).resolve().parents[1] / "src" / "robsim" / "data" / "demo" / "cell.yaml"
    with tempfile.TemporaryDirectory() as out:
        job = pipeline.run(demo, out, report=False)
    tr = job.trajectory
    t0 = time.perf_counter()
    world = CollisionWorld.from_cell(job.cell)
    t_build = time.perf_counter() - t0
    t0 = time.perf_counter()
    tc = world.check_trajectory(tr.t, tr.q, process=tr.process, instruction=tr.instruction)
    dt = time.perf_counter() - t0
    print(f"demo job: world built in {t_build:.2f} s; {len(tr.t)} samples, {tc.states_checked} states checked in "
          f"{dt:.2f} s ({tc.states_checked / dt:.0f} states/s); ok={tc.ok}, min clearance "
          f"{tc.min_clearance_m * 1e3:.1f} mm, {len(tc.collisions)} collision and {len(tc.near_misses)} near-miss events")
    for e in tc.collisions[:4]:
        print(f"  collision {e.pair[0]}-{e.pair[1]} {e.t_start:.2f}-{e.t_end:.2f} s "
              f"({tr.segment_names[tr.segment[e.sample]]}), depth {e.value_m * 1e3:.1f} mm")


if __name__ == "__main__":
    raise SystemExit(main())
