"""The thrust along the tilted shaft: F_a cos tau downwind and F_a sin tau down at the rotor apex, o
upwind of the tower axis (discon_py.plant.rotor_aerodynamics, "The thrust along the shaft"; issue 16)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from discon_py.params.parameter_file import load
from discon_py.plant import layout, rigid_platform, tower_mode
from discon_py.plant.layout import Q, X
from discon_py.plant.model import Plant


@pytest.fixture(scope="module")
def iea():
    return load("params/iea15mw_volturnus.yaml")


def test_the_shipped_file_has_the_openfast_shaft(iea):
    """ElastoDyn's ShftTilt -6 deg and OverHang -12.098 m along the shaft; the paper's USFLOWT keeps
    eq:ptfm's thrust level at the hub."""
    assert iea["shaft_tilt"] == pytest.approx(math.radians(6.0), rel=1e-4)
    assert iea["rotor_overhang"] == pytest.approx(12.098 * math.cos(math.radians(6.0)), rel=1e-3)
    for other in ("params/usflowt.yaml",):
        ps = load(other)
        assert ps["shaft_tilt"] == 0.0 and ps["rotor_overhang"] == 0.0
        q = Plant.from_parameters(ps).q
        assert q[Q.thrust_horizontal] == 1.0 and q[Q.thrust_pitch_arm] == ps["thrust_lever"]


def test_the_thrust_acts_along_the_shaft(iea):
    """Against the level thrust at the hub: surge and the tower mode see F cos tau, the platform's
    pitch F (h_t cos tau - o sin tau) and the tower base F (L cos tau - o sin tau)."""
    tilted = Plant.from_parameters(iea)
    level = Plant.from_parameters(iea.replace(shaft_tilt=0.0, rotor_overhang=0.0))
    tau, o, h_t = iea["shaft_tilt"], iea["rotor_overhang"], iea["thrust_lever"]
    length = iea["hub_height"] - iea["tower_base_height"]
    thrust = 2.1e6
    x = level.equilibrium(14.0).state()
    x[X.platform_pitch_rate] = 0.002
    minv = level.inverse_mass_matrix()

    def forces(p):  # the generalised forces M r'' on (surge, pitch, tower) of the thrust alone
        with_thrust = np.array(rigid_platform.structure_accelerations(p.q, x, thrust, 0.0, 0.0, 14.0))
        without = np.array(rigid_platform.structure_accelerations(p.q, x, 0.0, 0.0, 0.0, 14.0))
        return np.linalg.solve(minv, with_thrust - without)

    np.testing.assert_allclose(forces(level), [thrust, h_t * thrust, thrust], rtol=1e-9)
    expected = [thrust * math.cos(tau), thrust * (h_t * math.cos(tau) - o * math.sin(tau)), thrust * math.cos(tau)]
    np.testing.assert_allclose(forces(tilted), expected, rtol=1e-9)
    dx = np.zeros(layout.N_STATES)
    drop = (tower_mode.tower_base_moment(level.q, x, thrust, dx, 14.0)
            - tower_mode.tower_base_moment(tilted.q, x, thrust, dx, 14.0))
    assert drop == pytest.approx(thrust * (length * (1.0 - math.cos(tau)) + o * math.sin(tau)), rel=1e-9)
    assert 1.9 * thrust < drop < 2.1 * thrust  # the IEA 15 MW's thrust acts 2 m lower on the tower base


def test_equilibrium_rests_with_the_tilted_thrust(iea):
    """The steady state's rates vanish with the tilted thrust, and it heels less than the level one."""
    tilted = Plant.from_parameters(iea)
    level = Plant.from_parameters(iea.replace(shaft_tilt=0.0, rotor_overhang=0.0))
    for speed in (8.0, 14.0, 20.0):
        steady = tilted.equilibrium(speed)
        dx = tilted.derivatives(steady.state(), speed, steady.commands())
        for i in (X.rotor_speed, X.platform_pitch_rate, X.platform_surge_rate, X.tower_deflection_rate):
            assert abs(dx[i]) < 1e-9, (speed, X(i).name, dx[i])
        assert steady.platform_pitch < level.equilibrium(speed).platform_pitch
