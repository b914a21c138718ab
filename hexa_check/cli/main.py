"""Entry point: a click group whose commands are imported only when called (fast ``--help``)."""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
from typing import Any

import click

from hexa_check.errors import HexaCheckError
from hexa_check.exit_codes import ExitCode
from hexa_check.version import __version__

# command name -> (module, attribute, one-line help shown by --help without importing it)
COMMANDS: dict[str, tuple[str, str, str]] = {
    "validate": (
        "hexa_check.cli.validate_cmd",
        "validate",
        "Check trajectory files: index, braking, limits (CI gate).",
    ),
    "simulate": (
        "hexa_check.cli.simulate_cmd",
        "simulate",
        "Replay programmes through the simulated Hexa with the online supervisor.",
    ),
    "replay": (
        "hexa_check.cli.replay_cmd",
        "replay",
        "Audit joint logs recorded on the robot: index, braking, findings.",
    ),
    "inspect": ("hexa_check.cli.inspect_cmd", "inspect", "The singularity index and leg state at one or more poses."),
    "escape": ("hexa_check.cli.escape_cmd", "escape", "Escape along the gradient of I from a pose (paper eq. 19)."),
    "map": (
        "hexa_check.cli.map_cmd",
        "map_command",
        "Map I over a workspace slice: singular regions and reach (SVG, PNG, HTML).",
    ),
    "robot": ("hexa_check.cli.robot_cmd", "robot", "Show a robot description or export its URDF or MJCF."),
    "schema": ("hexa_check.cli.schema_cmd", "schema", "Print the JSON Schema of trajectory files or reports."),
}


class LazyGroup(click.Group):
    """A group that imports a command's module the first time the command is used."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return [name for name in COMMANDS if _available(name)]

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        if cmd_name not in COMMANDS or not _available(cmd_name):
            return None
        module, attribute, _ = COMMANDS[cmd_name]
        command: click.Command = getattr(importlib.import_module(module), attribute)
        return command

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        rows = [(name, COMMANDS[name][2]) for name in self.list_commands(ctx)]
        with formatter.section("Commands"):
            formatter.write_dl(rows)


def _available(name: str) -> bool:
    module = COMMANDS[name][0]
    return importlib.util.find_spec(module) is not None


@click.group(
    cls=LazyGroup,
    context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100},
    epilog="""\b
Examples:
  hexa-check inspect --pose 0 0 400 0 25 0 --units mm,deg
  hexa-check validate trajectories/*.yaml --format json -o reports/result.json
  hexa-check robot show --robot hexa

Exit codes: 0 safe, 1 findings (unsafe), 2 usage, input or internal error.""",
)
@click.version_option(__version__, prog_name="hexa-check")
def cli() -> None:
    """hexa-check: offline trajectory validator for parallel robots (Hexa, Gough-Stewart hexapods, linear Hexas).

    Samples the power-inspired singularity index I = sqrt(lambda_min) [m] along a programme at
    the controller rate and flags every stretch where the robot falls below the stop threshold
    (0.029 m) or could not brake in time.
    """


def _shared(defaults: dict[str, Any]) -> dict[str, Any]:
    """The configuration keys that simulate and replay share with validate."""
    return {k: v for k, v in defaults.items() if k in ("fmt", "robot_ref", "rate_hz", "locks", "stop_model")}


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return (and exit with) an :class:`ExitCode`.

    As the program itself (``argv`` None: the console script, ``python -m``), it ends without
    the interpreter's teardown (:func:`_leave`); called with an argument list, it raises
    ``SystemExit`` as usual.
    """
    code = run(argv)
    if argv is None:
        _leave(int(code))
    sys.exit(int(code))


def _leave(code: int) -> None:
    """End the process now with ``code``, skipping the interpreter's teardown, once the output is out.

    Tearing down the modules numba loads (over 100 000 objects, traversed by the garbage
    collector several times over) took about 0.3 s of every run after the last output. The
    report files are closed by then (written whole, :mod:`hexa_check.atomic`); stdout and stderr
    are flushed here. The usual exit is kept where something may still have to run at exit: a
    profiler or tracer (``python -m cProfile``, coverage), ``python -i``, a failed flush (a closed
    pipe), or ``HEXA_CHECK_DEBUG``.
    """
    if sys.getprofile() is not None or sys.gettrace() is not None or sys.flags.inspect:
        return
    if os.environ.get("HEXA_CHECK_DEBUG"):
        return
    try:
        for stream in (sys.stdout, sys.stderr):
            if stream is not None:
                stream.flush()
    except (OSError, ValueError):  # a closed pipe or stream: let the interpreter report it as before
        return
    os._exit(code)


def run(argv: list[str] | None = None) -> int:
    """Run the command line and return the exit code without exiting (tests use this)."""
    from hexa_check.heap import tune_process_memory

    tune_process_memory()  # before numpy is imported and the row kernels' threads start
    try:
        from hexa_check.config import Config, config_defaults_for_validate, load_config

        try:
            config = load_config()  # hexa-check.toml or [tool.hexa-check]; command-line options win
        except HexaCheckError:
            words = sys.argv[1:] if argv is None else argv
            if not {"-h", "--help", "--version"} & set(words):
                raise
            config = Config()  # help and the version need no configuration, a broken one included
        defaults = config_defaults_for_validate(config)
        result: Any = cli.main(
            args=argv,
            prog_name="hexa-check",
            standalone_mode=False,
            default_map={"validate": defaults, "simulate": _shared(defaults), "replay": _shared(defaults)},
            obj=config,
        )
    except HexaCheckError as exc:  # "file:line: what is wrong, what was expected"
        click.echo(str(exc), err=True)
        return ExitCode.ERROR
    except click.exceptions.Exit as exc:
        return int(exc.exit_code)
    except click.Abort:
        click.echo("hexa-check: aborted", err=True)
        return ExitCode.ERROR
    except click.ClickException as exc:
        exc.show()
        return ExitCode.ERROR
    except BrokenPipeError:
        return ExitCode.ERROR
    except Exception as exc:  # anything else is our bug: say so, in one line
        if os.environ.get("HEXA_CHECK_DEBUG"):
            raise
        click.echo(
            f"hexa-check: internal error: {type(exc).__name__}: {exc} (set HEXA_CHECK_DEBUG=1 for a traceback)",
            err=True,
        )
        return ExitCode.ERROR
    return int(result) if isinstance(result, int) else ExitCode.SAFE


if __name__ == "__main__":
    main()
