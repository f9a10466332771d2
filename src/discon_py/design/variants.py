"""``discon-py vary FILE NAME=VALUE... -o OUT``: a designed controller made again at its chosen point with
some design variables moved, a candidate for ``discon-py select``.

``init`` chooses its variables on the built-in simulator.  Where the simulator is known to misjudge a
variable's cost (the pitch compensation's wind ramp near rated: docs/results/dlc.md), the choice along it
is better made in OpenFAST: ``vary`` writes the design at other values of that variable, everything else
as ``init`` chose it, and ``select`` keeps the candidate of the lowest objective in OpenFAST on training
winds.  The controller is built from the file's plant (``provenance.plant``) by the same steps as
``init``'s (:func:`.space.controller` on the rules' base with the file's compensation mode), so with no
variable moved it is the file's controller itself.  The written file keeps the source's provenance with
``design.chosen`` updated and ``design.variant`` (the source and each change).
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path


def vary(source: str | os.PathLike, output: str | os.PathLike, changes: dict[str, float]):
    """Write ``source``'s design with ``changes`` (variable name -> value) to ``output``; returns its
    :class:`~discon_py.params.parameter_file.ParameterSet`."""
    from ..errors import ParameterError
    from ..params import parameter_file
    from . import space
    from .command import _plain, relocated_plant
    source = Path(source).resolve()
    designed = parameter_file.load(source)
    raw = dict(designed.provenance.raw)
    design = raw.get("design")
    if not isinstance(design, dict) or "chosen" not in design or "plant" not in raw:
        raise ParameterError(str(source), "provenance.design", "a file written by discon-py init (its chosen "
                             "variables and plant)", "none")
    plant = (source.parent / raw["plant"]).resolve()
    ruled, _ = space.with_rules(parameter_file.load(plant))
    compensation = design.get("derived", {}).get("compensation", {}).get("value", ruled.values["compensation"])
    ruled = ruled.replace(compensation=compensation)
    names = {var.name: var for var in space.variables(ruled)}
    point = {name: float(design["chosen"][name]["value"]) for name in names}
    moved = {}
    for name, value in changes.items():
        var = names.get(name)
        if var is None:
            raise ParameterError(str(source), f"provenance.design.chosen.{name}",
                                 f"one of the design variables {', '.join(names)}", repr(name))
        if not (var.lower <= float(value) <= var.upper):
            raise ParameterError(str(source), f"provenance.design.chosen.{name}",
                                 f"a value in [{var.lower:g}, {var.upper:g}] ({var.meaning})", repr(value))
        moved[name] = {"from": point[name], "to": float(value)}
        point[name] = float(value)
    final = space.controller(ruled, point)
    output = Path(output).resolve()
    output.parent.mkdir(parents=True, exist_ok=True)
    design = dict(design)
    design["chosen"] = {k: {**v, "value": point.get(k, v.get("value"))} for k, v in design["chosen"].items()}
    derived = dict(design.get("derived", {}))
    for key in ("compensation_ramp_start", "compensation_ramp_end"):
        if key in derived:
            derived[key] = {**derived[key], "value": final.values[key]}
    design["derived"] = derived
    design["variant"] = {"of": os.path.relpath(source, output.parent), "changes": moved,
                         "rule": "the source's chosen point with these variables moved (discon_py.design.variants)"}
    raw["design"] = design
    raw["plant"] = relocated_plant(raw["plant"], source, output)
    ps = final.with_provenance(_plain(raw))
    what = ", ".join(f"{k} {v['to']:g}" for k, v in moved.items()) or "no change"
    ps.write(output, header=f"Controller designed by `discon-py init` on the plant {raw['plant']}, made again by "
                            f"`discon-py vary` with {what}"
                            "\n(provenance.design: the objective, the training winds, every derived and chosen value, "
                            "the optimizer's trace, the variant; do not edit by hand)")
    return ps


def parse_changes(items: list[str]) -> dict[str, float]:
    """``NAME=VALUE`` items as a dict (a ValueError naming the item otherwise)."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        try:
            if not sep or not name.strip():
                raise ValueError
            out[name.strip()] = float(value)
        except ValueError:
            raise ValueError(f"expected NAME=VALUE with a number, e.g. ramp_start_ratio=1.0, found {item!r}") from None
    return out


def cli_vary(args: argparse.Namespace) -> int:
    from ..errors import ParameterError, TuningError, error_message
    try:
        vary(args.params, args.output, parse_changes(args.changes))
    except (ParameterError, TuningError, OSError, ValueError) as e:
        print(error_message("vary", e), file=sys.stderr)
        return 2
    print(f"wrote {args.output}")
    return 0
