"""YAML with line numbers: every mapping and list remembers where its items stand.

Loading is bounded (file size, node count, nesting depth) so that huge files and alias
bombs end in a clear :class:`~hexa_check.errors.InputError`, never in exhausted memory.
Duplicate keys are rejected (PyYAML would silently keep the last one).
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from hexa_check.errors import InputError
from hexa_check.safe_text import token

MAX_FILE_BYTES = 64 * 1024 * 1024  #: any input file (CSV sample files and joint logs)
#: a YAML file: reading YAML costs about 6 us and 400 bytes of memory per number
MAX_YAML_BYTES = 8 * 1024 * 1024
_INT_TAG = "tag:yaml.org,2002:int"
_FLOAT_TAG = "tag:yaml.org,2002:float"
_NUMBER_TAGS = (_INT_TAG, _FLOAT_TAG)
#: decimal integers without a leading zero (YAML 1.1 reads 017 as octal) and decimal floats
_PLAIN_DECIMAL = re.compile(r"[-+]?(?:0|[1-9][0-9]*)|[-+]?[0-9]+\.[0-9]*(?:[eE][-+]?[0-9]+)?")
#: YAML 1.2 octal (0o17): PyYAML (YAML 1.1) reads it as text; read here as the number it means
_OCTAL_12 = re.compile(r"[-+]?0o[0-7]+")
_YAML = "tag:yaml.org,2002:"
#: the tags a plain document resolves to; any other tag (``!foo``, ``!!binary``, ``!!set``) is refused
_KNOWN_TAGS = frozenset(
    _YAML + name for name in ("str", "int", "float", "bool", "null", "map", "seq", "timestamp", "merge", "value")
)
MAX_NODES = 5_000_000
MAX_DEPTH = 64


class LocatedDict(dict):
    """A mapping loaded from YAML; ``line`` of the mapping, ``key_lines[key]`` of each key."""

    file: str
    line: int
    key_lines: dict[str, int]


class LocatedList(list):
    """A sequence loaded from YAML; ``line`` of the sequence, ``item_lines[i]`` of each item."""

    file: str
    line: int
    item_lines: list[int]


def read_text(
    path: str | Path, what: str = "file", max_bytes: int = MAX_FILE_BYTES, of: str = "", advice: str = ""
) -> str:
    """Read a UTF-8 text file of at most ``max_bytes`` (BOM dropped), as an :class:`InputError` on failure.

    Only regular files are read (a FIFO or device is refused before it is opened), never more
    than ``max_bytes`` + 1 bytes, and the file is noted as an input of the run
    (:mod:`hexa_check.input_files`).

    ``of`` and ``advice`` complete the message of a file over the bound (" of YAML", " (use ...)").
    """
    from hexa_check.input_files import read_bounded

    path = Path(path)
    too_big = f"{what} is {{size}} MiB{of}, expected at most {max_bytes // 2**20} MiB{advice}"
    raw = read_bounded(path, what, max_bytes, too_big)
    if raw.startswith(b"\xef\xbb\xbf"):  # a UTF-8 byte order mark: accepted, as every editor writes it
        raw = raw[3:]
    if b"\x00" in raw:
        raise InputError(f"binary data, expected a text {what}", path, 1)
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise InputError(f"not UTF-8 text, expected a text {what}", path, line) from None


def load_yaml(path: str | Path, what: str = "YAML file") -> Any:
    """Load one YAML document from ``path`` into located dicts and lists (at most MAX_YAML_BYTES)."""
    advice = " (long sample lists belong in a CSV file: samples: {file: poses.csv})" if "trajectory" in what else ""
    text = read_text(path, what, MAX_YAML_BYTES, of=" of YAML", advice=advice)
    return load_yaml_text(text, str(path), what)


def _tab_indented(text: str, line: int | None) -> int | None:
    """The line (1-based) at or just before ``line`` whose indentation holds a tab, if any."""
    if line is None:
        return None
    rows = text.splitlines()
    for row in (line, line - 1):
        if 0 < row <= len(rows):
            content = rows[row - 1]
            if "\t" in content[: len(content) - len(content.lstrip(" \t"))]:
                return row
    return None


def load_yaml_text(text: str, file: str, what: str = "YAML file") -> Any:
    """Load one YAML document from ``text``; ``file`` names it in errors, ``what`` says what it should be."""
    import yaml

    loader_cls = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    if not text.strip():
        raise InputError("empty file, expected a YAML mapping", file, 1)
    try:
        node = yaml.compose(text, Loader=loader_cls)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "malformed YAML"
        tab = _tab_indented(text, line)
        if tab is not None:
            raise InputError("tabs are not allowed in YAML indentation, expected spaces", file, tab) from None
        raise InputError(f"malformed YAML: {problem}", file, line) from None
    except yaml.reader.ReaderError as exc:  # a character YAML does not allow
        line = text[: exc.position].count("\n") + 1
        raise InputError(
            f"{exc.reason} (character {exc.character!r}): control characters are not allowed in YAML", file, line
        ) from None
    except yaml.YAMLError as exc:
        raise InputError(f"malformed YAML: {exc}", file) from None
    if node is None:
        raise InputError("empty document, expected a YAML mapping", file, 1)
    # aliases need anchors: without one, the builder's own count bounds the document
    size = _expanded_size(node, {}, file) if "&" in text else 0
    if size > MAX_NODES:
        raise InputError(
            f"more than {MAX_NODES} YAML nodes once aliases are expanded (an alias bomb?), expected a bounded file",
            file,
            node.start_mark.line + 1,
        )
    if not isinstance(node, yaml.MappingNode):
        kind = "a list" if isinstance(node, yaml.SequenceNode) else f"the value {token(node.value)}"
        raise InputError(
            f"{what}: expected a mapping, got {kind} (the top level must be key: value lines)",
            file,
            node.start_mark.line + 1,
        )
    builder = _Builder(file, loader_cls(""))
    return builder.build(node, 0)


def _expanded_size(node: Any, memo: dict[int, int], file: str, depth: int = 0) -> int:
    """Node count of the document with every alias expanded, without expanding it (memoised)."""
    import yaml

    key = id(node)
    if key in memo:
        return memo[key]
    if depth > MAX_DEPTH:
        raise InputError(f"nesting deeper than {MAX_DEPTH} levels", file, node.start_mark.line + 1)
    memo[key] = MAX_NODES + 1  # a node reached again while being counted: a cycle
    if isinstance(node, yaml.MappingNode):
        total = 1 + sum(
            _expanded_size(k, memo, file, depth + 1) + _expanded_size(v, memo, file, depth + 1) for k, v in node.value
        )
    elif isinstance(node, yaml.SequenceNode):
        total = 1 + sum(_expanded_size(item, memo, file, depth + 1) for item in node.value)
    else:
        total = 1
    memo[key] = min(total, 10 * MAX_NODES)
    return memo[key]


class _Builder:
    def __init__(self, file: str, loader: Any):
        self.file = file
        self.loader = loader
        self.count = 0

    def build(self, node: Any, depth: int) -> Any:
        import yaml

        self.count += 1
        line = node.start_mark.line + 1
        if self.count > MAX_NODES:
            raise InputError(
                f"more than {MAX_NODES} YAML nodes (aliases expanded), expected a bounded file",
                self.file,
                line,
            )
        if depth > MAX_DEPTH:
            raise InputError(f"nesting deeper than {MAX_DEPTH} levels", self.file, line)
        if node.tag not in _KNOWN_TAGS:
            raise InputError(
                f"unknown tag {node.tag.replace(_YAML, '!!')!r}, expected no tag (plain YAML values)", self.file, line
            )
        if isinstance(node, yaml.MappingNode):
            out = LocatedDict()
            out.file, out.line, out.key_lines = self.file, line, {}
            for key_node, value_node in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    raise InputError("YAML merge keys (<<) are not supported", self.file, line)
                key = self.build(key_node, depth + 1)
                if not isinstance(key, str):
                    raise InputError(f"key {token(key)} is not a string", self.file, key_node.start_mark.line + 1)
                if key in out:
                    raise InputError(
                        f"duplicate key {key!r} (first on line {out.key_lines[key]})",
                        self.file,
                        key_node.start_mark.line + 1,
                    )
                out[key] = self.build(value_node, depth + 1)
                out.key_lines[key] = key_node.start_mark.line + 1
            return out
        if isinstance(node, yaml.SequenceNode):
            seq = LocatedList()
            seq.file, seq.line, seq.item_lines = self.file, line, []
            for item in node.value:
                seq.append(self.build(item, depth + 1))
                seq.item_lines.append(item.start_mark.line + 1)
            return seq
        if node.tag == _YAML + "str" and not node.style and _OCTAL_12.fullmatch(node.value):
            return int(node.value.replace("0o", "", 1), 8)
        if node.tag in _NUMBER_TAGS and not _PLAIN_DECIMAL.fullmatch(node.value):
            _refuse_yaml11_number(node, self.file, line)
        if node.tag in _NUMBER_TAGS and _PLAIN_DECIMAL.fullmatch(node.value):
            # the common case, a decimal number: what PyYAML's constructor returns, 20x faster
            try:
                return int(node.value) if node.tag == _INT_TAG else float(node.value)
            except ValueError:  # e.g. !!int 1.5: the constructor says what is wrong
                pass
        try:
            return self.loader.construct_object(node, deep=True)
        except Exception as exc:  # a constructor error is a malformed scalar
            raise InputError(f"cannot read value {token(node.value)}: {exc}", self.file, line) from None


def _refuse_yaml11_number(node: Any, file: str, line: int) -> None:
    """Raise for a number only YAML 1.1 reads so (``010`` -> 8, ``1:30`` -> 90, ``0x10``, ``1_0``).

    YAML 1.2 and most people read these as something else (ten, a time, text): a value that two
    readers disagree on is refused, with the spelling that means what was meant.
    """
    import yaml

    text = node.value
    digits = text.lstrip("+-")
    octal = node.tag == _INT_TAG and digits[:1] == "0" and len(digits) > 1 and digits[1:2] not in ("x", "b")
    if not ("_" in text or ":" in text or digits.startswith(("0x", "0b")) or octal):
        return
    try:
        value = yaml.SafeLoader("").construct_object(node, deep=True)
    except Exception:  # unreadable anyway: the constructor's message says why
        return
    if "_" in text:
        kind, write = "digit separators", text.replace("_", "")
    elif ":" in text:
        kind, write = "base 60", f"{value!r}, or quote it for a text"
    elif octal:
        sign, plain = text[: len(text) - len(digits)], digits.lstrip("0") or "0"
        kind, write = "octal", f"{sign}{plain} for decimal, or {sign}0o{plain} for octal"
    else:
        kind, write = ("hexadecimal" if "x" in digits else "binary"), f"{value!r}"
    raise InputError(f"{text!r} is {value!r} in YAML 1.1 ({kind}): ambiguous, write {write}", file, line)


# --- typed accessors -------------------------------------------------------------------


def line_of(container: Any, key: str | int | None = None) -> int | None:
    """The line of ``container[key]`` (or of the container), when known."""
    if isinstance(container, LocatedDict):
        if key is None:
            return container.line
        return container.key_lines.get(str(key), container.line)
    if isinstance(container, LocatedList):
        if isinstance(key, int) and 0 <= key < len(container.item_lines):
            return container.item_lines[key]
        return container.line
    return None


def file_of(container: Any, default: str | None = None) -> str | None:
    """The file a located container was loaded from."""
    return getattr(container, "file", default)


def require_mapping(value: Any, what: str, file: str | None, line: int | None) -> LocatedDict:
    """``value`` must be a mapping."""
    if not isinstance(value, dict):
        raise InputError(f"{what}: expected a mapping, got {_kind(value)}", file, line)
    if not isinstance(value, LocatedDict):
        located = LocatedDict(value)
        located.file, located.line, located.key_lines = file or "", line or 0, {}
        return located
    return value


def check_keys(mapping: LocatedDict, what: str, required: Iterable[str], optional: Iterable[str] = ()) -> None:
    """Reject unknown keys (with a "did you mean") and report missing required ones."""
    required = list(required)
    allowed = required + list(optional)
    for key in mapping:
        if key not in allowed:
            hint = difflib.get_close_matches(key, allowed, n=1)
            known = ", ".join(dict.fromkeys(allowed))  # (a key may be both required and optional)
            suggestion = f"; did you mean {hint[0]!r}?" if hint else f"; expected one of {known}"
            raise InputError(f"{what}: unknown key {key!r}{suggestion}", mapping.file, line_of(mapping, key))
    for key in required:
        if key not in mapping:
            raise InputError(f"{what}: missing key {key!r}", mapping.file, mapping.line)


def get_number(
    mapping: LocatedDict,
    key: str,
    what: str,
    *,
    minimum: float | None = None,
    maximum: float | None = None,
    strict_min: bool = False,
    default: float | None = None,
) -> float:
    """A finite number ``mapping[key]`` inside the given bounds."""
    if key not in mapping:
        if default is None:
            raise InputError(f"{what}: missing key {key!r}", mapping.file, mapping.line)
        return default
    return as_number(
        mapping[key],
        f"{what}.{key}",
        mapping.file,
        line_of(mapping, key),
        minimum=minimum,
        maximum=maximum,
        strict_min=strict_min,
    )


#: what YAML 1.2 and JSON read as a number but YAML 1.1 as text: 1e2, -3E-4 (no decimal point)
_EXPONENT_WITHOUT_DOT = re.compile(r"[-+]?[0-9]+[eE][-+]?[0-9]+")


def as_number(
    value: Any,
    what: str,
    file: str | None,
    line: int | None,
    *,
    minimum: float | None = None,
    maximum: float | None = None,
    strict_min: bool = False,
) -> float:
    """``value`` as a finite float inside the given bounds, else :class:`InputError`."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        hint = ""
        if isinstance(value, str) and _EXPONENT_WITHOUT_DOT.fullmatch(value.strip()):
            mantissa, _, exponent = value.strip().lower().partition("e")
            hint = f" (YAML 1.1 reads an exponent without a decimal point as text: write {mantissa}.0e{exponent})"
        raise InputError(f"{what}: expected a number, got {_kind(value)}{hint}", file, line)
    try:
        number = float(value)
    except OverflowError:  # an integer of hundreds of digits
        raise InputError(
            f"{what}: expected a finite number, got an integer of {len(str(abs(value)))} digits", file, line
        ) from None
    if not math.isfinite(number):
        raise InputError(f"{what}: expected a finite number, got {value}", file, line)
    if minimum is not None and (number < minimum or (strict_min and number <= minimum)):
        relation = ">" if strict_min else ">="
        raise InputError(f"{what}: expected a number {relation} {minimum:g}, got {number:g}", file, line)
    if maximum is not None and number > maximum:
        raise InputError(f"{what}: expected a number <= {maximum:g}, got {number:g}", file, line)
    return number


def as_vector(value: Any, size: int, what: str, file: str | None, line: int | None) -> list[float]:
    """``value`` as a list of ``size`` finite numbers."""
    if not isinstance(value, list) or len(value) != size:
        got = f"{len(value)} items" if isinstance(value, list) else _kind(value)
        raise InputError(f"{what}: expected a list of {size} numbers, got {got}", file, line)
    lines = value.item_lines if isinstance(value, LocatedList) else [line] * size
    return [as_number(v, f"{what}[{i}]", file, lines[i] or line) for i, v in enumerate(value)]


def _kind(value: Any) -> str:
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return f"a boolean ({value})"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, str):
        return f"the text {value!r}" if len(value) < 40 else "a text"
    return token(value)
