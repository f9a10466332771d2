"""Recorded OpenFAST figures the OpenFAST-backed tests compare against (issue 30, docs/explanation/reliability.md).

tests/data/openfast_reference.json holds, per case, the figures one run of the OpenFAST tests gave with
the code of the commit it names, and how they were recorded.  :func:`check` compares a test's figures with
them, each by its kind's tolerance (:data:`TOLERANCES`):

* ``mean``: within 0.5 % of the recorded value (mean speeds, mean power, means of pitch or moments);
* ``std``: within 10 % of the recorded value (standard deviations);
* ``overspeed``: at most the recorded value plus 2 percentage points (a fraction of rated: + 0.02).

OpenFAST is deterministic (a rerun is bit-identical), so a figure outside its tolerance is a change of
behaviour: of the controller, the deck the runner writes, or OpenFAST.  A change meant to move the figures
records them again::

    DISCON_PY_RECORD_OPENFAST_REFERENCE=1 OPENFAST=... TURBSIM=... \\
        .venv/bin/python -m pytest -p no:xdist -q tests/test_openfast.py

(one process: the recording merges each case into the file; tests/test_identify.py and
tests/test_upgrade.py record theirs the same way, each case naming its file), and commits the file with
the reason.
"""
from __future__ import annotations

import datetime
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

REFERENCE = Path(__file__).resolve().parent / "data" / "openfast_reference.json"
RECORD_VARIABLE = "DISCON_PY_RECORD_OPENFAST_REFERENCE"
RECORD_COMMAND = (f"{RECORD_VARIABLE}=1 OPENFAST=... TURBSIM=... "
                  ".venv/bin/python -m pytest -p no:xdist -q tests/test_openfast.py")

#: kind -> (description, within(value, recorded) -> bool)
TOLERANCES = {
    "mean": ("within 0.5 % of the recorded value", lambda x, r: abs(x - r) <= 0.005 * abs(r) + 1e-12),
    "std": ("within 10 % of the recorded value", lambda x, r: abs(x - r) <= 0.10 * abs(r) + 1e-12),
    "overspeed": ("at most the recorded value + 2 points", lambda x, r: x <= r + 0.02),
}


def speed_figures(generator_speed, rated) -> dict[str, tuple[float, str]]:
    """Mean and STD of the generator speed (its unit) and the peak overspeed (max / rated - 1)."""
    s = np.asarray(generator_speed, dtype=float)
    return {"speed_mean": (float(s.mean()), "mean"), "speed_std": (float(s.std()), "std"),
            "overspeed": (float(s.max() / rated - 1.0), "overspeed")}


def _load() -> dict:
    try:
        return json.loads(REFERENCE.read_text())
    except FileNotFoundError:
        return {"cases": {}}


def _commit() -> str:
    try:
        out = subprocess.run(["git", "-C", str(REFERENCE.parent), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=30)
        dirty = subprocess.run(["git", "-C", str(REFERENCE.parent), "status", "--porcelain", "--", "../src"],
                               capture_output=True, text=True, timeout=30).stdout.strip()
        return out.stdout.strip() + (" (with uncommitted changes under src/)" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def _record_command() -> str:
    """The command that records the running test's cases: RECORD_COMMAND on the test's own file."""
    test_file = os.environ.get("PYTEST_CURRENT_TEST", "").split("::")[0]
    return RECORD_COMMAND.replace("tests/test_openfast.py", test_file) if test_file else RECORD_COMMAND


def _record(case: str, figures: dict[str, tuple[float, str]]) -> None:
    from discon_py.openfast.discovery import find_openfast
    from discon_py.openfast.result_cache import executable_fingerprint
    doc = _load()
    doc["how"] = ("figures of one run of the OpenFAST tests (OpenFAST is deterministic); compared by "
                  "tests/openfast_reference.py: mean within 0.5 %, std within 10 %, overspeed at most the "
                  "recorded value + 0.02")
    doc.setdefault("cases", {})[case] = {
        "figures": {k: {"value": v, "kind": kind} for k, (v, kind) in figures.items()},
        "recorded": {"utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
                     "commit": _commit(), "command": _record_command(),
                     "openfast": executable_fingerprint(find_openfast())["version"]},
    }
    REFERENCE.parent.mkdir(parents=True, exist_ok=True)
    tmp = REFERENCE.with_suffix(".tmp")
    tmp.write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
    os.replace(tmp, REFERENCE)


def check(case: str, figures: dict[str, tuple[float, str]]) -> None:
    """Assert each figure of ``case`` against the recorded one by its kind's tolerance; with
    ``$DISCON_PY_RECORD_OPENFAST_REFERENCE`` set, record them instead."""
    for name, (value, kind) in figures.items():
        assert kind in TOLERANCES, (name, kind)
        assert math.isfinite(value), f"{case}: {name} = {value!r}"
    if os.environ.get(RECORD_VARIABLE):
        _record(case, figures)
        return
    recorded = _load().get("cases", {}).get(case)
    if recorded is None:
        pytest.fail(f"no recorded OpenFAST figures for {case!r} in {REFERENCE}: record them with "
                    f"{RECORD_COMMAND}", pytrace=False)
    wrong = []
    for name, (value, kind) in figures.items():
        ref = recorded["figures"].get(name)
        if ref is None:
            wrong.append(f"{name}: nothing recorded")
            continue
        text, within = TOLERANCES[kind]
        if not within(value, ref["value"]):
            wrong.append(f"{name} = {value:.6g}, recorded {ref['value']:.6g} (must be {text})")
    assert not wrong, (f"{case}: OpenFAST figures moved from those recorded at "
                       f"{recorded['recorded']['commit']} ({recorded['recorded']['utc']}): " + "; ".join(wrong))
