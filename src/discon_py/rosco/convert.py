"""Convert a ROSCO ``DISCON.IN`` (with an optional companion YAML file for what it lacks)
into a validated discon_py parameter set, or a complete parameter file (`discon-py convert`).
"""
from __future__ import annotations

import argparse
import errno
import os
from pathlib import Path
from typing import Any

from ..errors import ParameterError
from ..params.parameter_file import ParameterSet, from_dict, read_yaml
from .discon_in import parse
from .mapping import DEFAULT_NOTES, Mapping, flatten, map_settings, mapping_to_data

#: the companion file of ``X`` is ``X`` + this suffix, in the same folder
COMPANION_SUFFIX = ".discon_py.yaml"


def default_companion_path(discon_in: str | os.PathLike) -> Path:
    p = Path(discon_in)
    return p.with_name(p.name + COMPANION_SUFFIX)


def _companion_exists(path: Path, source: str) -> bool:
    """Whether the companion file is there; a name too long for the file system names no file (absent),
    another failure to look is refused naming the companion file and the reason."""
    try:
        return path.exists()
    except OSError as e:
        if e.errno == errno.ENAMETOOLONG:
            return False
        raise ParameterError(str(path), "<file>", f"a companion file of {source} that can be looked up",
                             e.strerror or type(e).__name__) from None


def _read_companion(path: Path) -> dict[str, Any]:
    data = read_yaml(path, "companion YAML file")
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ParameterError(str(path), "<top level>", "a mapping of sections", type(data).__name__)
    return flatten(data)


def read(path: str | os.PathLike, companion: str | os.PathLike | None = None,
         check_table: bool = True) -> ParameterSet:
    """Read a ROSCO DISCON.IN (and its companion file, if any) into a validated ParameterSet.

    ``companion``: a partial discon_py YAML file; by default
    :func:`default_companion_path` is used when it exists.
    """
    return _read(path, companion, check_table)[0]


def _read(path, companion, check_table):
    d = parse(path)
    mp = map_settings(d)
    comp_path = Path(companion) if companion is not None else default_companion_path(d.path)
    comp = {}
    if companion is not None or _companion_exists(comp_path, d.source):
        comp = _read_companion(comp_path)
    data, origin = mapping_to_data(d, mp, comp, str(comp_path))
    try:
        ps = from_dict(data, source=d.source, base_dir=d.path.resolve().parent, check_table=check_table)
    except ParameterError as e:
        base = e.key.split("[")[0]
        rosco = origin.get(base)
        if rosco is None:
            raise
        if rosco.startswith("the companion file"):
            raise ParameterError(str(comp_path), e.key, e.expected, e.found, e.detail) from None
        raise ParameterError(d.source, rosco.split(" ")[0], f"{e.expected} (as discon_py {e.key}, from {rosco})",
                             e.found, e.detail) from None
    return ps, mp, origin, comp_path if comp else None


def conversion_header(path: str | os.PathLike, mp: Mapping, origin: dict[str, str], companion: Path | None) -> str:
    lines = [f"discon_py parameters converted from the ROSCO input {path}",
             "by `discon-py convert` (discon_py.rosco.discon_in)."]
    if companion is not None:
        lines.append(f"Companion file: {companion}")
    assumed: dict[str, list[str]] = {}
    for k in sorted(k for k, o in origin.items() if o.startswith("discon_py's default")):
        note = DEFAULT_NOTES.get(k) or DEFAULT_NOTES.get(k.split(".")[0], "")
        assumed.setdefault(note, []).append(k)
    if assumed:
        lines += ["", "Defaults for quantities the DISCON.IN lacks (give them in a companion file):"]
        for note, keys in assumed.items():
            lines.append(f"  {', '.join(keys)}: {note}")
    if mp.notes:
        lines += ["", "Accepted ROSCO settings without effect:"] + [f"  {n}" for n in mp.notes]
    return "\n".join(lines)


def convert(discon_in: str | os.PathLike, output: str | os.PathLike,
            companion: str | os.PathLike | None = None) -> ParameterSet:
    """Write the complete discon_py parameter file equivalent to ``discon_in``."""
    ps, mp, origin, comp = _read(discon_in, companion, True)
    Path(output).parent.mkdir(parents=True, exist_ok=True)
    ps.write(output, header=conversion_header(discon_in, mp, origin, comp))
    return ps


def cli_convert(args: argparse.Namespace) -> int:
    """``discon-py convert DISCON.IN -o PARAMS.yaml [--companion FILE]``."""
    ps = convert(args.discon_in, args.output, getattr(args, "companion", None))
    v = ps.values
    print(f"wrote {args.output}: {v['name']}, {len(v['schedule_pitch'])} gain-schedule points, "
          f"torque law {v['torque_law']}, setpoint smoother {'on' if v['setpoint_smoother'] else 'off'}, "
          f"pitch compensation {'on' if v['pitch_compensation'] else 'off'}")
    return 0
