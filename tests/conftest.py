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


def rosco_root() -> Path:
    """The installed ``rosco`` wheel's site-packages folder (it holds ``rosco/lib/libdiscon.so`` and
    ``Examples/``); skips the calling test, saying how to install it, when ROSCO is absent."""
    import importlib.util
    spec = importlib.util.find_spec("rosco")
    if spec is None or not spec.origin:
        pytest.skip(ROSCO_MISSING)
    return Path(spec.origin).resolve().parents[1]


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
def host(tmp_path_factory):
    """The C test host that behaves like ServoDyn (tests/c/host.c), compiled once per session."""
    from host_runner import compile_host
    return compile_host(tmp_path_factory.mktemp("host"))
