"""The gate's policy: what one validation checks, where each setting came from, what weakened it.

The robot file sets the floor: its controller rate, its thresholds, its stop models and its
reaction time. A trajectory file or a project configuration may only make the check stricter
(a higher rate, higher thresholds, more stop models, a margin). Weakening it takes an explicit
command-line option (``--stop-threshold``/``--release-threshold`` below the robot's,
``--stop-model`` dropping a model), and then the policy carries a warning that every report
prints. Anything else that would weaken the check is an :class:`InputError` at its line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

from hexa_check.errors import InputError

if TYPE_CHECKING:
    from hexa_check.options import ValidationOptions
    from hexa_check.robot.model import Robot
    from hexa_check.trajectory.model import Trajectory

ROBOT = "robot"  #: source: the robot file
COMMAND_LINE = "command line"
RATE_TOLERANCE = 1e-9  #: relative: a rate this close to the robot's counts as equal


def stop_threshold(robot: Robot, trajectory: Trajectory) -> float:
    """The index threshold [m] a stop must stay above: the robot's stop threshold plus the file's margin.

    ``robot`` carries the thresholds the policy resolved (:func:`hexa_check.config.apply_thresholds`);
    the braking screens, the path stops and the simulation's supervisor all use this one rule.
    """
    return robot.stop_threshold_m + (trajectory.margin_m or 0.0)


@dataclass(frozen=True)
class Policy:
    """What a validation checks (SI) and where each setting came from.

    ``sources`` maps a setting name to ``"robot"``, ``"command line"`` or ``"FILE:LINE"`` (the
    trajectory file or the configuration that set it).
    """

    robot_file: str  #: the robot file's path, or ``builtin:NAME``
    robot_name: str
    robot_sha256: str  #: SHA-256 of the robot file's bytes
    rate_hz: float  #: sampling rate [Hz], never below the robot's controller rate
    robot_rate_hz: float  #: the robot's controller rate [Hz]
    stop_threshold_m: float  #: [m], without the margin
    release_threshold_m: float  #: [m]
    margin_m: float  #: extra index margin added to the stop threshold [m]
    stop_models: tuple[str, ...]  #: every stop model checked; unsafe if any fails
    reaction_time_s: float  #: trip sample to the start of the stop [s]
    reaction_samples: int  #: the same, in whole sampling periods (rounded up)
    exhaustive: bool  #: every stop followed cycle by cycle
    config_file: str | None  #: the project configuration that set any of these
    sources: tuple[tuple[str, str], ...]  #: (setting, where it came from)
    warnings: tuple[str, ...] = ()  #: ways this run checks less than the robot's own policy
    tool: tuple[float, ...] | None = None  #: TCP offset [m, rad] the programme's poses are for; None: platform

    @property
    def threshold_m(self) -> float:
        """The stop threshold the verdict uses: stop threshold plus margin [m]."""
        return self.stop_threshold_m + self.margin_m

    @property
    def robot_ref(self) -> str:
        """``builtin:hexa`` or the path, with the short hash: how reports name the robot."""
        return f"{self.robot_file} (sha256 {self.robot_sha256[:12]})"

    def source(self, key: str) -> str:
        """Where ``key`` came from (``robot`` when not set elsewhere)."""
        return dict(self.sources).get(key, ROBOT)

    def as_json(self) -> dict[str, Any]:
        """The policy as JSON (SI units)."""
        return {
            "robot": self.robot_file,
            "robot_name": self.robot_name,
            "robot_sha256": self.robot_sha256,
            "rate_hz": self.rate_hz,
            "robot_rate_hz": self.robot_rate_hz,
            "stop_threshold_m": self.stop_threshold_m,
            "release_threshold_m": self.release_threshold_m,
            "margin_m": self.margin_m,
            "stop_models": list(self.stop_models),
            "reaction_time_s": self.reaction_time_s,
            "reaction_samples": self.reaction_samples,
            "exhaustive": self.exhaustive,
            "config_file": self.config_file,
            "sources": dict(self.sources),
            "warnings": list(self.warnings),
            **({"pose_frame": "tcp", "tool": list(self.tool)} if self.tool is not None else {}),
        }

    def summary(self) -> str:
        """One line for the terminal header, JUnit and GitHub notices."""

        def src(key: str) -> str:
            where = self.source(key)
            return "" if where == ROBOT else f" [{where}]"

        return (
            f"robot {self.robot_ref}{src('robot')}; stop {self.stop_threshold_m:g} m{src('stop_threshold')}, "
            f"release {self.release_threshold_m:g} m{src('release_threshold')}, margin {self.margin_m:g} m"
            f"{src('margin')}; rate {self.rate_hz:g} Hz{src('rate')}; stops {'+'.join(self.stop_models)}"
            f"{src('stop_models')}; reaction {self.reaction_time_s * 1e3:g} ms ({self.reaction_samples} sample"
            + ("" if self.reaction_samples == 1 else "s")
            + ")"
            + ("; exhaustive" if self.exhaustive else "")
            + (f"; config {self.config_file}" if self.config_file else "")
            + (f"; {self.frame_text()}" if self.tool is not None else "")
        )

    def frame_text(self) -> str:
        """Which frame the programme's poses are in: ``poses TCP, tool [x y z mm, r p y deg] (source)``."""
        if self.tool is None:
            return "poses of the platform frame"
        mm = " ".join(f"{v * 1e3:g}" for v in self.tool[:3])
        deg = " ".join(f"{math.degrees(v):g}" for v in self.tool[3:])
        where = self.source("tool")
        return f"poses TCP, tool [{mm} mm, {deg} deg] ({where if where != ROBOT else 'robot file'})"


