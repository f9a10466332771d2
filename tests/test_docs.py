"""The documentation site (docs/): its generated pages are current, and it builds with warnings as
errors and every internal reference checked (-W -n), so a broken link fails CI."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from discon_py import reference_pages
from discon_py.params.reference import reference_markdown

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _need_sphinx():
    for module in ("sphinx", "myst_parser", "sphinxarg"):
        pytest.importorskip(module, reason="the docs build needs the docs extra: pip install -e '.[docs]' "
                                           "(make test installs it)")


def _build(source: Path, out: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sphinx", "-E", "-W", "--keep-going", "-n", "-q", "-b", "html",
                           str(source), str(out)], capture_output=True, text=True, timeout=300, cwd=ROOT)


def test_the_generated_reference_pages_are_current():
    """The pages docs/conf.py regenerates before each build are committed as generated."""
    assert (DOCS / "parameters.md").read_text() == reference_markdown()
    assert (DOCS / "reference" / "avrswap.md").read_text() == reference_pages.records_markdown()
    assert (DOCS / "reference" / "errors.md").read_text() == reference_pages.errors_markdown()


def test_the_record_map_page_lists_the_records_of_the_code():
    from discon_py.discon.record_map import FIXED_RECORDS
    from discon_py.law.signals import INPUTS, OUTPUTS
    page = reference_pages.records_markdown()
    for s in INPUTS + OUTPUTS:
        if s.record:
            assert f"| {s.record} | `{s.name}` |" in page
    for rec, value in FIXED_RECORDS:
        assert f"| {rec} | {value:g} |" in page
    assert "| 129 | `REC_ARRAY_SIZE` |" in page and "| 1 | `REC_STATUS` |" in page


def test_the_error_page_lists_every_fault_and_error_type():
    from discon_py.law.faults import DESCRIPTIONS, Fault
    page = reference_pages.errors_markdown()
    for f in Fault:
        assert f"| {int(f)} | `{f.name}` |" in page and DESCRIPTIONS[f] in page
    for _, names in reference_pages.ERROR_TYPES:
        for name in names:
            assert f"| `{name}` |" in page
    messages = [m for _, m in reference_pages.library_messages()]
    assert "accINFILE is a null pointer" in messages and len(messages) >= 10


def test_the_docs_build_without_a_warning(tmp_path):
    _need_sphinx()
    run = _build(DOCS, tmp_path / "html")
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    assert "WARNING" not in run.stderr and "ERROR" not in run.stderr, run.stderr[-3000:]
    cli = (tmp_path / "html" / "reference" / "cli.html").read_text()
    assert "--n-seeds" in cli and "--cable-segments" in cli  # both parsers rendered by sphinx-argparse
    api = (tmp_path / "html" / "reference" / "api.html").read_text()
    assert 'id="discon_py.harness.controller.Controller"' in api  # autodoc imported the package
    assert (tmp_path / "html" / "results" / "validation.html").exists()


def test_a_broken_internal_link_fails_the_build(tmp_path):
    """The check that guards the site: a page linking to a page that does not exist fails the build."""
    _need_sphinx()
    shutil.copytree(DOCS, tmp_path / "docs", ignore=shutil.ignore_patterns("_build"))
    shutil.copy(ROOT / "CHANGELOG.md", tmp_path / "CHANGELOG.md")
    page = tmp_path / "docs" / "howto" / "tune.md"
    page.write_text(page.read_text() + "\nSee [the missing page](no_such_page.md).\n")
    run = _build(tmp_path / "docs", tmp_path / "html")
    assert run.returncode != 0
    assert "no_such_page" in run.stderr


def test_the_readme_links_to_files_that_exist():
    import re
    text = (ROOT / "README.md").read_text()
    links = [t for t in re.findall(r"\]\(([^)#\s]+)", text) if "://" not in t]
    assert len(links) >= 15
    missing = [t for t in links if not (ROOT / t).exists()]
    assert missing == []


def test_the_front_pages_keep_their_sizes():
    """README.md is a front page of at most 15 KB and BENCHMARKS.md at most 30 KB (KB = 1024 bytes),
    and no bench/ script a page names is missing."""
    import re
    assert (ROOT / "README.md").stat().st_size <= 15 * 1024
    assert (ROOT / "BENCHMARKS.md").stat().st_size <= 30 * 1024
    named = set()
    for page in [ROOT / "README.md", ROOT / "BENCHMARKS.md", *DOCS.rglob("*.md")]:
        named.update(re.findall(r"bench/([a-z0-9_]+\.py)", page.read_text()))
    missing = sorted(n for n in named if not (ROOT / "bench" / n).is_file())
    # the free-decay script is named as the git history of a measured table (docs/explanation/plant.md)
    assert missing == ["openfast_free_decay.py"], missing


def test_the_study_results_page_holds_the_commands_report():
    """docs/results/study.md includes the report `discon-py study` wrote, unchanged: its findings'
    verdicts are those of the study.json written beside it in the same run, and its figures are there."""
    import json
    import re
    folder = DOCS / "results" / "study_usflowt"
    facts = json.loads((folder / "study.json").read_text())
    report = (folder / "report.md").read_text()
    verdicts = re.findall(r"^### Finding \d: (.+)$", report, re.M)
    assert verdicts == [f["verdict"] for f in facts["findings"]] and len(verdicts) == 5
    assert facts["cases"] == 780
    for image in re.findall(r"!\[[^]]*\]\(([^)]+)\)", report):
        assert (folder / image).stat().st_size > 10_000, image
    assert "```{include} study_usflowt/report.md" in (DOCS / "results" / "study.md").read_text()


def test_dlc_results_page_is_the_commands_report():
    """docs/results/dlc.md includes dlc.md as `discon-py dlc` wrote it; its sentences quote dlc.json."""
    import json
    import re
    root = Path(__file__).resolve().parents[1] / "docs" / "results"
    page = (root / "dlc.md").read_text()
    report = (root / "dlc_iea15mw" / "dlc.md").read_text()
    ratios = json.loads((root / "dlc_iea15mw" / "dlc.json").read_text())["summary"]["ratios"]["iea15mw_volturnus"]
    assert "```{include} dlc_iea15mw/dlc.md" in page
    row = re.search(r"^\| iea15mw_volturnus \| [\d.]+ \| ([\d.]+) \| [\d.]+ \| ([\d.]+) \|", report, re.M)
    assert row and float(row.group(1)) == pytest.approx(ratios["energy"], abs=5e-4)
    assert float(row.group(2)) == pytest.approx(ratios["del_tower"], abs=5e-4)
    assert f"{100 * abs(ratios['energy'] - 1):.1f} % {'more' if ratios['energy'] > 1 else 'less'} energy" in page
    assert f"{100 * abs(1 - ratios['del_tower']):.0f} % {'lower' if ratios['del_tower'] < 1 else 'higher'} tower-base" in page
    assert f"{100 * abs(ratios['del_blade_root'] - 1):.0f} % {'higher' if ratios['del_blade_root'] > 1 else 'lower'} blade-root" in page
    assert f"{ratios['del_shaft']:.2f} times ROSCO's" in page
    assert f"{100 * abs(1 - ratios['pitch_travel']):.0f} % {'less' if ratios['pitch_travel'] < 1 else 'more'} pitch" in page
    # the compensation comparison quotes its own report
    both = json.loads((root / "dlc_iea15mw_compensation" / "dlc.json").read_text())["summary"]["ratios"]
    dual, pitch = both["iea15mw_volturnus_dual"], both["iea15mw_volturnus"]
    assert "```{include} dlc_iea15mw_compensation/dlc.md" in page
    assert f"tower-base lifetime DEL {dual['del_tower']:.3f} of ROSCO's against the pitch\ndesign's {pitch['del_tower']:.3f}" in page
    assert f"blade-root DEL {dual['del_blade_root']:.3f} against {pitch['del_blade_root']:.3f}" in page
    assert f"pitch travel {dual['pitch_travel']:.3f} against {pitch['pitch_travel']:.3f}" in page
    assert f"shaft DEL stays {dual['del_shaft']:.2f} times" in page

def test_dlc_results_page_quotes_the_fresh_seeds_report():
    """The table of the second verdict (seeds 2003, 2004) quotes its report's dlc.json, and the report is the
    command's on those seeds."""
    import json
    import re
    root = Path(__file__).resolve().parents[1] / "docs" / "results"
    page = (root / "dlc.md").read_text()
    data = json.loads((root / "dlc_iea15mw_fresh" / "dlc.json").read_text())
    ratios = data["summary"]["ratios"]["iea15mw_volturnus"]
    assert "```{include} dlc_iea15mw_fresh/dlc.md" in page
    assert "seeds 2003, 2004" in (root / "dlc_iea15mw_fresh" / "dlc.md").read_text()
    for label, key in (("energy", "energy"), ("tower-base DEL", "del_tower"), ("blade-root DEL", "del_blade_root"),
                       ("LSS DEL", "del_shaft"), ("pitch travel", "pitch_travel")):
        assert re.search(rf"^\| {label} \| [\d.]+ \| {ratios[key]:.3f} \|", page, re.M), label
    verdict = data["summary"]["verdicts"]["iea15mw_volturnus"]
    assert f"{verdict['bins_met']} of the {verdict['bins_judged']} bins meet every per-bin bound" in page


