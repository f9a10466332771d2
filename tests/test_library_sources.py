"""The Python the DISCON library runs: the import closure of its entry module."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from discon_py.discon import library_sources as ls

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "discon_py"


def test_the_closure_holds_the_law_and_its_inputs_not_the_offline_layers():
    files = set(ls.library_files())
    assert {"__init__.py", "discon/entry.py", "law/step.py", "params/declarations.py", "params/parameter_file.py",
            "rosco/convert.py", "discon/pack_cache.py"} <= files
    for offline in ("design/objective.py", "design/selection.py", "sim/simulator.py", "dlc/report.py",
                    "study/runner.py", "openfast/result_cache.py", "identify/fits.py", "tuning/gains.py",
                    "cli.py"):
        assert offline not in files, offline


def test_the_closure_covers_what_a_load_imports():
    """The static closure against the modules a real load (a YAML file, then a ROSCO DISCON.IN converted)
    imports in a fresh interpreter, as the library's embedded Python does."""
    from discon_py.openfast import rosco_files
    try:
        discon_in = str(rosco_files.umaine_semi_model()).replace(".fst", "_DISCON.IN")
    except rosco_files.RoscoNotFound as e:
        pytest.skip(f"no ROSCO example model: {e}")
    code = ("import sys, json\n"
            "from discon_py.discon import entry\n"
            f"entry.load_parameters({str(ROOT / 'params' / 'iea15mw_volturnus.yaml')!r})\n"
            f"entry.load_parameters({discon_in!r})\n"
            "print(json.dumps(sorted(m for m in sys.modules if m == 'discon_py' or m.startswith('discon_py.'))))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    imported = json.loads(out.stdout.strip().splitlines()[-1])
    closure = {("discon_py/" + f).removesuffix(".py").removesuffix("/__init__").replace("/", ".")
               for f in ls.library_files()}
    assert "discon_py.rosco.convert" in imported  # the DISCON.IN path was taken
    assert set(imported) <= closure, sorted(set(imported) - closure)


def test_the_digest_moves_with_the_closure_alone(tmp_path):
    copy = tmp_path / "discon_py"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__", "lib", "data"))
    base = ls.library_sources_digest(copy)
    assert base == ls.library_sources_digest(PACKAGE)  # by relative names and bytes, not where
    (copy / "design" / "objective.py").write_text((copy / "design" / "objective.py").read_text() + "# edit\n")
    assert ls.library_sources_digest(copy) == base
    (copy / "law" / "step.py").write_text((copy / "law" / "step.py").read_text() + "# edit\n")
    assert ls.library_sources_digest(copy) != base
    # a new import inside the closure brings its target in
    (copy / "law" / "step.py").write_text((copy / "law" / "step.py").read_text() + "\ndef _probe():\n"
                                          "    from ..design import objective  # noqa: F401\n")
    assert "design/objective.py" in ls.library_files(copy)
    with pytest.raises(ValueError, match="no module discon_py.nowhere"):
        ls.library_files(copy, "discon_py.nowhere")
