"""The robot simulated in MuJoCo: position servos on the actuators, the platform held by six ``connect`` loops.

The Hexa's arms (angles [rad], torques [N m]) or the slides of a 6-UPS / 6-PUS robot (leg lengths
or slider positions [m], forces [N]: the model of :mod:`hexa_check.physics.mjcf_prismatic`); the
text below says "arm" for either.

Each controller cycle (period T) the backend takes the supervisor's joint setpoint, interpolates
it linearly from the previous one over the cycle's physics steps (the drive's setpoint
interpolation; reference velocity = the setpoint difference / T), steps MuJoCo
``round(T / timestep)`` times (timestep 0.25 ms by default: 4 steps per 1 kHz cycle) and returns
the simulated arm angles (the encoders). It records per cycle what a physics check needs:
setpoint, measured angles and rates, actuator torques (``qfrc_actuator`` of the arm hinges, the
clamped sum of the kp, kd and feed-forward actuators, at the cycle's last step; the peak over every step is
kept separately), whether a drive sat at its torque limit, MuJoCo's platform pose and the
largest loop-closure gap |rod end - platform joint|.

``start`` places the robot at rest at the closed-form solution of the given joints and lets it
settle under gravity for :data:`SETTLE_S` with the servos holding (not logged): the real robot
stands sagged under its load before a programme begins.

MuJoCo is imported here only (about 50 MB; STYLE.md "heavy imports lazy").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import HexaCheckError
from hexa_check.physics.mjcf import ModelOptions, mjcf_text, rod_frame_offsets
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]

#: Pre-roll at the start pose before the first cycle [s].
SETTLE_S = 0.3
#: "At rest": every arm slower than this [rad/s] (standstill monitoring after a stop).
STANDSTILL_RAD_S = 1e-3
#: "At rest" for prismatic actuators (6-UPS, 6-PUS): every slide slower than this [m/s].
STANDSTILL_M_S = 1e-4
#: Longest wait for standstill after a stop's setpoints end [s].
MAX_SETTLE_S = 1.0


@dataclass
class PhysicsLog:
    """Per controller cycle of a MuJoCo run (SI), in cycle order."""

    setpoints: list[FloatArray] = field(default_factory=list)  #: (6,) [rad]
    joints: list[FloatArray] = field(default_factory=list)  #: measured arm angles (6,) [rad]
    joint_rates: list[FloatArray] = field(default_factory=list)  #: (6,) [rad/s]
    torques: list[FloatArray] = field(default_factory=list)  #: at the cycle's last step (6,) [N m]
    torque_peaks: list[FloatArray] = field(default_factory=list)  #: max |tau| over the cycle's steps (6,) [N m]
    saturated: list[NDArray[np.bool_]] = field(default_factory=list)  #: at the limit in some step (6,)
    platform_positions: list[FloatArray] = field(default_factory=list)  #: MuJoCo's platform origin (3,) [m]
    platform_rotations: list[FloatArray] = field(default_factory=list)  #: (3, 3)
    closure_errors: list[float] = field(default_factory=list)  #: max gap over the six loops in the cycle [m]

    def arrays(self) -> dict[str, np.ndarray]:
        """The log as arrays, M cycles: shapes (M, 6), (M, 3), (M, 3, 3) and (M,)."""
        return {
            "setpoints": np.array(self.setpoints).reshape(-1, 6),
            "joints": np.array(self.joints).reshape(-1, 6),
            "joint_rates": np.array(self.joint_rates).reshape(-1, 6),
            "torques": np.array(self.torques).reshape(-1, 6),
            "torque_peaks": np.array(self.torque_peaks).reshape(-1, 6),
            "saturated": np.array(self.saturated, dtype=bool).reshape(-1, 6),
            "platform_positions": np.array(self.platform_positions).reshape(-1, 3),
            "platform_rotations": np.array(self.platform_rotations).reshape(-1, 3, 3),  # from xmat rows (9,)
            "closure_errors": np.array(self.closure_errors),
        }


class CompiledModel:
    """The MuJoCo model of a robot, compiled once (it can serve many backends)."""

    def __init__(self, robot: Robot, options: ModelOptions | None = None):
        import mujoco

        self.robot = robot
        self.options = options or ModelOptions()
        self.xml = mjcf_text(robot, self.options)
        try:
            self.model = mujoco.MjModel.from_xml_string(self.xml)
        except ValueError as exc:  # MuJoCo's compiler rejects the model: a robot-file problem
            raise HexaCheckError(f"{robot.file}: MuJoCo cannot compile the generated model: {exc}") from exc
        m = self.model
        joint = lambda name: m.joint(name)  # noqa: E731
        self.active_qpos = np.array([joint(f"leg{i}_active").qposadr[0] for i in range(1, 7)])
        self.active_dof = np.array([joint(f"leg{i}_active").dofadr[0] for i in range(1, 7)])
        self.u_qpos = np.array([[joint(f"leg{i}_u{j}").qposadr[0] for j in (1, 2)] for i in range(1, 7)])
        self.platform_qpos = int(joint("platform").qposadr[0])
        self.platform_body = int(m.body("platform").id)
        self.rod_sites = np.array([m.site(f"leg{i}_rod_end").id for i in range(1, 7)])
        self.platform_sites = np.array([m.site(f"platform_joint{i}").id for i in range(1, 7)])
        self.kp_act = np.array([m.actuator(f"servo{i}_kp").id for i in range(1, 7)])
        self.kd_act = np.array([m.actuator(f"servo{i}_kd").id for i in range(1, 7)])
        self.ff_act = np.array([m.actuator(f"servo{i}_ff").id for i in range(1, 7)])
        step = np.diff(self.active_dof)
        #: the arm dofs as a slice (a view of qfrc_actuator) when evenly spaced, else the index array
        self.active_dofs: Any = (
            slice(int(self.active_dof[0]), int(self.active_dof[-1]) + 1, int(step[0]))
            if np.all(step == step[0]) and step[0] > 0
            else self.active_dof
        )
        self.kp_first = bool(np.array_equal(self.kp_act, np.arange(6)))
        #: fractions of the cycle at each physics step, per step count: (k + 1) / n
        self.ramp_fractions: dict[int, FloatArray] = {n: np.arange(1, n + 1) / n for n in range(1, 65)}
        self.select = np.zeros((6, m.nv))
        self.select[np.arange(6), self.active_dof] = 1.0
        limited = m.jnt_actfrclimited[[joint(f"leg{i}_active").id for i in range(1, 7)]].astype(bool)
        ranges = m.jnt_actfrcrange[[joint(f"leg{i}_active").id for i in range(1, 7)], 1]
        self.torque_limits = np.where(limited, ranges, np.inf)
        #: (6, 2): universal angles a1, a2 of the MuJoCo bodies' frames at home (0 on prismatic robots:
        #: their leg bodies sit in the home mount frames, hexa_check/physics/mjcf_prismatic.py)
        self.u_offsets = np.zeros((6, 2)) if robot.prismatic else np.stack(rod_frame_offsets(robot), axis=1)
        #: "at rest" [rad/s or m/s]
        self.standstill = STANDSTILL_M_S if robot.prismatic else STANDSTILL_RAD_S
        #: Log per cycle the effort the drives applied on average over the cycle's steps rather than
        #: ``qfrc_actuator`` at the last step (prismatic robots). With ``implicitfast`` the velocity
        #: servo acts implicitly: the force that accelerates the system in a step is qfrc_actuator -
        #: kd dt qacc_implicit, and the step-to-step ripple of the PD makes one step's value unrepresentative;
        #: averaged over the cycle that is mean(qfrc_actuator) - kd dt (qvel_end - qvel_start) / T. A
        #: 1-DOF slide (1 kg, kp 2e5 N/m, kd 2e3 N s/m, 2 m/s^2) logs 1.44 N at the last step, 3.0 N
        #: as the plain mean, 2.000 N so; on linear_hexa_safe the last-step value is off Pinocchio's
        #: inverse dynamics by -0.30 kg x acceleration (5.6 % of the peak). The Hexa's log keeps the
        #: last-step value (its outputs unchanged; the same correction applies there, kd 30 N m s/rad).
        self.applied_efforts = robot.prismatic
        self.kd_gains = np.array(m.actuator_gainprm[self.kd_act, 0])  #: kd of each drive [N s/m or N m s/rad]

    @property
    def timestep_s(self) -> float:
        """Physics step [s]."""
        return float(self.model.opt.timestep)


_MODELS: dict[tuple[int, ModelOptions], CompiledModel] = {}


def compiled_model(robot: Robot, options: ModelOptions | None = None) -> CompiledModel:
    """The compiled model of ``robot`` (built once per robot object and options)."""
    key = (id(robot), options or ModelOptions())
    if key not in _MODELS or _MODELS[key].robot is not robot:
        _MODELS[key] = CompiledModel(robot, options)
    return _MODELS[key]


class MujocoBackend:
    """A :class:`hexa_check.backends.base.Backend` that runs the Hexa in MuJoCo."""

    name = "mujoco"

    def __init__(self, robot: Robot, period_s: float, model: CompiledModel | None = None):
        import mujoco

        self._mujoco = mujoco
        self.robot = robot
        self.period_s = period_s
        self.compiled = model or CompiledModel(robot)
        self.steps_per_cycle = max(1, round(period_s / self.compiled.timestep_s))
        if self.steps_per_cycle not in self.compiled.ramp_fractions:
            self.compiled.ramp_fractions[self.steps_per_cycle] = (
                np.arange(1, self.steps_per_cycle + 1) / self.steps_per_cycle
            )
        self.data: Any = mujoco.MjData(self.compiled.model)
        self.log = PhysicsLog()
        self._setpoint = np.zeros(6)
        self._velocity = np.zeros(6)
        self._mass = np.zeros((self.compiled.model.nv, self.compiled.model.nv))
        self._closed = np.zeros_like(self._mass)  #: A = [S_a; J_c], its J_c rows refreshed each cycle
        self._closed[:6] = self.compiled.select
        self.max_settle_cycles = math.ceil(MAX_SETTLE_S / period_s)
        data, c = self.data, self.compiled
        # views into MjData, bound once (each attribute access builds a new numpy wrapper)
        self._ctrl, self._qpos, self._qvel = data.ctrl, data.qpos, data.qvel
        self._torque = data.qfrc_actuator[c.active_dofs]  # a view when the arm dofs are evenly spaced
        self._kp_ctrl = data.ctrl[:6] if c.kp_first else None  # kp actuators are ctrl[0:6] in generated models
        self._platform_x = data.xpos[c.platform_body]
        self._platform_r = data.xmat[c.platform_body]
        self._sites = data.site_xpos
        self._badqacc = data.warning[mujoco.mjtWarning.mjWARN_BADQACC]
        self._applied = np.zeros(6)  #: the drives' applied efforts over the last cycle (prismatic robots)

    def start(self, joints: FloatArray) -> FloatArray:
        """Place the robot at rest at ``joints`` (6,) [rad], let it settle under gravity; return the arms."""
        self._place(np.asarray(joints, dtype=float))
        self._setpoint = np.array(joints, dtype=float)
        self.data.ctrl[self.compiled.kp_act] = self._setpoint
        self.data.ctrl[self.compiled.kd_act] = 0.0
        self._velocity = np.zeros(6)
        if self.robot.servo.feedforward:
            self._mujoco.mj_forward(self.compiled.model, self.data)
            self.data.ctrl[self.compiled.ff_act] = self._feedforward(np.zeros(6))
        self._mujoco.mj_step(self.compiled.model, self.data, nstep=max(1, round(SETTLE_S / self.compiled.timestep_s)))
        self.data.time = 0.0
        self._applied = np.array(self._torque)  # at rest after the settling: the last step's value
        return self._record(self._setpoint, np.zeros(6), np.zeros(6, dtype=bool))

    def cycle(self, setpoint: FloatArray) -> FloatArray:
        """Run one controller cycle towards ``setpoint`` (6,) [rad]; return the simulated arm angles."""
        mujoco, model, data, c = self._mujoco, self.compiled.model, self.data, self.compiled
        target = np.array(setpoint, dtype=float)
        if not np.isfinite(target).all():
            raise HexaCheckError("mujoco backend: a joint setpoint is not finite")
        previous = self._setpoint
        n = self.steps_per_cycle
        velocity = (target - previous) / self.period_s
        ctrl = self._ctrl
        ctrl[c.kd_act] = velocity
        if self.robot.servo.feedforward:
            ctrl[c.ff_act] = self._feedforward((velocity - self._velocity) / self.period_s)
        self._velocity = velocity
        peaks = np.zeros(6)
        torque, kp_ctrl = self._torque, self._kp_ctrl
        ramps = previous + c.ramp_fractions[n][:, None] * (target - previous)
        applied = c.applied_efforts
        if applied:
            total = np.zeros(6)
            rates_before = self._qvel[c.active_dof]
        for step in range(n):
            if kp_ctrl is not None:
                kp_ctrl[:] = ramps[step]
            else:
                ctrl[c.kp_act] = ramps[step]
            mujoco.mj_step(model, data)
            np.maximum(peaks, np.abs(torque), out=peaks)
            if applied:
                total += torque
        self._setpoint = target
        if applied:  # the force the drives applied over the cycle (see CompiledModel.applied_efforts)
            rate_change = (self._qvel[c.active_dof] - rates_before) / (n * c.timestep_s)
            self._applied = total / n - c.kd_gains * c.timestep_s * rate_change
        if self._badqacc.number > 0 or not np.isfinite(self._qpos).all():
            raise HexaCheckError(
                f"mujoco backend: the simulation went unstable at t = {data.time:.4f} s (servo gains too stiff for "
                f"the {self.compiled.timestep_s * 1e3:g} ms physics step?)"
            )
        return self._record(target, peaks, peaks >= c.torque_limits * (1.0 - 1e-9))

    def _feedforward(self, acceleration: FloatArray) -> FloatArray:
        """Actuator torques (6,) [N m] that give the arms ``acceleration`` (6,) [rad/s^2] at the current state.

        The closed-loop inverse dynamics of :mod:`hexa_check.dynamics.torques`, with MuJoCo's own
        matrices at the measured state (as the last physics step computed them, one step old):
        A = [S_a; J_c] (J_c the 18 connect rows), tree acceleration a from A a = [acceleration; 0],
        then A^T [tau; lambda] = M a + bias (gravity, Coriolis and centrifugal forces). The closure's
        velocity-product term J_c_dot v is left out: it needs the measured rates differentiated
        (noise fed back into the drive) and is small here (rod centripetal v^2 / l: 0.2 m/s^2 at
        0.3 m/s, against 9.81 m/s^2 of gravity); the PD takes it up.
        """
        from scipy.linalg.lapack import dgetrf, dgetrs

        mujoco, model, data = self._mujoco, self.compiled.model, self.data
        A = self._closed
        if data.nefc == model.nv - 6:  # only the 18 connect rows (no contacts or limits in this model)
            A[6:] = data.efc_J.reshape(-1, model.nv)
        else:
            J = data.efc_J.reshape(-1, model.nv)[data.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY]
            if J.shape[0] != model.nv - 6:
                return np.zeros(6)
            A[6:] = J
        mujoco.mj_fullM(model, data, self._mass)
        rhs = np.zeros(model.nv)
        rhs[:6] = acceleration
        lu, piv, info = dgetrf(A)
        if info != 0:  # singular A: at a singularity the PD acts alone
            return np.zeros(6)
        a, _ = dgetrs(lu, piv, rhs)
        tau, _ = dgetrs(lu, piv, self._mass @ a + data.qfrc_bias, trans=1)
        return tau[:6] if np.all(np.isfinite(tau[:6])) else np.zeros(6)

    def moving(self) -> bool:
        """Whether any actuator still moves faster than :data:`STANDSTILL_RAD_S` (prismatic: :data:`STANDSTILL_M_S`)."""
        return bool(np.max(np.abs(self._qvel[self.compiled.active_dof])) > self.compiled.standstill)

    def close(self) -> None:
        """Nothing to release: the simulation stays readable in ``log``."""

    def _record(self, setpoint: FloatArray, peaks: FloatArray, saturated: NDArray[np.bool_]) -> FloatArray:
        c, log = self.compiled, self.log
        joints = self._qpos[c.active_qpos]  # fancy indexing: copies
        log.setpoints.append(setpoint)
        log.joints.append(joints)
        log.joint_rates.append(self._qvel[c.active_dof])
        log.torques.append(self._applied.copy() if self.compiled.applied_efforts else np.array(self._torque))
        log.torque_peaks.append(peaks)
        log.saturated.append(saturated)
        log.platform_positions.append(self._platform_x.copy())
        log.platform_rotations.append(self._platform_r.copy())
        gaps = self._sites[c.rod_sites] - self._sites[c.platform_sites]
        log.closure_errors.append(float(np.sqrt(np.max(np.einsum("ij,ij->i", gaps, gaps)))))
        return joints.copy()

    def _place(self, joints: FloatArray) -> None:
        """qpos of the closed-form assembly at ``joints``, at rest; then forward kinematics."""
        from hexa_check.kinematics import kernels
        from hexa_check.kinematics.direct import DK_OK, direct_kinematics
        from hexa_check.kinematics.inverse import arm_frames, solve_legs
        from hexa_check.kinematics.rotation import rpy_to_matrix
        from hexa_check.physics.mjcf import _quat, _universal_angles

        robot, c, data = self.robot, self.compiled, self.data
        solution = direct_kinematics(robot, joints[None, :], guess=robot.home_pose)
        legs = solve_legs(robot, solution.poses)
        if solution.status[0] != DK_OK or legs.status[0] != kernels.STATUS_OK:
            raise HexaCheckError("mujoco backend: the start joints do not assemble (direct kinematics failed)")
        pose = solution.poses[0]
        if robot.prismatic:
            from hexa_check.physics.mjcf_prismatic import universal_angles

            a1, a2 = universal_angles(robot, legs.rods[0])
        else:
            a1, a2 = _universal_angles(legs.rods[0], arm_frames(robot, legs.elbows))
        data.qpos[:] = 0.0
        data.qvel[:] = 0.0
        data.qpos[c.active_qpos] = legs.joints[0]
        data.qpos[c.u_qpos[:, 0]] = _wrap(a1 - c.u_offsets[:, 0])
        data.qpos[c.u_qpos[:, 1]] = _wrap(a2 - c.u_offsets[:, 1])
        p = c.platform_qpos
        data.qpos[p : p + 3] = pose[:3]
        data.qpos[p + 3 : p + 7] = _quat(rpy_to_matrix(pose[3:]))
        self._mujoco.mj_forward(c.model, data)


def _wrap(angles: FloatArray) -> FloatArray:
    return (angles + np.pi) % (2 * np.pi) - np.pi
