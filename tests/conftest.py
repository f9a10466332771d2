"""Shared fixtures: the shipped parameter files and small helpers."""
from __future__ import annotations

from pathlib import Path

import pytest

from discon_py.parameter_file import load

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params"
SHIPPED = ("usflowt", "nrel5mw_oc3", "iea15mw_volturnus")


@pytest.fixture(scope="session")
def usflowt():
    return load(PARAMS / "usflowt.yaml")


@pytest.fixture(scope="session", params=SHIPPED)
def shipped(request):
    return load(PARAMS / f"{request.param}.yaml")
