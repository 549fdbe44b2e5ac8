"""IK side by side (issue 15): the closed form fitted to a URDF, the compiled numeric IK seeded near
the answer (path following) and cold (multi-start), and roboticstoolbox's C++ ``ik_LM`` on the
same poses.

Robots: the ROS-Industrial ABB IRB 2400 xacro (tests/data/ros_industrial), as it is (a closed form
is found) and with its J6 axis moved 20 mm off the wrist centre (no closed form: the numeric chain).
Poses: FK of 5,000 random joint sets inside the limits; near seeds are those joints plus N(0, 0.05 rad).
A solve counts when the flange is within 1e-9 m and 1e-9 rad of the target and inside the limits.

The peer runs in its own interpreter (``--peer-python``, default ``.venv-peer/bin/python`` beside
this repository: ``python3 -m venv .venv-peer && .venv-peer/bin/pip install roboticstoolbox-python``);
it is not a RobSim dependency. Without it the peer column is skipped and said so. The chain is
given to it as an ETS (the same constant transforms and joint axes), ``ik_LM`` (Chan's method,
ilimit 30, slimit 100, joint limits on) once per pose in a Python loop, at the tolerance that
reaches 1e-9 m (``tol = 5e-19`` on its 0.5 e^T W e) and at its default (1e-6).
One core: run with ``NUMBA_NUM_THREADS=1`` (the kernels are serial anyway).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
XACRO = ROOT / "tests" / "data" / "ros_industrial" / "abb_irb2400_support" / "urdf" / "irb2400.xacro"
N_POSES = 5000
PEER_POSES = 1000


def _ok(r, q: np.ndarray, X: np.ndarray) -> np.ndarray:  # noqa: ANN001
    """(N,) the solves that reach the target within 1e-9 m / 1e-9 rad inside the limits."""
    good = np.isfinite(q).all(axis=-1)
    out = np.zeros(q.shape[0], dtype=bool)
    if good.any():
        Y = r.fk(q[good])
        dp = np.linalg.norm(Y[:, :3, 3] - X[good, :3, 3], axis=-1)
        dR = np.abs(Y[:, :3, :3] - X[good, :3, :3]).max(axis=(-1, -2))
        out[good] = (dp < 1e-9) & (dR < 1e-9) & r.within_limits(q[good])
    return out


def _timed(f, *args, repeat: int = 3, **kw):  # noqa: ANN001, ANN202
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = f(*args, **kw)
        best = min(best, time.perf_counter() - t)
    return best, out


def _robots(tmp: Path):  # noqa: ANN202
    from robsim import robots
    from robsim.robots.description import expand

    text = expand(XACRO)
    off = tmp / "irb2400_j6_off.urdf"
    off.write_text(text.replace('xyz="0.085 0 0"', 'xyz="0.085 0.02 0"'))
    closed = robots.load(XACRO, require_meshes=False)
    chain = robots.load(off, require_meshes=False)
    assert closed.kind == "opw" and chain.kind == "chain"
    return closed, chain


def _ets_spec(chain) -> dict:  # noqa: ANN001
    """The chain as plain data for the peer: per joint the constant transform before it and its axis."""
    from robsim.robots.chain.lm import pack

    pre, axis, _, tail = pack(chain)
    return {"pre": pre.tolist(), "axis": axis.tolist(), "tail": tail.tolist()}


def _peer(peer_python: str, chain, X: np.ndarray, near: np.ndarray, limits: np.ndarray) -> dict | None:  # noqa: ANN001
    if not Path(peer_python).is_file():
        print(f"peer: skipped, no interpreter at {peer_python} (see this script's docstring to make one)")
        return None
    with tempfile.TemporaryDirectory() as d:
        inp = Path(d) / "in.npz"
        np.savez(inp, X=X, near=near, limits=limits, spec=json.dumps(_ets_spec(chain)))
        run = subprocess.run([peer_python, __file__, "--peer", str(inp)], capture_output=True, text=True, timeout=3600)
    if run.returncode != 0:
        last = (run.stderr.strip().splitlines() or ["no output"])[-1]
        print(f"peer: skipped, it did not run there ({last})")
        return None
    return json.loads(run.stdout.strip().splitlines()[-1])


def _peer_main(path: str) -> None:
    """Runs in the peer's interpreter: no RobSim import."""
    import roboticstoolbox as rtb
    import spatialmath as sm

    d = np.load(path)
    spec = json.loads(str(d["spec"]))
    ets = rtb.ETS()
    for T, a in zip(spec["pre"], spec["axis"], strict=True):
        ets *= rtb.ET.SE3(sm.SE3(np.array(T), check=False))
        k = int(np.argmax(np.abs(a)))
        if abs(abs(a[k]) - 1.0) > 1e-12:
            raise SystemExit("the peer takes joint axes along x, y or z only")
        ets *= (rtb.ET.Rx, rtb.ET.Ry, rtb.ET.Rz)[k](flip=a[k] < 0)
    ets *= rtb.ET.SE3(sm.SE3(np.array(spec["tail"]), check=False))
    ets.qlim = np.asarray(d["limits"]).T
    X, near = np.asarray(d["X"]), np.asarray(d["near"])
    out: dict[str, list] = {}
    for name, tol, seeds in (("near", 5e-19, near), ("cold", 5e-19, None), ("cold_default_tol", 1e-6, None)):
        q = np.full((X.shape[0], near.shape[1]), np.nan)
        t = time.perf_counter()
        for i in range(X.shape[0]):
            sol = ets.ik_LM(X[i], q0=None if seeds is None else seeds[i], ilimit=30, slimit=100, tol=tol,
                            joint_limits=True)
            if sol.success:
                q[i] = sol.q
        out[name] = [time.perf_counter() - t, q.tolist()]
    print(json.dumps(out))