def test_dlc_results_page_quotes_the_selection():
    """The selection table of docs/results/dlc.md: each candidate's J is the shipped file's
    provenance.selection, its ratios the selection reports' (dlc.json)."""
    import json
    import re

    from discon_py.params.parameter_file import load
    root = Path(__file__).resolve().parents[1]
    page = (root / "docs" / "results" / "dlc.md").read_text()
    selection = load(root / "params" / "designed" / "iea15mw_volturnus.yaml").provenance.raw["selection"]
    ratios = {}
    for report in ("dlc_iea15mw_selection", "dlc_iea15mw_selection_ramp"):
        assert f"```{{include}} {report}/dlc.md" in page
        ratios.update(json.loads((root / "docs" / "results" / report / "dlc.json").read_text())["summary"]["ratios"])
    assert selection["chosen"] == "iea15mw_volturnus_pitch_ramp10"
    for c in selection["candidates"]:
        row = re.search(rf"^\| {c['label']} \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \|$",
                        page, re.M)
        assert row, c["label"]
        assert float(row.group(1)) == pytest.approx(c["merit"], abs=0.05)
        r = ratios[c["label"]]
        expected = [r["energy"], r["del_tower"], r["del_blade_root"], r["del_shaft"], r["pitch_travel"]]
        assert [float(row.group(k)) for k in range(2, 7)] == pytest.approx(expected, abs=5e-4)
