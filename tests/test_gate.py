"""gate.py: the table of statuses to exit codes (an unknown verdict never passes).

Focused for mutation testing (``make mutation``, docs/mutation.md); moved from test_mutation_targets.py.
"""

from __future__ import annotations

import pytest

from hexa_check.exit_codes import ExitCode
from hexa_check.gate import exit_code


@pytest.mark.parametrize(
    ("statuses", "expected"),
    [
        ([], ExitCode.ERROR),
        (["safe"], ExitCode.SAFE),
        (["safe", "safe"], ExitCode.SAFE),
        (["unsafe"], ExitCode.FINDINGS),
        (["safe", "unsafe"], ExitCode.FINDINGS),
        (["unsafe", "safe"], ExitCode.FINDINGS),
        (["error"], ExitCode.ERROR),
        (["safe", "error"], ExitCode.ERROR),
        (["unsafe", "error", "safe"], ExitCode.ERROR),
        (["safe", "unknown"], ExitCode.ERROR),  # an unknown verdict never passes
        (["skipped"], ExitCode.ERROR),
    ],
)
def test_gate_table(statuses: list[str], expected: ExitCode) -> None:
    assert exit_code(statuses) == expected
    assert exit_code(iter(statuses)) == expected  # a generator is read once
    assert int(exit_code(statuses)) == int(expected)