def main() -> int:
    sys.path.insert(0, str(HERE))
    from _targets import Scorecard

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--peer-python", default=str(ROOT / ".venv-peer" / "bin" / "python"))
    args = ap.parse_args()
    card = Scorecard(__file__)
    with tempfile.TemporaryDirectory() as d:
        closed, chain = _robots(Path(d))
    q = chain.random_joints(N_POSES, seed=1, span=np.pi)
    rng = np.random.default_rng(2)
    near = q + rng.normal(0.0, 0.05, q.shape)
    lim = chain.joint_limits
    X = chain.fk(q)
    kin = chain.kin
    kin.solve_near(X[:4], near=near[:4], limits=lim)  # compile
    closed.ik(X[:4])

    from robsim import robots

    builtin = robots.load("abb_irb2400_10")
    qb = closed.random_joints(100_000, seed=3)
    Xb = closed.fk(qb)
    t, _ = _timed(closed.ik, Xb)
    t_lib, _ = _timed(builtin.ik, Xb)
    card.add("closed_form_vs_builtin", t_lib / t, f"{100_000 / t:,.0f} vs {100_000 / t_lib:,.0f} poses/s")
    t_near, qn = _timed(kin.solve_near, X, near=near, limits=lim)
    ok_near = _ok(chain, qn, X)
    card.add("near_seeded", N_POSES / t_near, f"J6 20 mm off, success {ok_near.mean():.2%}")
    t_cold, qc = _timed(kin.solve_near, X, limits=lim, repeat=1)
    ok_cold = _ok(chain, qc, X)
    print(f"closed form (OPW fitted):  {100_000 / t:12,.0f} poses/s (all 8 branches; built-in entry "
          f"{100_000 / t_lib:,.0f})")
    print(f"numeric, near seeds:       {N_POSES / t_near:12,.0f} poses/s, success {ok_near.mean():.2%}")
    print(f"numeric, cold multi-start: {N_POSES / t_cold:12,.0f} poses/s, success {ok_cold.mean():.2%}")

    peer = _peer(args.peer_python, kin.chain, X[:PEER_POSES], near[:PEER_POSES], lim)
    if peer is not None:
        ours = {"near": (t_near, ok_near), "cold": (t_cold, ok_cold)}
        for name, (dt, qp) in peer.items():
            ok_p = _ok(chain, np.asarray(qp), X[:PEER_POSES])
            rate = PEER_POSES / dt
            print(f"peer rtb ik_LM, {name:17s}{rate:12,.0f} poses/s, success at 1e-9 m: {ok_p.mean():.2%}")
            if name in ours:
                t_ours, ok_all = ours[name]
                ok_ours = ok_all[:PEER_POSES]  # the same poses
                card.add(f"vs_peer_{name}", (N_POSES / t_ours) / rate, f"speed ratio, success {ok_ours.mean():.2%} "
                                                                        f"vs {ok_p.mean():.2%}")
                card.add(f"success_minus_peer_{name}", 100.0 * (ok_ours.mean() - ok_p.mean()))
    return card.finish()


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--peer":
        _peer_main(sys.argv[2])
    else:
        raise SystemExit(main())
