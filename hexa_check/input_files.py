"""Reading input files, bounded, and remembering them so that no output ever overwrites one.

Every input (trajectory, robot file, samples CSV, joint log, pose file, configuration) is read by
:func:`read_bounded`: it must be a regular file (a FIFO, a device or a socket is refused before it
is opened, so an unfed FIFO cannot hang the run and ``/dev/zero`` cannot fill memory), and at most
``max_bytes`` + 1 bytes are ever read, even if the file grows while it is read.

Each file read is noted (device and inode, and resolved path) in a per-process registry;
:func:`refuse_input` is called before any output is written (report, HTML page, proposal, log).
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from hexa_check.errors import InputError

_READ: dict[tuple[int, int], str] = {}  #: (st_dev, st_ino) -> the path as given, of every input read


def kind_of(mode: int) -> str:
    """What a file of ``st_mode`` is, in words ("a FIFO", "a character device", ...)."""
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode):
        return "a character device"
    if stat.S_ISBLK(mode):
        return "a block device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    if stat.S_ISDIR(mode):
        return "a directory"
    return "not a regular file"


def read_bounded(path: str | Path, what: str, max_bytes: int, size_message: str) -> bytes:
    """The bytes of the regular file ``path`` (at most ``max_bytes``), noted as an input of the run.

    ``size_message`` is the error for a file over the bound; ``{size}`` in it is replaced by the
    size in MiB. Raises :class:`InputError` for what is not a regular file, before opening it.
    """
    path = Path(path)
    try:
        info = os.stat(path)  # follows symlinks; does not open (opening a FIFO would block)
        if stat.S_ISDIR(info.st_mode):
            raise IsADirectoryError
        if not stat.S_ISREG(info.st_mode):
            raise InputError(
                f"is {kind_of(info.st_mode)}, expected a regular {what} (a pipe or device is not read; "
                "write it to a file first)",
                path,
            )
        if info.st_size > max_bytes:
            raise InputError(size_message.replace("{size}", f"{info.st_size / 2**20:.1f}"), path)
        # O_NONBLOCK: should the file have been swapped for a FIFO since the stat, open still returns
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
        try:
            opened = os.fstat(fd)
            if not stat.S_ISREG(opened.st_mode):
                raise InputError(f"is {kind_of(opened.st_mode)}, expected a regular {what}", path)
            chunks, total = [], 0
            while total <= max_bytes:
                chunk = os.read(fd, min(1 << 20, max_bytes + 1 - total))
                if not chunk:
                    break
                chunks.append(chunk)
                total += len(chunk)
        finally:
            os.close(fd)
    except IsADirectoryError:
        raise InputError(f"is a directory, expected a {what}", path) from None
    except FileNotFoundError:
        raise InputError(f"no such {what}", path) from None
    except PermissionError:
        raise InputError(f"cannot read {what}: permission denied", path) from None
    except OSError as exc:
        raise InputError(f"cannot read {what}: {exc.strerror}", path) from None
    if total > max_bytes:  # grew while being read
        raise InputError(size_message.replace("{size}", f"more than {max_bytes / 2**20:.1f}"), path)
    note_input(path, opened)
    return b"".join(chunks)


def note_input(path: str | Path, info: os.stat_result | None = None) -> None:
    """Remember ``path`` as an input of this run (no output may replace it)."""
    try:
        info = info or os.stat(path)
    except OSError:
        return
    _READ.setdefault((info.st_dev, info.st_ino), str(path))


def inputs_read() -> dict[tuple[int, int], str]:
    """Every input noted so far in this process: (device, inode) -> path as given."""
    return dict(_READ)


def merge_inputs(noted: dict[tuple[int, int], str]) -> None:
    """Add inputs noted in a worker process to this process's registry."""
    for key, path in noted.items():
        _READ.setdefault(key, path)


def input_at(path: str | Path) -> str | None:
    """The input of this run that ``path`` is (same file once links are followed), or None."""
    try:
        info = os.stat(path)
    except OSError:
        return None
    return _READ.get((info.st_dev, info.st_ino))


def refuse_input(path: str | Path, what: str = "output") -> None:
    """Raise :class:`InputError` when writing ``path`` would overwrite one of the run's inputs."""
    source = input_at(path)
    if source is not None:
        same = "" if os.path.abspath(source) == os.path.abspath(path) else f" ({source})"
        raise InputError(f"is an input of this run{same}; expected a new {what} file, not one the run reads", path)


def same_file(a: str | Path, b: str | Path) -> bool:
    """Whether paths ``a`` and ``b`` name one file (resolved; compared as given where they cannot be)."""
    try:
        return Path(a).resolve() == Path(b).resolve()
    except (OSError, ValueError):
        return str(a) == str(b)
