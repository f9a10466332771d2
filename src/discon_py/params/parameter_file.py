"""YAML parameter files: loading, validation against the declarations, writing.

A parameter file is a nested mapping whose sections and keys are those of
:mod:`discon_py.params.declarations`.  Loading rejects unknown keys, wrong types,
missing keys, non-finite or out-of-range values, schedules that are not
strictly increasing or whose lengths disagree, and a missing or malformed
rotor performance table, with a :class:`ParameterError` naming the file,
the key, what was expected and what was found.
"""
from __future__ import annotations

import math
import os
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ..errors import ParameterError, read_text
from ..plant.structure_mass import is_positive_definite
from .declarations import BY_KEY, PARAMETERS, REQUIRED, SECTIONS, Parameter
from .provenance import SECTION as PROVENANCE, Provenance, parse as parse_provenance


#: libyaml's parser (PyYAML's CSafeLoader) where PyYAML was built with it, as its wheels are: it parses a
#: parameter file about ten times faster than the pure-Python parser, which was most of the DISCON library's
#: first call after the imports; the resolvers and constructors are the same Python ones either way
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class DuplicateKey(yaml.YAMLError):
    """A mapping of the file names a key twice (PyYAML keeps the last one silently)."""

    def __init__(self, key: str, first_line: int, line: int):
        super().__init__(f"{key!r} at line {line}, first at line {first_line}")
        self.key, self.first_line, self.line = key, first_line, line


class _Loader(_SAFE_LOADER):
    """SafeLoader that reads YAML 1.2 floats such as ``1e8`` as numbers (PyYAML's
    YAML 1.1 resolver would read them as strings) and refuses a key given twice in
    one mapping (:class:`DuplicateKey`), which PyYAML would let override the first."""

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen: dict[tuple[str, str], int] = {}
            for key_node, _ in node.value:
                if not isinstance(key_node, yaml.ScalarNode) or key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key, line = (key_node.tag, key_node.value), key_node.start_mark.line + 1
                if key in seen:
                    raise DuplicateKey(key_node.value, seen[key], line)
                seen[key] = line
        return super().construct_mapping(node, deep=deep)


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+][0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))

#: the most digits an integer of a parameter file may have (Python refuses to convert more than 4300)
MAX_INTEGER_DIGITS = 30


class OversizedInteger(str):
    """An integer literal of more than :data:`MAX_INTEGER_DIGITS` digits, kept as text so that the
    validation refuses it naming its key ("expected a finite number ..., found 'an integer of N digits'")."""


def _construct_int(loader, node):
    text = loader.construct_scalar(node)
    digits = sum(c.isdigit() for c in str(text))
    if digits > MAX_INTEGER_DIGITS:
        return OversizedInteger(f"an integer of {digits} digits (line {node.start_mark.line + 1}; at most "
                                f"{MAX_INTEGER_DIGITS})")
    return yaml.constructor.SafeConstructor.construct_yaml_int(loader, node)


_Loader.add_constructor("tag:yaml.org,2002:int", _construct_int)


def _describe(p: Parameter) -> str:
    base = {"float": "a finite number", "int": "an integer", "bool": "true or false",
            "enum": "one of " + ", ".join(repr(c) for c in p.choices), "str": "a string",
            "path": "a file path", "array": "a list of finite numbers"}[p.kind]
    rng = p.range_text()
    if p.kind in ("float", "int", "array") and rng:
        base += f" in {rng}"
    if p.nullable:
        base += " or null"
    return base


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _check_range(p: Parameter, x: float, source: str, key: str) -> None:
    lo, hi = p.minimum, p.maximum
    bad = (lo is not None and (x < lo or (p.exclusive_minimum and x == lo))) or (hi is not None and x > hi)
    if bad:
        raise ParameterError(source, key, _describe(p), x)


