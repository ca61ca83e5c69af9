"""The layout of a point file's text: its delimiter, decimal sign, header and comments.

One reader for the files metrologists bring (:func:`read_table`), with no parser per
format: the standard library's :class:`csv.Sniffer` finds the delimiter and quoting, two
rules correct it where it cannot know (a ``;`` on every line separates fields even when
the numbers' decimal commas look like a ``,`` delimiter; a delimiter that does not cut
the first line into 3 fields or more is not the delimiter; none at all means columns
separated by runs of spaces and tabs), and :mod:`csv` splits the lines. What the columns
mean is :mod:`wingalign.metrology.pointfile`'s business.

Comment lines start with ``#`` (CSV, PolyWorks) or ``//`` (SpatialAnalyzer). A comment
``key: value`` is kept as metadata (``units``, ``part temperature``, ...); the last
comment line before the data is the header when it names the columns x, y, z (exports
that write the header as a comment).
"""
from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass, field

__all__ = ["Table", "read_table", "split_header", "is_number_text"]

_COMMENT = ("#", "//")
#: a number with a decimal comma (``512,301``, ``-1,5e-3``)
_DECIMAL_COMMA = re.compile(r"[-+]?\d+,\d+(?:[eE][-+]?\d+)?")
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
#: a header field: the column's name, then optionally its unit in brackets or parentheses
_HEAD = re.compile(r"^\s*(.*?)\s*(?:\[\s*([^\]]*?)\s*\]|\(\s*([^)]*?)\s*\))?\s*$")
_DELIM_NAMES = {",": "comma-separated", ";": "semicolon-separated", "\t": "tab-separated", " ": "whitespace-separated"}


@dataclass
class Table:
    """A point file's text, split.

    rows: [(line number, [fields])], the data rows (header excluded), fields stripped and,
    with decimal commas, their numbers written with a point. header: the header's fields
    or None; header_line its line number. delimiter: ",", ";", "\\t" or " " (runs of
    spaces and tabs). decimal_comma: the numbers had decimal commas. meta: {lower-case
    key: (value, line)} of the ``key: value`` comment lines. comments: the comment
    markers seen ("#", "//"). text: the comment lines' text (lower-case), for format hints.
    """

    rows: list
    header: list | None
    header_line: int | None
    delimiter: str
    decimal_comma: bool
    meta: dict = field(default_factory=dict)
    comments: set = field(default_factory=set)
    text: str = ""

    @property
    def layout(self) -> str:
        """The delimiter in words, e.g. "semicolon-separated, decimal commas"."""
        return _DELIM_NAMES[self.delimiter] + (", decimal commas" if self.decimal_comma else "")


def is_number_text(text: str) -> bool:
    """True when ``text`` is a plain decimal number (after any decimal-comma fix)."""
    return _NUMBER.fullmatch(text.strip()) is not None


def split_header(raw: str) -> tuple[str, str | None]:
    """``"x [mm]"`` -> ("x", "mm"); ``"Y (mm)"`` -> ("y", "mm"); ``"Point Name"`` -> ("point name", None).

    The name is lower-case with single spaces and without a trailing dot."""
    m = _HEAD.match(raw)
    name, unit = (m.group(1), m.group(2) or m.group(3)) if m else (raw, None)
    name = " ".join(name.replace("_", " ").split()).lower().rstrip(".").strip()
    return name, (unit or None)


def _comment(s: str) -> str | None:
    for c in _COMMENT:
        if s.startswith(c):
            return c
    return None


def _delimiter(lines: list[str]) -> tuple[str, csv.Dialect | None]:
    """The delimiter of the data lines: csv.Sniffer's, corrected by the rules of the module
    text; a delimiter that does not cut the first line into 3 fields or more is not it."""
    def splits(d, dialect=None):
        if not all(d in ln for ln in lines):
            return False
        try:
            fields = next(csv.reader([lines[0]], dialect=dialect) if dialect is not None else csv.reader([lines[0]], delimiter=d))
        except csv.Error:  # the line is refused when it is split
            return True
        return len(fields) >= 3

    if splits(";"):
        return ";", None  # a ";" is never a decimal sign; the sniffer takes decimal commas for the delimiter
    try:
        dialect = csv.Sniffer().sniff("\n".join(lines[:100]), delimiters=",;\t")
    except csv.Error:
        dialect = None
    if dialect is not None and splits(dialect.delimiter, dialect):
        return dialect.delimiter, dialect
    for d in (",", "\t"):  # the sniffer gives up on rows of unequal width: the row's count is then checked
        if splits(d):
            return d, None
    return " ", None


def _split(line: str, delimiter: str, dialect, splitter) -> list[str]:
    if delimiter == " ":
        fields = splitter(" ".join(line.replace("\t", " ").split()), delimiter=" ", skipinitialspace=True)
    elif dialect is not None:
        fields = splitter(line, dialect=dialect)
    else:
        fields = splitter(line, delimiter=delimiter)
    return [f.strip() for f in fields]


def _has_xyz(fields: list[str]) -> bool:
    names = {split_header(f)[0] for f in fields}
    return {"x", "y", "z"} <= names


def read_table(text: str, splitter) -> Table:
    """Split a point file's ``text`` (see the module text).

    splitter(line, **csv_format) -> fields: the csv reader to use (the caller's, which
    names the file and line when a line cannot be split). An empty file gives no rows.
    """
    data, comments, meta, markers, last_comment = [], [], {}, set(), {}
    for lineno, line in enumerate(io.StringIO(text), start=1):
        s = line.strip()
        if not s:
            continue
        mark = _comment(s)
        if mark is not None:
            markers.add(mark)
            body = s[len(mark):].strip()
            comments.append(body.lower())
            key, sep, val = body.partition(":")
            if sep and key.strip() and len(key) < 40:
                meta.setdefault(" ".join(key.lower().split()), (val.strip(), lineno))
            if not data:
                last_comment = {"line": lineno, "body": body}
            continue
        data.append((lineno, line.rstrip("\r\n")))
    if not data:
        return Table(rows=[], header=None, header_line=None, delimiter=",", decimal_comma=False, meta=meta, comments=markers,
                     text="\n".join(comments))
    delimiter, dialect = _delimiter([ln for _, ln in data])
    rows = [(i, _split(ln, delimiter, dialect, lambda s, **kw: splitter(i, s, **kw))) for i, ln in data]
    header = header_line = None
    if _has_xyz(rows[0][1]):
        header_line, header = rows.pop(0)
    elif last_comment:
        cand = _split(last_comment["body"], delimiter, dialect, lambda s, **kw: splitter(last_comment["line"], s, **kw))
        if _has_xyz(cand):
            header_line, header = last_comment["line"], cand
    decimal_comma = delimiter != "," and any(_DECIMAL_COMMA.fullmatch(f) for _, fs in rows for f in fs)
    if decimal_comma:
        rows = [(i, [f.replace(",", ".") if _DECIMAL_COMMA.fullmatch(f) else f for f in fs]) for i, fs in rows]
    return Table(rows=rows, header=header, header_line=header_line, delimiter=delimiter, decimal_comma=decimal_comma, meta=meta,
                 comments=markers, text="\n".join(comments))
