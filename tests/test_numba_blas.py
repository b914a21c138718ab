"""numba's BLAS check without scipy.linalg (hexa_check/numba_blas.py): a kernel loads, numba still
has its BLAS, and a later ``import scipy.linalg`` is whole. Each case runs in a fresh process."""

from __future__ import annotations

import subprocess
import sys


def _run(code: str) -> list[str]:
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=False)
    assert result.returncode == 0, result.stderr
    return result.stdout.split()


def test_a_kernel_loads_without_scipy_linalg_and_numba_keeps_its_blas() -> None:
    out = _run(
        "import sys\nfrom hexa_check import load_robot\nload_robot('hexa')  # loads the IK kernel\n"
        "import numba.np.arraymath as am\n"
        "print('scipy.linalg' in sys.modules, 'numpy.f2py' in sys.modules, am._HAVE_BLAS,"
        " 'scipy.linalg.cython_blas' in sys.modules)"
    )
    assert out == ["False", "False", "True", "True"]


def test_scipy_linalg_imported_afterwards_is_whole_and_numba_blas_computes() -> None:
    out = _run(
        "import sys\nimport numpy as np\nfrom hexa_check import load_robot\nload_robot('hexa')\n"
        "import numba\n@numba.njit\ndef gram(a):\n    return np.linalg.eigvalsh(a @ a.T)\n"
        "a = np.arange(16.0).reshape(4, 4) % 7 + np.eye(4)\n"
        "print(np.allclose(gram(a), np.linalg.eigvalsh(a @ a.T), rtol=1e-12, atol=1e-12))\n"
        "import scipy.linalg\n"
        "print(scipy.linalg.cython_blas is sys.modules['scipy.linalg.cython_blas'],"
        " scipy.linalg.cython_lapack is sys.modules['scipy.linalg.cython_lapack'])\n"
        "print(np.allclose(scipy.linalg.solve(a, a), np.eye(4), atol=1e-12))\n"
        "from scipy.interpolate import CubicSpline\nprint(float(CubicSpline([0, 1, 2], [0, 1, 0])(1.0)))"
    )
    assert out == ["True", "True", "True", "True", "1.0"]
