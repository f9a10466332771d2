"""ROSCO ``DISCON.IN`` files: parsing the settings of a ROSCO 2.10 controller input file.

A ROSCO 2.10 controller input file has one setting per line, the value(s)
first and the key after a ``!``::

    1                   ! F_LPFType       - 1: first-order low-pass filter, ...
    0.0000   1.0000     ! F_FlCornerFreq  - Natural frequency and damping ...
    "Cp_Ct_Cq.NREL5MW.txt"  ! PerfFileName - ...

Keys are matched without regard to case and the last occurrence wins (as
ROSCO does); values are separated by blanks, commas or semicolons, strings
are quoted.  :func:`discon_py.rosco.convert.read` maps the settings discon_py implements onto its
parameters (:mod:`discon_py.rosco.mapping`) and returns a validated
:class:`~discon_py.params.parameter_file.ParameterSet`; a ROSCO setting that is
enabled but not implemented is a :class:`ParameterError` naming the ROSCO key
and its value, never silently ignored.
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import ParameterError, read_text

#: keys whose presence (as a line's key) marks a file as a ROSCO DISCON.IN
_MARKER_KEYS = ("F_LPFTYPE", "VS_CONTROLMODE", "PC_CONTROLMODE", "PC_GS_N", "PC_GS_ANGLES", "VS_RGN2K")


# ----------------------------------------------------------------- parsing
@dataclass(frozen=True)
class Entry:
    key: str  # as spelled in the file
    values: tuple[str, ...]
    line: int


@dataclass
class DisconIn:
    """The raw settings of a DISCON.IN: upper-case key -> :class:`Entry`."""

    path: Path
    entries: dict[str, Entry]
    title: str = ""
    used: set[str] = field(default_factory=set)

    @property
    def source(self) -> str:
        return str(self.path)

    def entry(self, key: str) -> Entry | None:
        self.used.add(key.upper())
        return self.entries.get(key.upper())

    def error(self, key: str, expected: str, found: Any) -> ParameterError:
        e = self.entries.get(key.upper())
        return ParameterError(self.source, key, expected, found, detail=f"line {e.line}" if e else "")

    def _missing(self, key: str, expected: str) -> ParameterError:
        return ParameterError(self.source, key, expected, "missing key")

    def number(self, key: str, default: float | None = None, expected: str = "a number") -> float:
        e = self.entry(key)
        if e is None or not e.values:
            if default is None:
                raise self._missing(key, expected)
            return float(default)
        try:
            x = float(e.values[0].replace("d", "e").replace("D", "e"))
        except ValueError:
            raise self.error(key, expected, e.values[0]) from None
        if not math.isfinite(x):
            raise self.error(key, expected, e.values[0])
        return x

    def integer(self, key: str, default: int | None = 0) -> int:
        x = self.number(key, default, "an integer")
        if not x.is_integer():
            raise self.error(key, "an integer", self.entries[key.upper()].values[0])
        return int(x)

    def array(self, key: str, n: int, default: float | None = None) -> list[float]:
        """``n`` numbers (ROSCO reads the first ``n`` words; more or fewer is an error here)."""
        if n <= 0:
            return []
        e = self.entry(key)
        if e is None:
            if default is None:
                raise self._missing(key, f"{n} numbers")
            return [float(default)] * n
        if len(e.values) != n:
            raise self.error(key, f"{n} numbers", f"{len(e.values)} values")
        out = []
        for v in e.values:
            try:
                x = float(v.replace("d", "e").replace("D", "e"))
            except ValueError:
                raise self.error(key, f"{n} numbers", v) from None
            if not math.isfinite(x):
                raise self.error(key, f"{n} finite numbers", v)
            out.append(x)
        return out

    def string(self, key: str) -> str | None:
        e = self.entry(key)
        return e.values[0] if e is not None and e.values else None


_TOKEN = re.compile(r'"([^"]*)"|\'([^\']*)\'|([^\s,;"\']+)')


def _split_values(text: str) -> tuple[str, ...]:
    out = []
    for m in _TOKEN.finditer(text):
        out.append(next(g for g in m.groups() if g is not None))
    return tuple(out)


def parse(path: str | os.PathLike, text: str | None = None) -> DisconIn:
    """Read the settings of a DISCON.IN (no interpretation)."""
    path = Path(path)
    if text is None:
        text = read_text(path, "ROSCO DISCON.IN file", errors="replace")
    foreign = foreign_controller_input(text)
    if foreign is not None:
        raise ParameterError(str(path), "file", "a ROSCO DISCON.IN or a discon_py parameter file", foreign)
    entries: dict[str, Entry] = {}
    title = ""
    for lineno, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("!"):
            if not title and lineno <= 3:
                m = re.search(r"for the (.+?) wind turbine", line)
                if m:
                    title = m.group(1).strip()
            continue
        value_text, bang, comment = _split_outside_quotes(line)
        if not bang:
            continue
        key_words = comment.split()
        if not key_words:
            continue
        key = key_words[0]
        entries[key.upper()] = Entry(key, _split_values(value_text), lineno)
    return DisconIn(path, entries, title)


def write_copy(source: str | os.PathLike, dest: str | os.PathLike, changes: dict[str, str]) -> Path:
    """Copy the DISCON.IN ``source`` to ``dest`` with some settings' value text replaced (key -> text, keys
    in any case; the last occurrence of a key, as ROSCO reads it) and PerfFileName made absolute, so the
    copy works from any folder.  A key the file does not have is a :class:`ParameterError`."""
    source, dest = Path(source), Path(dest)
    text = read_text(source, "ROSCO DISCON.IN file", errors="replace")
    d = parse(source, text)
    lines = text.splitlines()
    table = d.string("PerfFileName")
    pending = {k.upper(): (k, v) for k, v in changes.items()}
    if table is not None and "PERFFILENAME" not in pending:
        pending["PERFFILENAME"] = ("PerfFileName", f'"{(source.parent / table).resolve()}"')
    for upper, (key, value) in pending.items():
        entry = d.entries.get(upper)
        if entry is None:
            raise ParameterError(str(source), key, "a setting of the file", "missing key")
        _, _, comment = _split_outside_quotes(lines[entry.line - 1].strip())
        lines[entry.line - 1] = f"{value:<20}!{comment}"
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.write_text("\n".join(lines) + "\n")
    return dest


def _split_outside_quotes(line: str) -> tuple[str, bool, str]:
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch == "!":
            return line[:i], True, line[i + 1:]
    return line, False, ""


def looks_like_discon_in(text: str) -> bool:
    """True if ``text`` is a ROSCO DISCON.IN (value lines keyed by ROSCO flags after a ``!``)."""
    found = 0
    for raw in text.splitlines()[:400]:
        line = raw.strip()
        if not line or line.startswith(("!", "#")):
            continue
        _, bang, comment = _split_outside_quotes(line)
        words = comment.split()
        if bang and words and words[0].upper() in _MARKER_KEYS:
            found += 1
            if found >= 2:
                return True
    return False




#: input files of other controllers, recognised so that they are refused with the reason
_FOREIGN = (
    (re.compile(r"^\s*;?\s*begin\s+init\b.*^\s*constant\s+1\b", re.IGNORECASE | re.MULTILINE | re.DOTALL),
     "an input file of DTU Wind Energy's basic controller (HAWC2 'constant N value ;' format): it configures "
     "that controller's own external library (ServoDyn DLL_FileName), an outside program discon_py does not run"),
)


def foreign_controller_input(text: str) -> str | None:
    """If ``text`` is another controller's input file that discon_py recognises, what it is; else None."""
    for pattern, what in _FOREIGN:
        if pattern.search(text):
            return what
    return None