def coerce(p: Parameter, raw: Any, source: str) -> Any:
    """Validate one raw YAML value for parameter ``p``; return the clean value."""
    key = p.key
    if raw is None and p.nullable:
        return None
    if p.kind == "float":
        if not _is_number(raw):
            raise ParameterError(source, key, _describe(p), raw)
        x = float(raw)
        if not math.isfinite(x):
            raise ParameterError(source, key, _describe(p), raw)
        _check_range(p, x, source, key)
        return x
    if p.kind == "int":
        if not (_is_number(raw) and float(raw).is_integer()):
            raise ParameterError(source, key, _describe(p), raw)
        x = int(raw)
        _check_range(p, x, source, key)
        return x
    if p.kind == "bool":
        if not isinstance(raw, bool):
            raise ParameterError(source, key, _describe(p), raw)
        return raw
    if p.kind == "enum":
        if raw not in p.choices:
            raise ParameterError(source, key, _describe(p), raw)
        return raw
    if p.kind in ("str", "path"):
        if not isinstance(raw, str) or not raw:
            raise ParameterError(source, key, _describe(p), raw)
        return raw
    if p.kind == "array":
        if _is_number(raw):
            raw = [raw]
        if not isinstance(raw, (list, tuple)) or (not raw and p.default != []):
            raise ParameterError(source, key, _describe(p), raw)
        vals = []
        for i, v in enumerate(raw):
            if not _is_number(v) or not math.isfinite(float(v)):
                raise ParameterError(source, f"{key}[{i}]", "a finite number", v)
            vals.append(float(v))
            _check_range(p, float(v), source, f"{key}[{i}]")
        if len(vals) > p.capacity:
            raise ParameterError(source, key, f"at most {p.capacity} values", f"{len(vals)} values")
        if p.increasing:
            for i in range(1, len(vals)):
                if not vals[i] > vals[i - 1]:
                    raise ParameterError(source, f"{key}[{i}]", f"strictly increasing values (> {vals[i - 1]!r})",
                                         vals[i])
        return vals
    raise AssertionError(p.kind)


@dataclass
class ParameterSet:
    """Validated parameters of one turbine: ``values`` maps names to values."""

    values: dict[str, Any]
    source: str = "<dict>"
    base_dir: Path = field(default_factory=Path.cwd)
    #: the file's ``provenance`` section (metadata: :mod:`.provenance`)
    provenance: Provenance = field(default_factory=Provenance)

    def __getitem__(self, name: str) -> Any:
        return self.values[name]

    @property
    def performance_table_path(self) -> Path:
        return self.path_of("performance_table")

    def path_of(self, name: str) -> Path | None:
        """A path parameter resolved against the parameter file's folder (None when unset)."""
        if self.values[name] is None:
            return None
        p = Path(self.values[name])
        return p if p.is_absolute() else (self.base_dir / p).resolve()

    def rotor_performance(self):
        from ..aero.performance_table import read_performance_table
        return read_performance_table(self.performance_table_path)

    def record(self) -> np.ndarray:
        from .record import needs_rotor_table, pack
        return pack(self.values, self.rotor_performance() if needs_rotor_table(self.values) else None)

    def with_provenance(self, raw: dict[str, Any]) -> "ParameterSet":
        """A validated copy whose ``provenance`` section is ``raw`` (the parameters unchanged)."""
        data = self.to_dict()
        data[PROVENANCE] = raw
        return from_dict(data, source=self.source, base_dir=self.base_dir)

    def replace(self, **changes: Any) -> "ParameterSet":
        """A validated copy with some parameters (by name) changed."""
        data = self.to_dict()
        for name, v in changes.items():
            from .declarations import BY_NAME
            p = BY_NAME[name]
            node = data
            for part in p.section.split("."):
                node = node.setdefault(part, {})
            node[p.field] = v
        if self.provenance.raw:
            data[PROVENANCE] = self.provenance.raw
        return from_dict(data, source=self.source, base_dir=self.base_dir)

    def to_dict(self) -> dict[str, Any]:
        """Nested mapping as written to YAML (every parameter, defaults included)."""
        out: dict[str, Any] = {}
        for p in PARAMETERS:
            node = out
            for part in p.section.split("."):
                node = node.setdefault(part, {})
            v = self.values[p.name]
            node[p.field] = list(v) if isinstance(v, (list, tuple, np.ndarray)) else v
        return out

    def write(self, path: str | os.PathLike, header: str = "") -> None:
        """Write a complete parameter file; its file paths (the performance table, the wave
        excitation) are made relative to the new file's folder when possible.  The text goes to a
        temporary file beside ``path``, renamed over it when complete: a reader never sees half a file."""
        path = Path(path)
        data = self.to_dict()
        for p in PARAMETERS:
            if p.kind != "path" or self.values[p.name] is None:
                continue
            target = self.path_of(p.name).resolve()
            try:
                rel = os.path.relpath(target, path.resolve().parent)
            except ValueError:
                rel = str(target)
            node = data
            for part in p.section.split("."):
                node = node[part]
            node[p.field] = rel
        if self.provenance.raw:
            data[PROVENANCE] = self.provenance.raw
        text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)
        if header:
            text = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines()) + text
        _write_atomically(path, text)


