"""Text from inputs made safe for every sink: terminal, GitHub annotations, JUnit XML, JSON, HTML.

A file name or a value read from a file may hold anything: bytes that are not UTF-8 (Python
keeps them as lone surrogates, which no UTF-8 sink can encode), control characters (which make
XML unparseable and, as ``ESC [2K``, erase lines on a terminal or in a CI log), bidirectional
overrides, or megabytes of text. :func:`printable` shows each such character as a visible escape
(``\\x1b``, ``\\xff``, ``\\u202e``), :func:`cap` bounds a message, :func:`token` quotes one value
read from a file, capped, so that an error never echoes a file's content beyond the offending token.
"""

from __future__ import annotations

import dataclasses
import re
from typing import Any

MAX_MESSAGE_CHARS = 600  #: an error message, cut beyond this (the file and line stay in front)
MAX_TOKEN_CHARS = 60  #: one value quoted from a file in an error message
MAX_FIELD_CHARS = 4096  #: any text field of a report (a path, a name), cut beyond this

# C0 and C1 controls (tab and newline included: every field is one line), DEL, lone surrogates
# (undecodable bytes of a file name), bidirectional controls, and the two XML non-characters
_UNSAFE = re.compile("[\x00-\x1f\x7f-\x9f\ud800-\udfff\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069\ufffe\uffff]")


def _visible(match: re.Match[str]) -> str:
    code = ord(match.group(0))
    if 0xDC80 <= code <= 0xDCFF:  # a byte that was not UTF-8 (surrogateescape): show the byte
        return f"\\x{code - 0xDC00:02x}"
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def printable(text: str) -> str:
    """``text`` with every control, undecodable or direction-changing character shown as an escape."""
    return _UNSAFE.sub(_visible, text) if _UNSAFE.search(text) else text


def cap(text: str, limit: int = MAX_MESSAGE_CHARS) -> str:
    """``text`` cut to about ``limit`` characters, saying how long it was."""
    if len(text) <= limit:
        return text
    return f"{text[:limit]}... ({len(text):,} characters, cut)"


def token(value: object, limit: int = MAX_TOKEN_CHARS) -> str:
    """``repr(value)`` for an error message, printable and at most about ``limit`` characters."""
    if isinstance(value, str):
        shown = repr(value[:limit]) + (f"... ({len(value):,} characters)" if len(value) > limit else "")
    else:  # reprlib: a nested list of millions of items (aliases) is never written out whole
        import reprlib

        short = reprlib.Repr()
        short.maxlevel, short.maxlist, short.maxdict, short.maxstring, short.maxother = 3, 8, 8, limit, limit
        shown = short.repr(value)
        shown = shown[:limit] + ("..." if len(shown) > limit else "")
    return printable(shown)


_SKIP = frozenset({"sampled", "braking", "log", "html_data"})  #: per-sample arrays; page data made of clean texts


def clean_texts(obj: Any, depth: int = 0) -> Any:
    """A copy of a result (dataclasses, tuples, dicts) with every text :func:`printable` and capped.

    Returns ``obj`` itself when nothing needed changing. Reporters call this on what they render,
    so a new text field is covered without touching them.
    """
    if isinstance(obj, str):
        return cap(printable(obj), MAX_FIELD_CHARS)
    if depth > 4:
        return obj
    if isinstance(obj, tuple):
        items = tuple(clean_texts(item, depth + 1) for item in obj)
        return obj if all(a is b for a, b in zip(items, obj, strict=True)) else items
    if isinstance(obj, list):
        listed = [clean_texts(item, depth + 1) for item in obj]
        return obj if all(a is b for a, b in zip(listed, obj, strict=True)) else listed
    if isinstance(obj, dict):
        mapped = {key: clean_texts(value, depth + 1) for key, value in obj.items()}
        return obj if all(mapped[key] is value for key, value in obj.items()) else mapped
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        changes = {}
        for field in dataclasses.fields(obj):
            if field.name in _SKIP or not field.init:
                continue
            value = getattr(obj, field.name)
            if isinstance(value, (str, tuple, list, dict)) or dataclasses.is_dataclass(value):
                new = clean_texts(value, depth + 1)
                if new is not value:
                    changes[field.name] = new
        if not changes:
            return obj
        try:
            return dataclasses.replace(obj, **changes)
        except (TypeError, ValueError):
            return obj
    return obj
