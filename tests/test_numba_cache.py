"""The numba cache folder is versioned by every kernel module's source (hexa_check.numba_cache).

Numba checks only the compiled function's own file; an inlined helper from another file (``leg``
in ``direct_kernel``) could change under a stale cached build. These tests edit nothing in the
package: they check the version covers every module that uses numba, and that it moves when one
of them changes (on a copy).
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import pytest

import hexa_check
from hexa_check import numba_cache
from hexa_check.numba_cache import KERNEL_MODULES, kernel_version

PACKAGE = Path(hexa_check.__file__).resolve().parent
#: a module compiles or inlines numba code when it imports numba or decorates with kernel/inline
_USES_NUMBA = re.compile(r"^\s*(from numba\b|import numba\b|@_?(kernel|inline)\b)", re.MULTILINE)


def test_the_version_covers_every_module_that_uses_numba() -> None:
    users = {
        p.relative_to(PACKAGE).as_posix()
        for p in PACKAGE.rglob("*.py")
        if "__pycache__" not in p.parts and _USES_NUMBA.search(p.read_text(encoding="utf-8"))
    }
    assert users, "the scan found no kernel module"
    assert users - {"kinematics/kernels.py"} <= set(KERNEL_MODULES), users - set(KERNEL_MODULES)
    assert all((PACKAGE / name).is_file() for name in KERNEL_MODULES)
    assert "kinematics/status.py" in KERNEL_MODULES  # constants numba freezes into the builds


@pytest.mark.parametrize("name", ["kinematics/leg_ik.py", "kinematics/jit.py", "braking/windows.py"])
def test_a_change_of_any_kernel_source_changes_the_version(tmp_path: Path, name: str) -> None:
    copy = tmp_path / "hexa_check"
    for module in KERNEL_MODULES:
        (copy / module).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(PACKAGE / module, copy / module)
    assert kernel_version(copy) == kernel_version(PACKAGE)
    (copy / name).write_text((copy / name).read_text() + "\n# changed\n")
    assert kernel_version(copy) != kernel_version(PACKAGE)


def test_the_cache_folder_ends_in_the_version_and_is_set_once(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    import numba.core.config as config

    monkeypatch.setattr(config, "CACHE_DIR", config.CACHE_DIR)
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "mine"))
    folder = numba_cache.ensure_cache_dir()
    assert folder == str(tmp_path / "mine" / f"hexa-check-{kernel_version()}")
    assert folder == config.CACHE_DIR
    assert numba_cache.ensure_cache_dir() is None  # a worker process inherits it as it is
    assert numba_cache.ensure_cache_dir() is None
    assert os.environ["NUMBA_CACHE_DIR"] == folder
