"""Joint torques along a trajectory (inverse dynamics) with pinocchio, and an independent check.

The dynamic model is built from the robot's own kinematics, so it matches ``robot.fk`` exactly:
at the zero joint vector the Jacobian gives every joint axis (direction ``omega_j`` and a point
``p_j``, the foot of the common normal with the next axis); each joint becomes a pinocchio
revolute joint about the local Z of a frame on that axis.

Inertial data
-------------
Library robots carry no published link inertias. ``Inertias.estimate`` gives **estimated**
values: every link is a solid cylinder between consecutive axis points with a mass proportional
to its length (arm mass ``120 kg * reach^2``, capped below by 2 kg per link). Torques from
estimated inertias are plausible magnitudes, not datasheet figures; every result says which
kind it used (``DynamicsModel.estimated``). Pass ``inertias=`` with real values (for example
from a URDF) to get real torques. The tool payload (mass and centre of mass in the flange
frame) is added to the last link.

The independent check, :func:`newton_euler`, is a plain batched recursive Newton-Euler
implementation in the base frame (product of exponentials), sharing only the axis and inertia
data with the pinocchio model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from robsim import spatial
from robsim.errors import InputError
from robsim.spatial import FloatArray

if TYPE_CHECKING:
    from robsim.robots.base import Robot

__all__ = ["Inertias", "DynamicsModel", "build_model", "inverse_dynamics", "newton_euler", "torque_check", "Torques"]

GRAVITY = np.array([0.0, 0.0, -9.80665])


@dataclass
class Inertias:
    """Link inertial data at the zero joint vector, in the robot base frame.

    Attributes
    ----------
    mass : (n,) float — kg per moving link.
    com : (n, 3) float — centres of mass, base frame at q = 0, m.
    inertia : (n, 3, 3) float — inertia tensors about the centres of mass, base axes at q = 0, kg m^2.
    estimated : bool — True for the estimate of :meth:`estimate` (no published data).
    source : str
    """

    mass: FloatArray
    com: FloatArray
    inertia: FloatArray
    estimated: bool = True
    source: str = "estimated: solid cylinders between the joint axes, arm mass 120 kg * reach^2"

    @staticmethod
    def estimate(axes_p: FloatArray, axes_w: FloatArray, p_flange: FloatArray, reach: float) -> Inertias:
        """Cylinders from axis point ``p_j`` to ``p_{j+1}`` (the flange for the last link)."""
        n = axes_p.shape[0]
        ends = np.vstack([axes_p[1:], p_flange[None]])
        L = np.linalg.norm(ends - axes_p, axis=1)
        total = 120.0 * reach * reach
        w = np.maximum(L, 0.02)
        mass = np.maximum(total * w / w.sum(), 2.0)
        com = 0.5 * (axes_p + ends)
        inertia = np.empty((n, 3, 3))
        for j in range(n):
            r = 0.04 + 0.08 * min(L[j], 1.0)
            h = max(L[j], 0.05)
            Ia = 0.5 * mass[j] * r * r
            Ip = mass[j] * (3 * r * r + h * h) / 12.0
            d = (ends[j] - axes_p[j]) / L[j] if L[j] > 1e-9 else axes_w[j]
            inertia[j] = Ip * np.eye(3) + (Ia - Ip) * np.outer(d, d)
        return Inertias(mass=mass, com=com, inertia=inertia)


@dataclass
class DynamicsModel:
    """A rigid-body model of a robot (and its payload) for inverse dynamics.

    Attributes
    ----------
    axes_w : (n, 3) — joint axis directions in the base at q = 0 (of the kinematic joints).
    axes_p : (n, 3) — a point on each axis, base frame at q = 0, m.
    inertias : Inertias — link data (payload not included).
    payload_mass : float — kg; payload_com : (3,) — base frame at q = 0, m.
    coupling : (n, n) or None — ``q_kin = coupling @ q`` (Fanuc J2/J3), torques map back with its transpose.
    gravity : (3,) — gravity in the robot base frame, m/s^2.
    model : pinocchio.Model
    X_JF : (4, 4) — flange in the last joint frame (for checks).
    """

    axes_w: FloatArray
    axes_p: FloatArray
    inertias: Inertias
    payload_mass: float
    payload_com: FloatArray
    coupling: FloatArray | None
    gravity: FloatArray
    model: Any = field(repr=False)
    X_JF: FloatArray = field(default_factory=lambda: np.eye(4))
    joint_frames: FloatArray = field(default_factory=lambda: np.zeros((0, 4, 4)))

    @property
    def estimated(self) -> bool:
        """True when the link inertias are estimates, not published data."""
        return self.inertias.estimated

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.axes_w.shape[0])

    def to_kin(self, q: FloatArray) -> FloatArray:
        """API joints -> kinematic joints (identity except coupled robots)."""
        return q if self.coupling is None else q @ self.coupling.T

    def fk_flange(self, q: ArrayLike) -> FloatArray:
        """Flange pose ``(4, 4)`` from the pinocchio model for one API joint vector (checks the model)."""
        import pinocchio as pin

        qk = self.to_kin(np.asarray(q, dtype=np.float64))
        data = self.model.createData()
        pin.forwardKinematics(self.model, data, qk)
        return np.asarray(data.oMi[self.dof].homogeneous) @ self.X_JF


def _line_closest(p1: FloatArray, d1: FloatArray, p2: FloatArray, d2: FloatArray) -> FloatArray:
    """Point on line 1 closest to line 2 (the foot of the common normal); for parallel lines the
    foot of p2 on line 1."""
    w = p1 - p2
    b = float(d1 @ d2)
    den = 1.0 - b * b
    if den < 1e-9:
        return p1 + d1 * float(d1 @ (p2 - p1))
    d, e = float(d1 @ w), float(d2 @ w)
    t = (b * e - d) / den
    return p1 + t * d1


def _frame_on_axis(p: FloatArray, z: FloatArray) -> FloatArray:
    """A frame with origin p and Z along z; X chosen deterministically."""
    ref = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = ref - z * float(ref @ z)
    x /= np.linalg.norm(x)
    return spatial.pose(np.stack([x, np.cross(z, x), z], axis=1), p)


def build_model(
    robot: Robot,
    *,
    payload_mass: float = 0.0,
    payload_com: ArrayLike = (0.0, 0.0, 0.0),
    inertias: Inertias | None = None,
    gravity: ArrayLike | None = None,
) -> DynamicsModel:
    """Build the dynamic model of ``robot`` (and a payload at the flange).

    Parameters
    ----------
    robot : robsim robot (``fk``, ``jacobian``, ``dof``; optional ``joint_coupling``, ``inertias``).
    payload_mass : float — tool mass, kg.
    payload_com : (3,) — tool centre of mass in the flange frame, m.
    inertias : Inertias, optional — real link data; default ``robot.inertias`` if present, else
        the estimate (``DynamicsModel.estimated`` is then True).
    gravity : (3,), optional — gravity in the robot base frame (default (0, 0, -9.80665); for a
        base rotated in the world pass ``R_WB.T @ g_W``).
    """
    import pinocchio as pin

    com_F = np.asarray(payload_com, dtype=np.float64).reshape(3)
    if not (math.isfinite(payload_mass) and payload_mass >= 0 and np.all(np.isfinite(com_F))):
        raise InputError(f"payload mass must be finite and >= 0 and its centre of mass finite, got {payload_mass}, {com_F}.")
    n = int(robot.dof)
    M = getattr(robot, "joint_coupling", None)
    Mc = None if M is None else np.asarray(M, dtype=np.float64)
    q0 = np.zeros(n)
    J = np.asarray(robot.jacobian(q0), dtype=np.float64)
    if Mc is not None:
        J = J @ np.linalg.inv(Mc)  # columns for the kinematic (motor) joints
    X_BF0 = np.asarray(robot.fk(q0), dtype=np.float64)
    pF = X_BF0[:3, 3]
    w = J[3:].T.copy()
    w /= np.linalg.norm(w, axis=1, keepdims=True)
    # a point on each axis: p_F - v x w, then slid to the foot of the common normal with the next axis
    pts = pF - np.cross(J[:3].T, w)
    p = pts.copy()
    p[-1] = _line_closest(pts[-1], w[-1], pF, w[-1])
    for j in range(n - 2, -1, -1):
        p[j] = _line_closest(pts[j], w[j], p[j + 1], w[j + 1])
    reach = float(getattr(robot, "reach", np.linalg.norm(pF)))
    inert = inertias if inertias is not None else getattr(robot, "inertias", None)
    if inert is None:
        inert = Inertias.estimate(p, w, pF, reach)
    g = GRAVITY.copy() if gravity is None else np.asarray(gravity, dtype=np.float64).reshape(3)
    frames = np.stack([_frame_on_axis(p[j], w[j]) for j in range(n)])
    model = pin.Model()
    model.gravity.linear = g
    parent = 0
    prev = np.eye(4)
    com_pay = (X_BF0 @ np.append(com_F, 1.0))[:3]
    for j in range(n):
        placement = spatial.invert(prev) @ frames[j]
        jid = model.addJoint(parent, pin.JointModelRZ(), pin.SE3(placement[:3, :3], placement[:3, 3]), f"j{j + 1}")
        Rj = frames[j][:3, :3]
        lever = Rj.T @ (inert.com[j] - frames[j][:3, 3])
        I_loc = Rj.T @ inert.inertia[j] @ Rj
        body = pin.Inertia(float(inert.mass[j]), lever, I_loc)
        if j == n - 1 and payload_mass > 0:
            body = body + pin.Inertia(float(payload_mass), Rj.T @ (com_pay - frames[j][:3, 3]), np.zeros((3, 3)))
        model.appendBodyToJoint(jid, body, pin.SE3.Identity())
        parent, prev = jid, frames[j]
    return DynamicsModel(
        axes_w=w, axes_p=p, inertias=inert, payload_mass=float(payload_mass), payload_com=com_pay, coupling=Mc,
        gravity=g, model=model, X_JF=spatial.invert(frames[-1]) @ X_BF0, joint_frames=frames,
    )  # fmt: skip


@dataclass
class Torques:
    """Joint torques along a trajectory.

    Attributes
    ----------
    t : (M,) s. tau : (M, n) N·m in the robot's (API) joints. estimated : bool — estimated inertias.
    limits : (n,) N·m or None — drive torque limits when the robot publishes them.
    """

    t: FloatArray
    tau: FloatArray
    estimated: bool
    limits: FloatArray | None = None

    @property
    def peak(self) -> FloatArray:
        """(n,) largest |tau| per joint, N·m."""
        return np.abs(self.tau).max(axis=0)

    def plot(self, *, html: Any = None, png: Any = None) -> dict[str, Any]:
        """Torques over time with the drive limits (when known) as dashed lines; HTML and/or PNG."""
        from robsim._io import write_bytes_atomic

        title = "Joint torques" + (" (ESTIMATED inertias: not datasheet values)" if self.estimated else "")
        out: dict[str, Any] = {}
        n = self.tau.shape[1]
        if html is not None:
            import plotly.graph_objects as go

            fig = go.Figure()
            for j in range(n):
                fig.add_trace(go.Scattergl(x=self.t, y=self.tau[:, j], name=f"J{j + 1}"))
                if self.limits is not None:
                    for s in (-1, 1):
                        fig.add_trace(go.Scattergl(x=[self.t[0], self.t[-1]], y=[s * self.limits[j]] * 2, mode="lines",
                                                   line={"dash": "dash"}, name=f"J{j + 1} limit", showlegend=s > 0))  # fmt: skip
            fig.update_layout(title=title, xaxis_title="time (s)", yaxis_title="N·m", template="plotly_white")
            out["html"] = write_bytes_atomic(html, fig.to_html(include_plotlyjs=True, div_id="robsim-torques").encode())
        if png is not None:
            import matplotlib

            matplotlib.use("Agg", force=False)
            import matplotlib.pyplot as plt

            from robsim.motion.trajectory import save_png

            fig2, ax = plt.subplots(figsize=(10, 4))
            for j in range(n):
                line = ax.plot(self.t, self.tau[:, j], lw=1.2, label=f"J{j + 1}")[0]
                if self.limits is not None:
                    ax.axhline(self.limits[j], color=line.get_color(), ls="--", lw=0.8)
                    ax.axhline(-self.limits[j], color=line.get_color(), ls="--", lw=0.8)
            ax.set_title(title)
            ax.set_xlabel("time (s)")
            ax.set_ylabel("N·m")
            ax.legend(fontsize=7, ncol=n)
            ax.grid(alpha=0.3)
            out["png"] = save_png(fig2, png)
        return out


def inverse_dynamics(model: DynamicsModel, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, *, t: ArrayLike | None = None,
                     limits: ArrayLike | None = None) -> Torques:  # fmt: skip
    """Joint torques (N·m) by pinocchio's RNEA at every sample; q, qd, qdd (M, n) in API joints."""
    import pinocchio as pin

    Q, V, A = (np.atleast_2d(np.asarray(x, dtype=np.float64)) for x in (q, qd, qdd))
    if not (Q.shape == V.shape == A.shape) or Q.shape[1] != model.dof:
        raise InputError(f"q, qd, qdd must all have shape (M, {model.dof}), got {Q.shape}, {V.shape}, {A.shape}.")
    Qk, Vk, Ak = model.to_kin(Q), model.to_kin(V), model.to_kin(A)
    data = model.model.createData()
    tau = np.empty_like(Qk)
    for i in range(Qk.shape[0]):
        tau[i] = pin.rnea(model.model, data, Qk[i], Vk[i], Ak[i])
    if model.coupling is not None:
        tau = tau @ model.coupling  # tau_api = C^T tau_kin
    tt = np.arange(Q.shape[0], dtype=np.float64) if t is None else np.asarray(t, dtype=np.float64)
    lim = None if limits is None else np.asarray(limits, dtype=np.float64)
    return Torques(t=tt, tau=tau, estimated=model.estimated, limits=lim)