def _write_atomically(path: Path, text: str) -> None:
    """``text`` into ``path`` through a temporary file in its folder and a rename, with an ordinary new
    file's permissions (the temporary one is private)."""
    with tempfile.NamedTemporaryFile("w", dir=path.parent, prefix=path.name, suffix=".tmp", delete=False) as f:
        tmp = Path(f.name)
    try:
        tmp.write_text(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def _flatten(data: Any, source: str) -> dict[str, Any]:
    """Nested mapping -> {dotted key: value}; rejects unknown sections/keys (the top-level
    ``provenance`` metadata is not a parameter section: :func:`from_dict` reads it)."""
    if not isinstance(data, dict):
        raise ParameterError(source, "<top level>", "a mapping of sections", type(data).__name__)
    flat: dict[str, Any] = {}

    def walk(node: dict, prefix: str) -> None:
        for k, v in node.items():
            if not prefix and k == PROVENANCE:
                continue
            if not isinstance(k, str):
                raise ParameterError(source, f"{prefix}{k!r}", "a string key", k)
            key = f"{prefix}{k}"
            if key in BY_KEY:
                flat[key] = v
            elif key in SECTIONS or any(s.startswith(key + ".") for s in SECTIONS):
                if not isinstance(v, dict):
                    raise ParameterError(source, key, "a mapping (section)", v)
                walk(v, key + ".")
            else:
                known = sorted({p.field for p in PARAMETERS if p.section == prefix[:-1]}
                               | {s[len(prefix):].split(".")[0] for s in SECTIONS if s.startswith(prefix)})
                raise ParameterError(source, key, "a known key" + (f" (one of {', '.join(known)})" if known else ""),
                                     "unknown key")

    walk(data, "")
    return flat


def from_dict(data: dict, source: str = "<dict>", base_dir: str | os.PathLike | None = None,
              check_table: bool = True) -> ParameterSet:
    """Validate a nested mapping and return a :class:`ParameterSet`."""
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    flat = _flatten(data, source)
    values: dict[str, Any] = {}
    for p in PARAMETERS:
        if p.key in flat:
            values[p.name] = coerce(p, flat[p.key], source)
        elif p.default is REQUIRED:
            raise ParameterError(source, p.key, _describe(p), "missing key")
        else:
            d = p.default
            values[p.name] = list(d) if isinstance(d, list) else d
    _check_relations(values, source)
    ps = ParameterSet(values, source, base, parse_provenance(data.get(PROVENANCE), source))
    if check_table:
        path = ps.performance_table_path
        from ..aero.performance_table import read_performance_table
        try:
            read_performance_table(path)
        except ParameterError as e:
            raise ParameterError(source, "turbine.performance_table", e.expected, e.found,
                                 detail=f"in {e.source}: {e.key}") from None
        except OSError as e:
            raise ParameterError(source, "turbine.performance_table", "a readable rotor performance file",
                                 f"{path} ({e.strerror or e})") from None
        waves = ps.path_of("wave_excitation_file")
        if waves is not None and not waves.is_file():
            raise ParameterError(source, "platform.wave_excitation_file", "an existing WAMIT .3 file",
                                 f"{waves} (no such file)")
    return ps


def _check_shutdown_stages(v: dict[str, Any], source: str) -> None:
    """The shutdown procedure's stage tables: one pitch and one torque rate a stage, within the actuators'
    rate limits, and the method's table of as many stages (pitches non-decreasing)."""
    n = len(v["shutdown_pitch_rates"])
    if n < 1:
        raise ParameterError(source, "controller.shutdown.pitch_rates", "at least one stage", "none")
    if len(v["shutdown_torque_rates"]) != n:
        raise ParameterError(source, "controller.shutdown.torque_rates",
                             f"{n} values (as many as controller.shutdown.pitch_rates)",
                             f"{len(v['shutdown_torque_rates'])} values")
    key, table = ("stage_times", "shutdown_stage_times") if v["shutdown_method"] == "timed" else \
        ("stage_pitches", "shutdown_stage_pitches")
    if len(v[table]) != n:
        raise ParameterError(source, f"controller.shutdown.{key}", f"{n} values (one a stage, as "
                             f"controller.shutdown.pitch_rates) with method {v['shutdown_method']}",
                             f"{len(v[table])} values")
    if any(b < a for a, b in zip(v["shutdown_stage_pitches"], v["shutdown_stage_pitches"][1:])) and \
            v["shutdown_method"] == "pitch":
        raise ParameterError(source, "controller.shutdown.stage_pitches", "non-decreasing angles",
                             v["shutdown_stage_pitches"])
    for key, rates, limit in (("pitch_rates", v["shutdown_pitch_rates"], "pitch_rate_max"),
                              ("torque_rates", v["shutdown_torque_rates"], "torque_rate_max")):
        if max(rates) > v[limit]:
            raise ParameterError(source, f"controller.shutdown.{key}", f"rates <= actuators.{limit} ({v[limit]:g})",
                                 max(rates))


def _check_relations(v: dict[str, Any], source: str) -> None:
    for p in PARAMETERS:
        if p.kind == "array" and p.same_length_as:
            n = len(v[BY_KEY[p.same_length_as].name])
            m = len(v[p.name])
            if m != n and not (m == 1 and p.default is not REQUIRED):
                raise ParameterError(source, p.key, f"{n} values (as many as {p.same_length_as})",
                                     f"{m} values")
            if m == 1 and n > 1:
                v[p.name] = v[p.name] * n  # a single value applies at every operating point
    if v["pitch_floor"] is not None and v["pitch_floor"] > v["pitch_min"]:
        raise ParameterError(source, "actuators.pitch_floor", f"a value <= actuators.pitch_min ({v['pitch_min']})",
                             v["pitch_floor"])
    if v["pitch_max"] <= v["pitch_min"]:
        raise ParameterError(source, "actuators.pitch_max", f"a value above actuators.pitch_min ({v['pitch_min']})",
                             v["pitch_max"])
    if v["cut_out_wind_speed"] <= v["rated_wind_speed"]:
        raise ParameterError(source, "turbine.cut_out_wind_speed",
                             f"a value above turbine.rated_wind_speed ({v['rated_wind_speed']})",
                             v["cut_out_wind_speed"])
    if v["min_rotor_speed"] >= v["rated_rotor_speed"]:
        raise ParameterError(source, "turbine.min_rotor_speed",
                             f"a value below turbine.rated_rotor_speed ({v['rated_rotor_speed']})",
                             v["min_rotor_speed"])
    if v["ipc_mode"] != "none" and v["ipc_ramp_end"] < v["ipc_ramp_start"]:
        raise ParameterError(source, "controller.ipc.ramp_end_wind_speed",
                             f"a value >= controller.ipc.ramp_start_wind_speed ({v['ipc_ramp_start']})",
                             v["ipc_ramp_end"])
    if v["compensation_ramp_end"] < v["compensation_ramp_start"]:
        raise ParameterError(source, "controller.schedule.compensation_ramp_end",
                             f"a value >= controller.schedule.compensation_ramp_start "
                             f"({v['compensation_ramp_start']})", v["compensation_ramp_end"])
    for mode, key in (("ipc_mode", "controller.ipc.mode"), ("tower_damping_mode", "controller.tower_damping.mode"),
                      ("pitch_fault_mode", "controller.pitch_faults.mode"),
                      ("wake_control_mode", "controller.wake_control.mode")):
        if v[mode] != "none" and v["pitch_actuator_model"] != "none":
            raise ParameterError(source, "controller.pitch_actuator.model",
                                 f"none with {key} on (the actuator model runs on the collective command; "
                                 "one per blade is not implemented)", v["pitch_actuator_model"])
    if v["shutdown_enabled"]:
        _check_shutdown_stages(v, source)
    if v["wake_control_mode"] != "none" and v["ipc_mode"] != "none":
        raise ParameterError(source, "controller.wake_control.mode", "none with controller.ipc.mode on (both "
                             "drive the blades' individual pitch; ROSCO refuses the combination)",
                             v["wake_control_mode"])
    if v["resonance_avoidance"]:
        for key in ("exclusion_band", "rate_limit"):
            if not v[f"resonance_{key}"] > 0.0:
                raise ParameterError(source, f"controller.resonance_avoidance.{key}",
                                     "a value > 0 with controller.resonance_avoidance.enabled (a band to avoid, "
                                     "and a rate to cross it at)", v[f"resonance_{key}"])
    if v["torque_min"] >= v["rated_generator_torque"]:
        raise ParameterError(source, "actuators.torque_min", "a value below turbine.rated_generator_torque",
                             v["torque_min"])
    if v["tower_modal_mass"] > 0.0 and not v["tower_frequency"] > 0.0:
        raise ParameterError(source, "platform.tower_frequency",
                             "a value > 0 with platform.tower_modal_mass > 0 (the tower mode's frequency)",
                             v["tower_frequency"])
    if v["tower_modal_mass"] > 0.0 or v["surge_mass"] > 0.0:
        if not is_positive_definite(v):
            rigid_tower_ok = is_positive_definite(dict(v, tower_modal_mass=0.0))
            at_hub_ok = v["tower_participation_moment"] > 0.0 and is_positive_definite(
                dict(v, tower_participation_moment=0.0))
            key = ("platform.surge_pitch_mass" if not rigid_tower_ok else
                   "platform.tower_participation_moment" if at_hub_ok else "platform.tower_participation_mass")
            raise ParameterError(source, key, "couplings that keep the mass matrix over surge, pitch and the "
                                 "tower mode positive definite", v[key.split(".")[1]])
    if v["wave_height"] > 0.0 and v["wave_excitation_file"] is None:
        raise ParameterError(source, "platform.wave_excitation_file",
                             "a WAMIT .3 file with platform.wave_height > 0 (the waves' excitation)", "null")
    from ..plant.mooring import check as check_lines
    check_lines(v, source)


def load(path: str | os.PathLike, check_table: bool = True) -> ParameterSet:
    """Read and validate a parameter file."""
    path = Path(path)
    data = read_yaml(path, "YAML parameter file")
    return from_dict(data, source=str(path), base_dir=path.resolve().parent, check_table=check_table)


def read_yaml(path: str | os.PathLike, what: str) -> Any:
    """Parse a YAML file (YAML 1.2 floats); a ParameterError names the file and
    the line and column of a syntax error."""
    text = read_text(path, what)
    try:
        return yaml.load(text, Loader=_Loader)
    except DuplicateKey as e:
        raise ParameterError(str(path), e.key, "each key once in its section",
                             f"a second one at line {e.line} (the first at line {e.first_line})") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "?"
        if "maximum nesting depth" in str(getattr(e, "problem", "")):  # libyaml's limit (1000 levels)
            raise ParameterError(str(path), "<file>", "YAML nested a few levels deep (a parameter file has 3)",
                                 f"a document nested too deeply to read (beyond libyaml's limit, at {where})") \
                from None
        problem = ", ".join(str(getattr(e, part, "") or "").strip() for part in ("context", "problem")
                            if getattr(e, part, None))  # the parser's own words: "expected ..., but found ..."
        if isinstance(e, yaml.constructor.ConstructorError):  # a tag (!!python/object, ...) no parameter file has
            raise ParameterError(str(path), "<file>", "plain YAML values (no tags beyond YAML's own)",
                                 f"a value it may not construct at {where}" + (f": {problem}" if problem else "")) \
                from None
        raise ParameterError(str(path), "<file>", "valid YAML",
                             f"a syntax error at {where}" + (f" ({problem})" if problem else "")) from None
    except RecursionError:
        raise ParameterError(str(path), "<file>", "YAML nested a few levels deep (a parameter file has 3)",
                             "a document nested too deeply to read (beyond Python's recursion limit)") from None
    except ValueError as e:  # a value the YAML constructors cannot convert
        raise ParameterError(str(path), "<file>", "YAML values Python can read", f"a value refused: {e}") from None
