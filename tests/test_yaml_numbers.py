"""The located YAML loader reads every scalar as PyYAML does (its fast path for plain numbers included)."""

from __future__ import annotations

import yaml
from hypothesis import given
from hypothesis import strategies as st

from hexa_check.yaml_source import load_yaml_text

EDGE_CASES = [
    "0", "-0", "+7", "017", "0x1f", "0b101", "0o17", "1_000", "1.5", "-0.0", "+.5", ".5", "1e3", "1.0e3",
    "1.0E-3", "1.e+5", "3.", "-3.25e-2", ".inf", "-.inf", ".nan", "1:30", "1:30.5", "00.1", "007",
    "1_000.5", "12345678901234567890", "1.7976931348623157e309", "4.9e-324", "'12'", '"1.5"', "~", "yes",
    '!!int "12"', '!!float "1"', "!!float 3",
]  # fmt: skip


def _same(text: str) -> None:
    doc = f"a: {text}\nb: [{text}, {text}]\n"
    reference = yaml.load(doc, Loader=yaml.SafeLoader)
    got = load_yaml_text(doc, "x.yaml")
    assert repr(got["a"]) == repr(reference["a"]) and type(got["a"]) is type(reference["a"]), text
    assert repr(list(got["b"])) == repr(reference["b"]), text


def test_edge_cases_read_as_pyyaml_reads_them() -> None:
    for text in EDGE_CASES:
        _same(text)


@given(
    st.from_regex(r"\A[-+]?[0-9_]{0,4}(\.[0-9_]{0,4})?([eE][-+]?[0-9]{1,3})?\Z", fullmatch=True).filter(
        lambda s: s not in ("", "-", "+") and not s.startswith("_")
    )
)
def test_number_like_scalars_read_as_pyyaml_reads_them(text: str) -> None:
    _same(text)


@given(st.floats(allow_nan=False) | st.integers(min_value=-(10**30), max_value=10**30))
def test_numbers_written_by_pyyaml_come_back(value: float | int) -> None:
    _same(yaml.safe_dump(value).removesuffix("\n...\n").strip())


def test_a_tagged_number_that_is_not_one_is_a_located_error() -> None:
    import pytest

    from hexa_check.errors import InputError

    with pytest.raises(InputError, match=r"cannot read value '1\.5'") as info:
        load_yaml_text("a: 1\nb: !!int 1.5\n", "x.yaml")
    assert info.value.line == 2
