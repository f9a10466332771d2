"""``cases.csv``: one row per case (controller, wind speed, seed, status and every metric of
:data:`discon_py.sim.metrics.METRICS`, header ``name [unit]``), written and read back."""
from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Sequence

from ...sim import metrics as metrics_module

TEXT_COLUMNS = ("turbine", "controller", "label", "ballast_mode", "status")


def write_cases_csv(rows: Sequence[dict], path: Path, leading: Sequence[str] = ()) -> Path:
    """One row per case: ``leading`` text columns (e.g. ``turbine``), then the case's keys and
    every metric of METRICS (header ``name [unit]``; a metric a row lacks is written as nan)."""
    metrics = metrics_module.METRICS
    units = {m.name: m.unit for m in metrics}
    keys = list(leading) + ["controller", "label", "wind_speed", "seed", "ballast_mode", "status"] + \
        [m.name for m in metrics]
    header = [k if k not in units and k != "wind_speed" else f"{k} [{units.get(k, 'm/s')}]" for k in keys]
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for r in rows:
            w.writerow([_cell(r.get(k, float("nan"))) for k in keys])
    return path


def read_cases_csv(path) -> list[dict]:
    """Rows of a ``cases.csv`` (units stripped from the keys, numbers as floats)."""
    out = []
    with Path(path).open(newline="") as fh:
        rd = csv.reader(fh)
        header = [h.split(" [")[0] for h in next(rd)]
        for line in rd:
            row = {}
            for k, cell in zip(header, line):
                if k in TEXT_COLUMNS:
                    row[k] = cell
                elif k == "seed":
                    row[k] = int(cell)
                else:
                    row[k] = float(cell) if cell not in ("", "nan") else float("nan")
            out.append(row)
    return out


def _cell(v):
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else "nan"
    return v
