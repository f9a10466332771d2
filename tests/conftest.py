"""Shared fixtures: the shipped parameter files and small helpers."""
from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

#: under CI (CI=true, as .ci/run runs) property tests are derandomized: the same examples every run, from a
#: fixed seed, with no example database carried between runs; `--hypothesis-profile dev` (or no CI variable)
#: gives fresh random examples
CI_PROFILE = os.environ.get("CI", "").lower() in ("1", "true", "yes")
settings.register_profile("ci", derandomize=True, database=None, print_blob=True)
settings.register_profile("dev")
settings.load_profile("ci" if CI_PROFILE else "dev")

from discon_py.params.parameter_file import load

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params"
SHIPPED = ("usflowt", "nrel5mw_oc3", "iea15mw_volturnus")


#: how to get ROSCO, said by every test that needs it and skips without it
ROSCO_MISSING = ("ROSCO 2.10.6 is not installed: `pip install --no-deps rosco==2.10.6` (make test does; its "
                 "own dependencies, WISDEM among them, are not needed for these tests)")
OPENFAST_IO_MISSING = "openfast-io not installed: pip install 'discon_py[openfast]'"

# ------------------------------------------------------------ required tools (issue 30, docs/explanation/reliability.md)
#: the variable naming the tools a run provides: a test that needs one of them and cannot find it fails,
#: naming it, instead of skipping (.ci/run sets it to what CI provides)
REQUIRE_VARIABLE = "DISCON_PY_REQUIRE"
#: the tools it may name: "openfast" is the OpenFAST executable and openfast-io (the openfast extra, which
#: reads and writes decks and outputs), "turbsim" the TurbSim executable, "rosco" the ROSCO 2.10.6 wheel
REQUIRABLE = ("openfast", "turbsim", "rosco")


def required_tools() -> frozenset[str]:
    """The tools ``$DISCON_PY_REQUIRE`` names (comma or space separated, case-insensitive); a name not in
    :data:`REQUIRABLE` is a usage error naming it."""
    raw = os.environ.get(REQUIRE_VARIABLE, "")
    names = frozenset(n for n in raw.replace(",", " ").lower().split())
    unknown = sorted(names - set(REQUIRABLE))
    if unknown:
        raise pytest.UsageError(f"${REQUIRE_VARIABLE}={raw!r} names {', '.join(unknown)}: known tools are "
                                f"{', '.join(REQUIRABLE)}")
    return names


def missing(tool: str, reason: str):
    """A test cannot run because ``tool`` is absent (``reason`` says how to get it): it skips with the
    reason, or fails naming the tool when ``$DISCON_PY_REQUIRE`` says this run provides it.  Works in a
    test, a fixture or at module level (a module-level failure is a collection error, which fails the run)."""
    assert tool in REQUIRABLE, tool
    if tool in required_tools():
        pytest.fail(f"{tool} is required (${REQUIRE_VARIABLE}={os.environ[REQUIRE_VARIABLE]!r}) but missing: "
                    f"{reason}", pytrace=False)
    pytest.skip(reason, allow_module_level=True)


def require_rosco():
    """The imported ``rosco`` package, or :func:`missing` ("rosco")."""
    try:
        import rosco
    except ImportError as e:
        missing("rosco", f"{ROSCO_MISSING} ({type(e).__name__}: {e})")
    return rosco


def require_openfast_io(module: str = "openfast_io"):
    """An openfast-io module (the openfast extra), or :func:`missing` ("openfast")."""
    import importlib
    try:
        return importlib.import_module(module)
    except ImportError as e:
        missing("openfast", f"{OPENFAST_IO_MISSING} ({type(e).__name__}: {e})")


def openfast_executable() -> Path:
    """The OpenFAST executable ($OPENFAST or PATH), or :func:`missing` ("openfast") with discovery's reason."""
    from discon_py.openfast import discovery
    try:
        return discovery.find_openfast()
    except discovery.ExecutableNotFound as e:
        missing("openfast", str(e))


def turbsim_executable() -> Path:
    """The TurbSim executable ($TURBSIM or PATH), or :func:`missing` ("turbsim") with discovery's reason."""
    from discon_py.openfast import discovery
    try:
        return discovery.find_turbsim()
    except discovery.ExecutableNotFound as e:
        missing("turbsim", str(e))


def pytest_configure(config):
    required_tools()  # a misspelt tool name stops the run before any test


def rosco_root() -> Path:
    """The installed ``rosco`` wheel's site-packages folder (it holds ``rosco/lib/libdiscon.so`` and
    ``Examples/``); :func:`missing` ("rosco"), saying how to install it, when ROSCO is absent."""
    return Path(require_rosco().__file__).resolve().parents[1]


@pytest.fixture(scope="session", autouse=True)
def result_cache_of_the_session(tmp_path_factory):
    """OpenFAST results are cached (discon_py.openfast.result_cache) in a folder of this test session, not
    the user's ~/.cache: each session flies OpenFAST afresh, and a test may rely on a run made earlier in
    the same session being reused.  A ``DISCON_PY_RESULT_CACHE`` the caller set is kept."""
    from discon_py.openfast.result_cache import CACHE_VARIABLE
    if os.environ.get(CACHE_VARIABLE):
        yield
        return
    os.environ[CACHE_VARIABLE] = str(tmp_path_factory.mktemp("result_cache"))
    try:
        yield
    finally:
        os.environ.pop(CACHE_VARIABLE, None)


@pytest.fixture(scope="session", autouse=True)
def pack_cache_off():
    """The DISCON library's pack cache (discon_py.discon.pack_cache) is off in the test session: a test that
    opens a YAML file expects the Python path (Python started, its messages), whatever an earlier test or
    run loaded.  tests/test_pack_cache.py turns it on, in a folder of its own, for the processes it starts."""
    from discon_py.discon.pack_cache import CACHE_VARIABLE
    before = os.environ.get(CACHE_VARIABLE)
    os.environ[CACHE_VARIABLE] = "off"
    try:
        yield
    finally:
        if before is None:
            os.environ.pop(CACHE_VARIABLE, None)
        else:
            os.environ[CACHE_VARIABLE] = before


@pytest.fixture(scope="session")
def usflowt():
    return load(PARAMS / "usflowt.yaml")


@pytest.fixture(scope="session", params=SHIPPED)
def shipped(request):
    return load(PARAMS / f"{request.param}.yaml")


@pytest.fixture(scope="session")
def library():
    """The built DISCON library (built, or kept if up to date, once per test session)."""
    from discon_py.discon.build import build_library
    return build_library()


@pytest.fixture(scope="session")
def pack_library(library):
    """The pack-only library (libdiscon_py_pack.so), built beside the DISCON library."""
    from discon_py.discon.build import pack_library_path
    path = pack_library_path()
    assert path.exists(), f"{path}: `discon-py build` made no pack-only library (see its messages on stderr)"
    return path


@pytest.fixture(scope="session")
def host(tmp_path_factory):
    """The C test host that behaves like ServoDyn (tests/c/host.c), compiled once per session."""
    from host_runner import compile_host
    return compile_host(tmp_path_factory.mktemp("host"))