def reaction_samples(reaction_time_s: float, period_s: float) -> int:
    """Whole sampling periods from the trip sample to the start of the stop (rounded up)."""
    if reaction_time_s <= 0.0:
        return 0
    return max(1, math.ceil(reaction_time_s / period_s - 1e-9))


def _same_robot(loaded: str, named: str) -> bool:
    """Whether the robot file ``loaded`` (``builtin:NAME`` or a path) is the one ``named`` (a
    built-in name or a resolved path)."""
    if loaded.startswith("builtin:") or ("/" not in named and not named.endswith((".yaml", ".yml"))):
        return loaded in (named, f"builtin:{named}")
    from hexa_check.input_files import same_file

    return same_file(loaded, named)


def resolve_policy(robot: Robot, trajectory: Trajectory, options: ValidationOptions) -> Policy:
    """The policy for validating ``trajectory`` on ``robot`` under ``options``.

    Raises :class:`InputError` at the line of any file setting that would weaken the check
    (a rate below the robot's controller rate, a threshold below the robot's).
    """
    config = options.config
    sources: dict[str, str] = {}
    warnings: list[str] = []
    used_config = False

    def at(file: str | None, line: int | None) -> str:
        return f"{file}:{line}" if line is not None else str(file)

    if options.robot is not None:  # the robot replaced: by the configuration or the command line
        if config is not None and config.robot is not None and str(config.robot) == str(options.robot):
            sources["robot"] = at(config.file, config.lines.get("robot"))
            used_config = True
        else:
            sources["robot"] = COMMAND_LINE
        if not _same_robot(robot.file, trajectory.robot_path):  # its limits, thresholds and stops decide
            warnings.append(
                f"robot {robot.file} ({sources['robot']}) replaces the robot the programme names "
                f"({trajectory.robot_path}): this run checks the programme on another robot's limits, thresholds "
                "and stop models"
            )
    # --- rate: never below the robot's controller rate --------------------------------------
    floor = robot.rate_hz
    rate = floor
    asked: list[tuple[float | None, str, str | None, int | None]] = [
        (trajectory.rate_hz, "rate", trajectory.file, trajectory.lines.get("rate")),
    ]
    if config is not None:
        asked.append((config.rate_hz, "rate", config.file, config.lines.get("rate")))
    asked.append((options.rate_hz, "--rate", None, None))
    for value, key, file, line in asked:  # each must be a multiple of the floor; the highest holds
        if value is None:
            continue
        if value < floor * (1.0 - RATE_TOLERANCE):
            shown = f"--rate {value:g}" if key == "--rate" else f"rate: {value:g} Hz"
            raise InputError(
                f"{shown} is below the controller rate of robot {robot.file} ({floor:g} Hz): the gate samples at "
                f"least as often as the controller checks; expected {floor:g} Hz or more",
                file,
                line,
            )
        multiple = value / floor
        if abs(multiple - round(multiple)) > RATE_TOLERANCE * multiple:
            shown = f"--rate {value:g}" if key == "--rate" else f"rate: {value:g} Hz"
            below, above = max(1, math.floor(multiple)) * floor, math.ceil(multiple) * floor
            raise InputError(
                f"{shown} is not a whole multiple of the controller rate of robot {robot.file} ({floor:g} Hz): "
                f"the samples would miss controller cycles, where a stop can begin; expected e.g. "
                f"{below:g} or {above:g} Hz",
                file,
                line,
            )
        if value <= rate * (1.0 + RATE_TOLERANCE) and "rate" in sources:
            continue  # the highest rate asked for holds: a file or option may raise it, not lower another's
        rate = max(rate, value)
        sources["rate"] = COMMAND_LINE if file is None else at(file, line)
        used_config |= config is not None and file == config.file and file is not None
    # --- thresholds: a file may raise them, only the command line may lower them ------------
    stop, release = robot.stop_threshold_m, robot.release_threshold_m
    if config is not None:
        for key in ("stop_threshold", "release_threshold"):
            value = getattr(config, f"{key}_m")
            if value is None:
                continue
            own = getattr(robot, f"{key}_m")
            file, line = config.file, config.lines.get(key)
            if value < own:
                flag = "--" + key.replace("_", "-")
                raise InputError(
                    f"{key}: {value:g} m is below robot {robot.file}'s {own:g} m; a file may only raise it, "
                    f"expected at least {own:g} m (lower it for one run with {flag} on the command line)",
                    file,
                    line,
                )
            if key == "stop_threshold":
                stop = value
            else:
                release = value
            sources[key] = at(file, line)
            used_config = True
    for key in ("stop_threshold", "release_threshold"):
        value = getattr(options, f"{key}_m")
        if value is None:
            continue
        own = getattr(robot, f"{key}_m")
        flag = "--" + key.replace("_", "-")
        configured = stop if key == "stop_threshold" else release  # the robot's, or a configuration's higher one
        if value < own:
            warnings.append(
                f"{flag} {value:g} m is below robot {robot.file}'s {key.replace('_', ' ')} {own:g} m: "
                "this run checks less than the robot's policy"
            )
        elif value < configured:
            warnings.append(
                f"{flag} {value:g} m is below the {key.replace('_', ' ')} {configured:g} m of {sources[key]}: "
                "this run checks less than the configuration asks"
            )
        if key == "stop_threshold":
            stop = value
        else:
            release = value
        sources[key] = COMMAND_LINE
    _check_threshold_size(robot, stop, release)
    if not release > stop:
        # located at the setting that broke it: a configuration's line (only a configuration or the
        # command line sets a threshold), else the command line
        culprit = next(
            (k for k in ("stop_threshold", "release_threshold") if sources.get(k, COMMAND_LINE) != COMMAND_LINE), None
        )
        where_file = config.file if culprit is not None and config is not None else None
        where_line = config.lines.get(culprit) if culprit is not None and config is not None else None
        raise InputError(
            f"release threshold {release:g} m must be more than the stop threshold {stop:g} m (hysteresis); "
            f"robot {robot.file} has {robot.stop_threshold_m:g} / {robot.release_threshold_m:g} m",
            where_file,
            where_line,
        )
    margin = trajectory.margin_m or 0.0
    if trajectory.margin_m is not None:
        sources["margin"] = at(trajectory.file, trajectory.lines.get("margin"))
    # --- stop models: the robot's always, more from the file or the config ------------------
    models = list(robot.stop_models)
    extra: list[tuple[str | None, str | None, int | None]] = [
        (trajectory.stop_model, trajectory.file, trajectory.lines.get("stop_model"))
    ]
    if config is not None and config.stop_model is not None:
        extra.append((config.stop_model, config.file, config.lines.get("stop_model")))
    for model, file, line in extra:
        if model is None:
            continue
        if model not in models:
            models.append(model)
            sources["stop_models"] = at(file, line)
            used_config |= config is not None and file is not None and file == config.file
    if options.stop_model:
        chosen = tuple(dict.fromkeys(options.stop_model.split("+")))
        dropped = [m for m in models if m not in chosen]
        if dropped:
            warnings.append(
                f"--stop-model {options.stop_model}: only {'+'.join(chosen)} stops are checked, not the "
                f"{'+'.join(dropped)} stops the robot or the programme asks for"
            )
        models = list(chosen)
        sources["stop_models"] = COMMAND_LINE
    exhaustive = bool(options.exhaustive)
    if exhaustive and config is not None and config.exhaustive and config.file:
        sources["exhaustive"] = at(config.file, config.lines.get("exhaustive"))
    from hexa_check.timing.plan import effective_tool

    tool = effective_tool(robot, trajectory)
    if tool is not None and trajectory.tool is not None:
        sources["tool"] = at(trajectory.file, trajectory.lines.get("tool"))
    period = 1.0 / rate
    if robot.reaction_s < 1.0 / floor * (1.0 - RATE_TOLERANCE):
        warnings.append(
            f"supervision.reaction_time_s {robot.reaction_s * 1e3:g} ms of robot {robot.file} is shorter than one "
            f"controller period ({1e3 / floor:g} ms), the earliest a supervisor can command a stop: stops are "
            "checked as if they began sooner than the robot can begin them"
        )
    return Policy(
        robot_file=robot.file,
        robot_name=robot.name,
        robot_sha256=robot.sha256,
        rate_hz=float(rate),
        robot_rate_hz=float(floor),
        stop_threshold_m=float(stop),
        release_threshold_m=float(release),
        margin_m=float(margin),
        stop_models=tuple(models),
        reaction_time_s=float(robot.reaction_s),
        reaction_samples=reaction_samples(robot.reaction_s, period),
        exhaustive=exhaustive,
        config_file=str(config.file) if used_config and config is not None and config.file else None,
        sources=tuple(sorted(sources.items())),
        warnings=tuple(warnings),
        tool=None if tool is None else tuple(float(v) for v in tool),
    )


def _check_threshold_size(robot: Robot, stop_m: float, release_m: float) -> None:
    """Thresholds from any source obey the robot loader's size rule (a unit slip otherwise)."""
    from hexa_check.robot.loader import MIN_THRESHOLD_PER_ROD

    floor_m = MIN_THRESHOLD_PER_ROD * robot.size_m
    for key, value in (("stop threshold", stop_m), ("release threshold", release_m)):
        if value < floor_m:
            raise InputError(
                f"{key} {value:g} m is implausibly small for robot {robot.file} ({robot.size_name} "
                f"{robot.size_m:g} m), expected at least {floor_m:g} m "
                f"(1/1000 of the {robot.size_name}); thresholds are in metres"
            )


def policy_robot(robot: Robot, policy: Policy) -> Robot:
    """``robot`` with the policy's thresholds [m] (what braking, escapes and proposals read)."""
    if (robot.stop_threshold_m, robot.release_threshold_m) == (policy.stop_threshold_m, policy.release_threshold_m):
        return robot
    return replace(robot, stop_threshold_m=policy.stop_threshold_m, release_threshold_m=policy.release_threshold_m)
