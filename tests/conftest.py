"""Shared fixtures: the shipped parameter files and small helpers."""
from __future__ import annotations

from pathlib import Path

import pytest

from discon_py.params.parameter_file import load

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params"
SHIPPED = ("usflowt", "nrel5mw_oc3", "iea15mw_volturnus")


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
