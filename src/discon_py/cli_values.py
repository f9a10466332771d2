"""The lists every ``discon-py`` command reads the same way: wind speeds and seeds.

One convention for every command: ``--seeds`` is a list of seed values and
``--speeds`` a list of mean wind speeds.  Each takes one or more words, and
each word is a value, a comma list or an inclusive range ``start:stop`` (speeds
also ``start:stop:step``)::

    --seeds 1001 1002        --seeds 1001,1002        --seeds 1001:1002
    --speeds 14 17 20        --speeds 14,17,20        --speeds 14:20:3

A number of seeds is ``--n-seeds N`` (the seeds 1 to N), never ``--seeds N``.
"""
from __future__ import annotations

import math
from collections.abc import Iterable


def _words(text: str | Iterable[str]) -> list[str]:
    """'a,b c' or ['a,b', 'c'] -> ['a', 'b', 'c'] (blank parts dropped)."""
    items = [text] if isinstance(text, (str, int, float)) else list(text)
    return [part.strip() for item in items for part in str(item).replace(",", " ").split() if part.strip()]


def parse_speeds(text: str | Iterable[str] | None) -> tuple[float, ...] | None:
    """Mean wind speeds (m/s): "12,16,20", ["12", "16"], "12:24" (inclusive, step 1) or "12:24:2";
    None or blank -> None (the command's own default, e.g. each turbine's own grid)."""
    if text is None:
        return None
    words = _words(text)
    if not words:
        return None
    out: list[float] = []
    for part in words:
        if ":" in part:
            try:
                bits = [float(b) for b in part.split(":")]
            except ValueError:
                raise ValueError(f"--speeds: bad range {part!r}: use start:stop or start:stop:step") from None
            if len(bits) not in (2, 3) or (len(bits) == 3 and bits[2] <= 0):
                raise ValueError(f"--speeds: bad range {part!r}: use start:stop or start:stop:step")
            step = bits[2] if len(bits) == 3 else 1.0
            n = int(math.floor((bits[1] - bits[0]) / step + 1e-9)) + 1
            out.extend(bits[0] + i * step for i in range(max(n, 0)))
        else:
            try:
                out.append(float(part))
            except ValueError:
                raise ValueError(f"--speeds: {part!r} is not a wind speed (m/s)") from None
    if not out:
        raise ValueError(f"--speeds: no wind speed in {' '.join(words)!r}")
    if not all(math.isfinite(v) and v > 0.0 for v in out):
        raise ValueError(f"--speeds: wind speeds must be positive and finite, found {' '.join(words)!r}")
    return tuple(dict.fromkeys(out))


def parse_seeds(text: str | Iterable[str] | None) -> tuple[int, ...] | None:
    """Seed values: "1001", "1001,1002", ["1001", "1002"] or "1001:1003" (inclusive); None or blank
    -> None (the command's default)."""
    if text is None:
        return None
    words = _words(text)
    if not words:
        return None
    out: list[int] = []
    for part in words:
        try:
            if ":" in part:
                first, last = (int(x) for x in part.split(":", 1))
                if last < first:
                    raise ValueError(f"--seeds {part}: the range's end is below its start")
                out.extend(range(first, last + 1))
            else:
                out.append(int(part))
        except ValueError as e:
            if str(e).startswith("--seeds"):
                raise
            raise ValueError(f"--seeds: {part!r} is not a seed (an integer, a list or a range a:b)") from None
    if any(s < 0 for s in out):
        raise ValueError(f"--seeds: seeds must be >= 0, found {' '.join(words)!r}")
    return tuple(dict.fromkeys(out))


def seed_range(count: int) -> tuple[int, ...]:
    """``--n-seeds N``: the seeds 1 to N."""
    if count < 1:
        raise ValueError(f"--n-seeds must be >= 1, found {count}")
    return tuple(range(1, count + 1))
