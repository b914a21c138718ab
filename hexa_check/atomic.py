"""Outputs are written whole or not at all: a temporary file in the same folder, then rename.

Only a regular file (or a new one) is replaced that way. A device or a FIFO (``-o /dev/null``,
``/dev/stdout``, a named pipe read by another process) is written into directly and never
replaced; a symbolic link to a regular file keeps being a link (its target is replaced). No output
overwrites an input of the run (:func:`hexa_check.input_files.refuse_input`). Temporaries are
named ``.<name>.<pid>.<random>.tmp``; those left by a killed run are removed by the next write
into the same folder and name.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import stat
import tempfile
import time
from pathlib import Path

from hexa_check.errors import InputError

STALE_TMP_S = 3600.0  #: a temporary of ours older than this [s] is stale even if its pid is alive (reused)


def write_text_atomic(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically, creating its folder; return the path."""
    return write_bytes_atomic(path, text.encode("utf-8", errors="backslashreplace"))


def write_bytes_atomic(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path``: atomically for files (temp file + fsync + os.replace),
    directly into devices and FIFOs; never over one of the run's inputs."""
    from hexa_check.input_files import kind_of, refuse_input

    path = Path(path)
    refuse_input(path)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        info = None
    except OSError as exc:
        raise InputError(f"cannot write output: {exc.strerror}", path) from None
    if info is not None and stat.S_ISDIR(info.st_mode):
        raise InputError("cannot write output: is a directory, expected an output file", path)
    if info is not None and (stat.S_ISCHR(info.st_mode) or stat.S_ISFIFO(info.st_mode)):
        _write_into(path, data, kind_of(info.st_mode))
        return path
    if info is not None and stat.S_ISREG(info.st_mode) and _through_dev_or_proc(path):
        _write_standard(path, info, data)  # /dev/stdout redirected to a file: write through fd 1, in order
        return path
    if info is not None and not stat.S_ISREG(info.st_mode):
        raise InputError(
            f"cannot write output: is {kind_of(info.st_mode)}, expected a file (refused, not replaced)", path
        )
    target = Path(os.path.realpath(path)) if path.is_symlink() else path  # keep the link, replace its target
    make_folder(target.parent)
    _remove_stale_temporaries(target)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.{os.getpid()}.", suffix=".tmp", dir=target.parent)
    except OSError as exc:
        raise InputError(f"cannot write output: {exc.strerror}", path) from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, target)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError):
            raise InputError(f"cannot write output: {exc.strerror}", path) from None
        raise
    return path


def _write_into(path: Path, data: bytes, kind: str, append: bool = False) -> None:
    """Write into a device or FIFO without replacing it; a FIFO nobody reads is refused, not waited on."""
    flags = os.O_WRONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0) | (os.O_APPEND if append else 0)
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        if exc.errno == errno.ENXIO:
            raise InputError(
                f"is {kind} that nobody reads, expected an output file or a FIFO with a reader", path
            ) from None
        raise InputError(f"cannot write output: {exc.strerror}", path) from None
    try:
        os.set_blocking(fd, True)  # a reader is there: wait for it to take the data
        view = memoryview(data)
        while view:
            written = os.write(fd, view)
            view = view[written:]
    except OSError as exc:
        if exc.errno == errno.ENOSPC:
            raise InputError(f"cannot write output: no space left on {kind}", path) from None
        raise InputError(f"cannot write output into {kind}: {exc.strerror}", path) from None
    finally:
        with contextlib.suppress(OSError):
            os.close(fd)


def _through_dev_or_proc(path: Path) -> bool:
    """Whether ``path`` or a link on the way to its file lies in /dev or /proc (``/dev/stdout``)."""
    current = os.path.abspath(path)
    for _ in range(40):
        if current.startswith(("/dev/", "/proc/")):
            return True
        if not os.path.islink(current):
            return False
        current = os.path.normpath(os.path.join(os.path.dirname(current), os.readlink(current)))
    return False


def _write_standard(path: Path, info: os.stat_result, data: bytes) -> None:
    """Write into the regular file behind ``/dev/stdout``-like ``path``: through the process's own
    stdout or stderr when that is the file (so the text lands after what was printed), else appended."""
    import sys

    for stream, fd in ((sys.stdout, 1), (sys.stderr, 2)):
        try:
            same = os.path.samestat(os.fstat(fd), info)
        except OSError:
            continue
        if same:
            with contextlib.suppress(Exception):
                stream.flush()
            try:
                view = memoryview(data)
                while view:
                    view = view[os.write(fd, view) :]
            except OSError as exc:
                raise InputError(f"cannot write output: {exc.strerror}", path) from None
            return
    _write_into(path, data, "the file behind it", append=True)


def make_folder(folder: str | Path) -> None:
    """Create ``folder`` and its parents; a path through ``..`` must exist up to its last ``..``.

    ``sub/../../x`` would otherwise create a stray ``sub/`` on the way (the shell would refuse it).
    """
    folder = Path(folder)
    parts = folder.parts
    if ".." in parts:
        last = len(parts) - 1 - parts[::-1].index("..")
        through = Path(*parts[: last + 1])
        if not through.is_dir():
            missing = next(
                (Path(*parts[: k + 1]) for k in range(last) if parts[k] != ".." and not Path(*parts[: k + 1]).is_dir()),
                through,
            )
            raise InputError(f"folder {str(missing)!r} does not exist, expected an existing path before '..'", folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise InputError("is not a folder, expected a folder for the output", folder) from None
    except OSError as exc:
        raise InputError(f"cannot create output folder: {exc.strerror}", folder) from None


def check_folder(folder: str | Path) -> None:
    """An :class:`InputError` now if ``folder`` could not be created or written later: a file in
    its place or on its path, or its nearest existing folder not writable (read-only, no
    permission). Nothing is created: a run checks its output folders before its work."""
    folder = Path(folder)
    existing = folder
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise InputError("is not a folder, expected a folder for the output", existing)
    if not os.access(existing, os.W_OK | os.X_OK):
        what = "cannot write into it" if existing == folder else f"cannot create it in {str(existing)!r}"
        raise InputError(f"output folder: {what} (read-only or no permission)", folder)


def _remove_stale_temporaries(target: Path) -> None:
    """Remove ``.<name>.<pid>.<random>.tmp`` (and 0.1.0's ``.<name>.<random>.tmp``) left by a dead run.

    Only temporaries of this very output name are touched: one of a live process younger than
    :data:`STALE_TMP_S` is left alone; one without a pid (0.1.0) only once older than that.
    """
    pattern = re.compile(rf"\.{re.escape(target.name)}\.(?:(\d+)\.)?[A-Za-z0-9_]{{8}}\.tmp")
    try:
        names = os.listdir(target.parent)
    except OSError:
        return
    now = time.time()
    for name in names:
        match = pattern.fullmatch(name)
        if not match:
            continue
        tmp = target.parent / name
        try:
            info = os.lstat(tmp)
        except OSError:
            continue
        if not stat.S_ISREG(info.st_mode):
            continue
        old = now - info.st_mtime > STALE_TMP_S
        pid = int(match.group(1)) if match.group(1) else None
        if old or (pid is not None and pid != os.getpid() and not _alive(pid)):
            with contextlib.suppress(OSError):
                os.unlink(tmp)


def _alive(pid: int) -> bool:
    """Whether process ``pid`` exists (on this machine)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True
    return True