def torque_check(model: DynamicsModel, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> tuple[float, float]:
    """Consistency of the torques: (max |RNEA - RNEA(ABA(RNEA))|, max |RNEA - independent Newton-Euler|), N·m."""
    import pinocchio as pin

    Q, V, A = (np.atleast_2d(np.asarray(x, dtype=np.float64)) for x in (q, qd, qdd))
    Qk, Vk, Ak = model.to_kin(Q), model.to_kin(V), model.to_kin(A)
    data = model.model.createData()
    err_aba = 0.0
    tau = np.empty_like(Qk)
    for i in range(Qk.shape[0]):
        tau[i] = pin.rnea(model.model, data, Qk[i], Vk[i], Ak[i])
        a2 = pin.aba(model.model, data, Qk[i], Vk[i], tau[i])
        tau2 = pin.rnea(model.model, data, Qk[i], Vk[i], a2)
        err_aba = max(err_aba, float(np.abs(tau2 - tau[i]).max()))
    ne = newton_euler(model, Qk, Vk, Ak, kinematic=True)
    return err_aba, float(np.abs(ne - tau).max())


def _rodrigues(w: FloatArray, th: FloatArray) -> FloatArray:
    """Rotations (M, 3, 3) about unit axes w (M, 3) by th (M,)."""
    K = np.zeros(w.shape[:-1] + (3, 3))
    K[..., 0, 1], K[..., 0, 2], K[..., 1, 2] = -w[..., 2], w[..., 1], -w[..., 0]
    K[..., 1, 0], K[..., 2, 0], K[..., 2, 1] = w[..., 2], -w[..., 1], w[..., 0]
    s, c = np.sin(th)[..., None, None], np.cos(th)[..., None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def newton_euler(model: DynamicsModel, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, *, kinematic: bool = False) -> FloatArray:
    """Independent recursive Newton-Euler torques ``(M, n)`` (N·m), batched over samples.

    Works in the base frame: link poses by the product of exponentials of the joint axes at
    q = 0, velocities and accelerations forward (gravity as a base acceleration), forces and
    moments backward; ``tau_j = omega_j . n_j``. ``kinematic=True`` takes and returns the
    kinematic joints (no coupling).
    """
    Q, V, A = (np.atleast_2d(np.asarray(x, dtype=np.float64)) for x in (q, qd, qdd))
    if not kinematic:
        Q, V, A = model.to_kin(Q), model.to_kin(V), model.to_kin(A)
    Mn, n = Q.shape
    w0, p0 = model.axes_w, model.axes_p
    mass = model.inertias.mass.copy()
    com0 = model.inertias.com.copy()
    I0 = model.inertias.inertia.copy()
    if model.payload_mass > 0:
        m_l, m_p = mass[-1], model.payload_mass
        c_new = (m_l * com0[-1] + m_p * model.payload_com) / (m_l + m_p)
        d_l, d_p = com0[-1] - c_new, model.payload_com - c_new
        shift = lambda m, d: m * (float(d @ d) * np.eye(3) - np.outer(d, d))  # noqa: E731
        I0[-1] = I0[-1] + shift(m_l, d_l) + shift(m_p, d_p)
        com0[-1], mass[-1] = c_new, m_l + m_p
    # forward kinematics by exponentials: G_j = exp(xi_1 q_1) ... exp(xi_j q_j)
    R = np.broadcast_to(np.eye(3), (Mn, 3, 3)).copy()
    t = np.zeros((Mn, 3))
    z = np.empty((Mn, n, 3))
    p = np.empty((Mn, n, 3))
    c = np.empty((Mn, n, 3))
    Iw = np.empty((Mn, n, 3, 3))
    for j in range(n):
        z[:, j] = R @ w0[j]
        p[:, j] = (R @ p0[j]) + t
        Rj = _rodrigues(z[:, j], Q[:, j])
        t = p[:, j] + np.einsum("mij,mj->mi", Rj, t - p[:, j])
        R = Rj @ R
        c[:, j] = (R @ com0[j]) + t
        Iw[:, j] = R @ I0[j] @ np.swapaxes(R, -1, -2)
    # forward pass: angular velocity/acceleration of each link, linear acceleration of the axis points
    om = np.zeros((Mn, 3))
    al = np.zeros((Mn, 3))
    a_p = np.broadcast_to(-model.gravity, (Mn, 3)).copy()
    p_prev = np.zeros((Mn, 3))
    omega = np.empty((Mn, n, 3))
    alpha = np.empty((Mn, n, 3))
    a_c = np.empty((Mn, n, 3))
    for j in range(n):
        r = p[:, j] - p_prev
        a_p = a_p + np.cross(al, r) + np.cross(om, np.cross(om, r))
        al = al + z[:, j] * A[:, j, None] + np.cross(om, z[:, j] * V[:, j, None])
        om = om + z[:, j] * V[:, j, None]
        rc = c[:, j] - p[:, j]
        a_c[:, j] = a_p + np.cross(al, rc) + np.cross(om, np.cross(om, rc))
        omega[:, j], alpha[:, j] = om, al
        p_prev = p[:, j]
    # backward pass
    tau = np.empty((Mn, n))
    f = np.zeros((Mn, 3))
    mom = np.zeros((Mn, 3))
    p_next = np.zeros((Mn, 3))
    for j in range(n - 1, -1, -1):
        F = mass[j] * a_c[:, j]
        Iw_om = np.einsum("mij,mj->mi", Iw[:, j], omega[:, j])
        N = np.einsum("mij,mj->mi", Iw[:, j], alpha[:, j]) + np.cross(omega[:, j], Iw_om)
        mom = N + np.cross(c[:, j] - p[:, j], F) + mom + (np.cross(p_next - p[:, j], f) if j < n - 1 else 0.0)
        f = F + f
        tau[:, j] = np.einsum("mi,mi->m", z[:, j], mom)
        p_next = p[:, j]
    if not kinematic and model.coupling is not None:
        tau = tau @ model.coupling
    return tau


def trajectory_torques(robot: Robot, traj: Any, *, payload_mass: float = 0.0,
                       payload_com: ArrayLike = (0.0, 0.0, 0.0)) -> Torques | None:
    """Joint torques along a timed trajectory (``t``, ``q``, ``qd``, ``qdd``: a ``robsim.motion``
    Trajectory) with a payload at the flange (kg; centre of mass in the flange frame, m); None
    when there is no trajectory or it has no samples. The job's report and ``robsim view`` plot these."""
    if traj is None or not len(traj.t):
        return None
    model = build_model(robot, payload_mass=payload_mass, payload_com=payload_com)
    return inverse_dynamics(model, traj.q, traj.qd, traj.qdd, t=traj.t)
