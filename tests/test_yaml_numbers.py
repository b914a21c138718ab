"""The located YAML loader reads every scalar as PyYAML does (its fast path for plain numbers included)."""

from __future__ import annotations

import re

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from hexa_check.errors import InputError
from hexa_check.yaml_source import load_yaml_text

EDGE_CASES = [
    "0", "-0", "+7", "017", "0x1f", "0b101", "0o17", "1_000", "1.5", "-0.0", "+.5", ".5", "1e3", "1.0e3",
    "1.0E-3", "1.e+5", "3.", "-3.25e-2", ".inf", "-.inf", ".nan", "1:30", "1:30.5", "00.1", "007",
    "1_000.5", "12345678901234567890", "1.7976931348623157e309", "4.9e-324", "'12'", '"1.5"', "~", "yes",
    '!!int "12"', '!!float "1"', "!!float 3",
]  # fmt: skip


#: numbers only YAML 1.1 reads so (octal 017, 0x1f, 0b101, 1_000, base-60 1:30): refused, not read
_YAML11_ONLY = re.compile(
    r"(!!(int|float) )?[-+]?(0[0-9_]+|0x[0-9a-fA-F_]+|0b[01_]+|[0-9][0-9_]*(:[0-5]?[0-9])+(\.[0-9_]*)?"
    r"|[0-9]*_[0-9_]*(\.[0-9_]*)?([eE][-+][0-9]+)?|[0-9_]*\.[0-9]*_[0-9_]*([eE][-+][0-9]+)?)"
)


def _same(text: str) -> None:
    doc = f"a: {text}\nb: [{text}, {text}]\n"
    reference = yaml.load(doc, Loader=yaml.SafeLoader)
    if (
        isinstance(reference["a"], (int, float))
        and _YAML11_ONLY.fullmatch(text)
        and not re.fullmatch(r"0+\.[0-9]*", text)
    ):
        with pytest.raises(InputError, match=r"in YAML 1\.1 \(.*\): ambiguous, write "):
            load_yaml_text(doc, "x.yaml")
        return
    if re.fullmatch(r"[-+]?0o[0-7]+", text):  # YAML 1.2 octal: text to PyYAML, the number it means here
        assert load_yaml_text(doc, "x.yaml")["a"] == int(text.replace("0o", ""), 8)
        return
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
    with pytest.raises(InputError, match=r"cannot read value '1\.5'") as info:
        load_yaml_text("a: 1\nb: !!int 1.5\n", "x.yaml")
    assert info.value.line == 2


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("010", "'010' is 8 in YAML 1.1 (octal): ambiguous, write 10 for decimal, or 0o10 for octal"),
        ("1:30", "'1:30' is 90 in YAML 1.1 (base 60): ambiguous, write 90, or quote it for a text"),
        ("0x10", "'0x10' is 16 in YAML 1.1 (hexadecimal): ambiguous, write 16"),
        ("1_0", "'1_0' is 10 in YAML 1.1 (digit separators): ambiguous, write 10"),
        ("!foo 3", "unknown tag '!foo', expected no tag (plain YAML values)"),
        ("!foo {rate: 1}", "unknown tag '!foo', expected no tag (plain YAML values)"),
        ("!!binary aGk=", "unknown tag '!!binary', expected no tag (plain YAML values)"),
    ],
)
def test_yaml11_only_readings_and_unknown_tags_are_located_errors(text: str, message: str) -> None:
    """0.1.0 read 010 as 8, 1:30 as 90, 0x10 as 16 and ignored !foo, silently."""
    with pytest.raises(InputError) as info:
        load_yaml_text(f"version: 1\nrate: {text}\n", "x.yaml")
    assert info.value.message == message
    assert info.value.line == 2


def test_yaml12_octal_reads_as_the_number_it_means() -> None:
    assert load_yaml_text("a: 0o10\nb: -0o17\nc: '0o10'\n", "x.yaml") == {"a": 8, "b": -15, "c": "0o10"}
