"""``DISCON_PY_REQUIRE`` (tests/conftest.py, docs/explanation/reliability.md): a test that needs OpenFAST, TurbSim or
ROSCO skips, with the reason, where the tool is absent, and fails naming the tool where the variable says
the run provides it.  Each case runs pytest in a subprocess on a tiny test file with the tool hidden
(``$OPENFAST``/``$TURBSIM`` pointing nowhere and PATH stripped; ROSCO's import blocked by a plugin)."""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from conftest import REQUIRE_VARIABLE, required_tools

TESTS = Path(__file__).resolve().parent

TINY = textwrap.dedent('''
    from conftest import openfast_executable, require_rosco, turbsim_executable

    def test_needs_openfast():
        openfast_executable()

    def test_needs_turbsim():
        turbsim_executable()

    def test_needs_rosco():
        require_rosco()
''')

#: a pytest plugin that makes ``import rosco`` fail, as where the wheel is not installed
HIDE_ROSCO = textwrap.dedent('''
    import sys

    class _NoRosco:
        def find_spec(self, name, path=None, target=None):
            if name == "rosco" or name.startswith("rosco."):
                raise ModuleNotFoundError(f"No module named {name!r} (hidden by the test)")
            return None

    sys.meta_path.insert(0, _NoRosco())
''')


def _run(tmp_path: Path, require: str | None, test: str) -> subprocess.CompletedProcess:
    (tmp_path / "test_tiny.py").write_text(TINY)
    (tmp_path / "hide_rosco.py").write_text(HIDE_ROSCO)
    empty = tmp_path / "empty_bin"
    empty.mkdir(exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k not in (REQUIRE_VARIABLE, "PYTEST_ADDOPTS")
           and not k.startswith("PYTEST_XDIST")}
    env.update(OPENFAST="/nonexistent/openfast", TURBSIM="/nonexistent/turbsim", PATH=str(empty),
               PYTHONPATH=os.pathsep.join([str(TESTS), str(tmp_path)]))
    if require is not None:
        env[REQUIRE_VARIABLE] = require
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider", "-p", "hide_rosco",
                           f"test_tiny.py::{test}"], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=120)


@pytest.mark.parametrize("tool, test, reason", [
    ("openfast", "test_needs_openfast", "$OPENFAST is '/nonexistent/openfast', which is not an executable file"),
    ("turbsim", "test_needs_turbsim", "$TURBSIM is '/nonexistent/turbsim', which is not an executable file"),
    ("rosco", "test_needs_rosco", "ROSCO 2.10.6 is not installed"),
])
def test_a_required_tool_that_is_missing_fails_naming_it(tmp_path, tool, test, reason):
    proc = _run(tmp_path, "openfast,turbsim,rosco", test)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert "1 failed" in out and "skipped" not in out, out
    assert f"{tool} is required ($DISCON_PY_REQUIRE='openfast,turbsim,rosco') but missing: " in out, out
    assert reason in out, out


@pytest.mark.parametrize("tool, test, reason", [
    ("openfast", "test_needs_openfast", "$OPENFAST is '/nonexistent/openfast', which is not an executable file"),
    ("rosco", "test_needs_rosco", "ROSCO 2.10.6 is not installed: `pip install --no-deps rosco==2.10.6`"),
])
def test_without_the_variable_a_missing_tool_skips_with_the_reason(tmp_path, tool, test, reason):
    proc = _run(tmp_path, None, test)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "1 skipped" in out and "failed" not in out, out
    assert reason in out, out  # -rs prints the skip's reason
    # a variable naming only other tools keeps the skip too
    other = "turbsim" if tool != "turbsim" else "rosco"
    proc = _run(tmp_path, other, test)
    assert proc.returncode == 0 and "1 skipped" in proc.stdout, proc.stdout + proc.stderr


def test_the_variable_is_parsed_and_a_misspelt_tool_is_refused(monkeypatch):
    monkeypatch.setenv(REQUIRE_VARIABLE, " OpenFAST, turbsim  rosco ")
    assert required_tools() == {"openfast", "turbsim", "rosco"}
    monkeypatch.setenv(REQUIRE_VARIABLE, "")
    assert required_tools() == frozenset()
    monkeypatch.setenv(REQUIRE_VARIABLE, "openfast,turbsin")
    with pytest.raises(pytest.UsageError, match=r"names turbsin: known tools are openfast, turbsim, rosco"):
        required_tools()


def test_ci_requires_what_it_provides():
    """.ci/run names rosco (the Makefile's venv installs it) and openfast,turbsim where it provides them."""
    text = (TESTS.parent / ".ci" / "run").read_text()
    assert "DISCON_PY_REQUIRE" in text and "require=rosco" in text
    block = text[text.index('if [ -d "$openfast_tools" ]'):text.index("fi\n", text.index('if [ -d "$openfast_tools" ]'))]
    assert 'require="openfast,turbsim,$require"' in block and "export OPENFAST=" in block
    assert text.index("export DISCON_PY_REQUIRE") < text.index("make test")
