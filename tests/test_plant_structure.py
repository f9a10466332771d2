"""The plant's structure beyond eq:ptfm: surge coupled to pitch, the tower's first fore-aft mode,
the mooring's surge restoring and the RNA weight moment (issue 16)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from discon_py.errors import ParameterError
from discon_py.params.parameter_file import load
from discon_py.plant import dynamics, frame, integrator, line_loads, rigid_platform, rotor_aerodynamics, tower_mode
from discon_py.plant.layout import N_COMMANDS, N_STATES, Q, X
from discon_py.plant.model import Plant
from discon_py.plant.structure_mass import structure_mass_matrix

#: the structure of the IEA 15 MW VolturnUS-S (`discon-py identify`, discon_py.identify.deck_properties), no damping
COUPLED = dict(surge_mass=3.289e7, surge_pitch_mass=4.681e7, surge_stiffness=7.568e4, surge_cubic_stiffness=0.0,
               surge_pitch_stiffness=-1.622e6, surge_damping=0.0, surge_quadratic_damping=0.0,
               tower_modal_mass=1.246e6, tower_participation_mass=1.26e6, tower_participation_moment=1.855e8,
               tower_frequency=2.205,
               tower_damping_ratio=0.0, pitch_damping=0.0, pitch_quadratic_damping=0.0, rna_weight_moment=0.0,
               tower_drag_area=0.0, pitch_moment_offset=0.0)
POSITIONS = (X.platform_surge, X.platform_pitch, X.tower_deflection)
RATES = (X.platform_surge_rate, X.platform_pitch_rate, X.tower_deflection_rate)


@pytest.fixture(scope="module")
def iea():
    return load("params/iea15mw_volturnus.yaml")


def _coupled(iea, **changes) -> Plant:
    p = Plant.from_parameters(iea.replace(**(COUPLED | changes)))
    p.q[Q.air_density] = 0.0  # no aerodynamic loads: the structure alone
    return p


def _stiffness(p: Plant) -> np.ndarray:
    """The structure's linear stiffness; in pitch the file's k_t, the cable lines' passive part included."""
    q, g = p.q, frame.GRAVITY
    k_t = p.values["pitch_stiffness"]
    return np.array([[q[Q.surge_stiffness], q[Q.surge_pitch_stiffness], 0.0],
                     [q[Q.surge_pitch_stiffness], k_t, -g * q[Q.tower_participation]],
                     [0.0, -g * q[Q.tower_participation], q[Q.tower_stiffness]]])


def test_without_surge_and_tower_mode_the_plant_is_eq_ptfm():
    p = Plant.from_parameters(load("params/usflowt.yaml"))
    minv = p.inverse_mass_matrix()
    expected = np.zeros((3, 3))
    expected[1, 1] = 1.0 / p.q[Q.pitch_inertia]
    np.testing.assert_array_equal(minv, expected)
    x = p.equilibrium(16.0).state()
    x[X.platform_pitch_rate] = 0.01
    dx = p.derivatives(x, 16.0, np.zeros(N_COMMANDS))
    assert dx[X.platform_surge] == dx[X.platform_surge_rate] == dx[X.tower_deflection_rate] == 0.0
    assert dx[X.platform_pitch_rate] != 0.0


def test_linearised_structure_is_minus_inverse_mass_times_stiffness(iea):
    """Finite differences of the accelerations give -M^-1 K (positions) and -M^-1 C (rates)."""
    p = _coupled(iea, tower_damping_ratio=0.02, surge_damping=3e5, pitch_damping=7e8)
    m = structure_mass_matrix(p.values)
    k = _stiffness(p)
    c = np.diag([3e5, 7e8, p.q[Q.tower_damping]])
    x0 = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)

    def acc(x):
        dx = p.derivatives(x, 0.0, u)
        return np.array([dx[r] for r in RATES])

    for cols, matrix, step in ((POSITIONS, k, (1e-3, 1e-5, 1e-4)), (RATES, c, (1e-3, 1e-5, 1e-4))):
        jac = np.zeros((3, 3))
        for j, (col, h) in enumerate(zip(cols, step)):
            xp, xm = x0.copy(), x0.copy()
            xp[col] += h
            xm[col] -= h
            jac[:, j] = (acc(xp) - acc(xm)) / (2 * h)
        np.testing.assert_allclose(jac, -np.linalg.solve(m, matrix), rtol=1e-7, atol=1e-12)


def test_undamped_coupled_structure_conserves_energy(iea):
    p = _coupled(iea)
    m, k = structure_mass_matrix(p.values), _stiffness(p)
    k[1, 1] = p.q[Q.pitch_stiffness]  # the hydrostatic part: the cable lines' nonlinear moment is integrated below
    probe = np.zeros(N_STATES)

    def line_potential(phi):  # -int_0^phi M_lines dphi (Gauss-Legendre, 16 points)
        nodes, weights = np.polynomial.legendre.leggauss(16)
        total = 0.0
        for a, w in zip(0.5 * phi * (nodes + 1.0), weights):
            probe[X.platform_pitch] = a
            total -= 0.5 * phi * w * line_loads.cable_pitch_moment(p.q, probe)
        return total
    x = np.zeros(N_STATES)
    x[X.platform_pitch] = math.radians(2.0)
    x[X.platform_surge] = 3.0
    x[X.tower_deflection] = 0.2
    u = np.zeros(N_COMMANDS)
    wt, wv = np.array([0.0, 1e9]), np.zeros(2)
    work = integrator.new_work()

    def energy(x):
        r = np.array([x[i] for i in POSITIONS])
        v = np.array([x[i] for i in RATES])
        return 0.5 * v @ m @ v + 0.5 * r @ k @ r + line_potential(x[X.platform_pitch])

    e0 = energy(x)
    for step in range(6000):  # 60 s at 0.01 s: many tower cycles, two pitch cycles
        integrator.rk4_step(p.q, *p.surfaces, x, step * 0.01, 0.01, wt, wv, 100.0, u, work)
    assert abs(energy(x) / e0 - 1.0) < 1e-4
    assert abs(x[X.tower_deflection]) > 1e-3  # it moved


def test_thrust_loads_surge_pitch_and_tower_through_the_mass_matrix(iea):
    p = _coupled(iea)
    x = np.zeros(N_STATES)
    acc = np.array(rigid_platform.structure_accelerations(p.q, x, 1.0e6))
    # the thrust along the shaft (tests/test_shaft_tilt.py): F cos tau on surge and the tower, F (h_t cos tau -
    # o sin tau) on pitch
    c, arm = p.q[Q.thrust_horizontal], p.q[Q.thrust_pitch_arm]
    assert 0.99 < c < 1.0 and p.q[Q.thrust_lever] - 2.2 < arm < p.q[Q.thrust_lever] - 2.0
    np.testing.assert_allclose(acc, np.linalg.solve(structure_mass_matrix(p.values), [c * 1e6, arm * 1e6, c * 1e6]),
                               rtol=1e-10)  # the inverse's rounding (the matrix is far from diagonal)


def test_relative_wind_sees_surge_pitch_and_tower_velocities(iea):
    p = _coupled(iea)
    x = np.zeros(N_STATES)
    x[X.platform_surge_rate], x[X.platform_pitch_rate], x[X.tower_deflection_rate] = 0.3, 0.01, 0.2
    assert rotor_aerodynamics.relative_wind(p.q, x, 12.0) == pytest.approx(
        12.0 - 0.3 - p.q[Q.thrust_lever] * 0.01 - 0.2)


def test_static_offsets_solve_the_stiffness_equations(iea):
    p = Plant.from_parameters(iea.replace(**(COUPLED | {"surge_cubic_stiffness": 62.0, "rna_weight_moment": -6.5e7})))
    thrust = 1.4e6
    s, phi, d = p.static_offsets(thrust)
    x = np.zeros(N_STATES)
    x[X.platform_surge], x[X.platform_pitch], x[X.tower_deflection] = s, phi, d
    acc = rigid_platform.structure_accelerations(p.q, x, thrust)
    assert max(abs(a) for a in acc) < 1e-12
    assert 10.0 < s < 25.0 and 0.0 < phi < 0.1 and d > 0.0
    # the equilibrium of the whole plant is a fixed point of every state
    steady = p.equilibrium(14.0)
    dx = p.derivatives(steady.state(), 14.0, steady.commands())
    for i in (X.rotor_speed, *POSITIONS, *RATES):
        assert abs(dx[i]) < 1e-9


def test_tower_base_moment_adds_the_surge_and_modal_inertia(iea):
    p = _coupled(iea, rna_weight_moment=-6.5e7)
    x = np.zeros(N_STATES)
    x[X.tower_deflection] = 0.1
    thrust = 1.0e6
    sx, phi_dd, d_dd = rigid_platform.structure_accelerations(p.q, x, thrust)
    q = p.q
    expected = (thrust * q[Q.tower_thrust_arm] + frame.GRAVITY * q[Q.tower_participation] * 0.1 - 6.5e7
                - q[Q.tower_inertia_moment] * phi_dd - q[Q.tower_surge_inertia] * sx - q[Q.tower_modal_arm] * d_dd)
    dx = np.zeros(N_STATES)
    dynamics.rates(q, x, np.zeros(N_COMMANDS), 0.0, 0.0, thrust, dx)  # its rate entries are (x'', phi'', d'')
    np.testing.assert_allclose([dx[X.platform_surge_rate], dx[X.platform_pitch_rate], dx[X.tower_deflection_rate]],
                               [sx, phi_dd, d_dd], rtol=1e-12)
    assert tower_mode.tower_base_moment(q, x, thrust, dx) == pytest.approx(expected, rel=1e-12)
    # the modal inertia's moment about the tower base: S_m about z_rc moved to the base (15 m; z_rc -6 m)
    assert q[Q.tower_modal_arm] == pytest.approx(1.855e8 - (15.0 + 6.0) * 1.26e6)
    at_hub = Plant.from_parameters(iea.replace(**(COUPLED | {"tower_participation_moment": 0.0})))
    assert at_hub.q[Q.tower_modal_arm] == pytest.approx(1.26e6 * (iea["hub_height"] - iea["tower_base_height"]))


def test_tower_participation_moment_is_the_pitch_tower_mass_coupling(iea):
    """S_m enters the mass matrix between pitch and the tower mode; 0 puts all of p_m at the hub
    (p_m h_t); it lowers the coupled tower mode from the rigid-hub value (OpenFAST's free decay with
    rigid blades: 1.96-2.04 s; docs/explanation/plant.md)."""
    m = structure_mass_matrix(iea.replace(**COUPLED).values)
    assert m[1, 2] == m[2, 1] == 1.855e8 and m[0, 2] == 1.26e6
    m_hub = structure_mass_matrix(iea.replace(**(COUPLED | {"tower_participation_moment": 0.0})).values)
    assert m_hub[1, 2] == pytest.approx(1.26e6 * 156.0)

    def tower_period(p):
        k = _stiffness(p)
        minv = p.inverse_mass_matrix()
        return 2.0 * math.pi / math.sqrt(max(np.linalg.eigvals(minv @ k).real))

    assert tower_period(_coupled(iea)) == pytest.approx(1.92, abs=0.02)
    assert tower_period(_coupled(iea, tower_participation_moment=0.0)) < 1.80


@pytest.mark.parametrize("changes, key", [
    ({"surge_mass": 1e6, "surge_pitch_mass": 1e9}, "platform.surge_pitch_mass"),
    ({"tower_modal_mass": 1e6, "tower_participation_mass": 1e8, "tower_frequency": 2.0},
     "platform.tower_participation_mass"),
    ({"tower_modal_mass": 1e6, "tower_frequency": 0.0}, "platform.tower_frequency"),
    ({"tower_participation_moment": 1e10}, "platform.tower_participation_moment"),
])
def test_inconsistent_structure_is_refused_naming_the_key(iea, changes, key):
    with pytest.raises(ParameterError, match=key.replace(".", r"\.")):
        iea.replace(**changes)


def test_tower_mass_moments_and_the_platform_offset_enter_where_they_act(iea):
    """The tower's own first and second moments of mass about its base (else a uniform tower to the hub),
    and a static moment on the platform alone that the tower base does not carry."""
    v = iea.values
    L = v["hub_height"] - v["tower_base_height"]
    z_rc = v["hub_height"] - v["thrust_lever"]
    uniform = Plant.from_parameters(iea.replace(tower_centre_height=None, tower_second_moment=None))
    assert uniform.q[Q.tower_gravity_moment] == pytest.approx(9.80665 * (v["rna_mass"] + 0.5 * v["tower_mass"]) * L)
    first = v["tower_mass"] * (v["tower_centre_height"] - v["tower_base_height"])
    p = Plant.from_parameters(iea)
    assert p.q[Q.tower_gravity_moment] == pytest.approx(9.80665 * (v["rna_mass"] * L + first))
    assert p.q[Q.tower_inertia_moment] == pytest.approx(
        v["rna_mass"] * (v["hub_height"] - z_rc) * L + v["tower_second_moment"] + (v["tower_base_height"] - z_rc) * first)
    x = np.zeros(N_STATES)
    at_rest = np.zeros(N_STATES)
    shifted = Plant.from_parameters(iea.replace(pitch_moment_offset=v["pitch_moment_offset"] + 1.0e7))
    assert (tower_mode.tower_base_moment(shifted.q, x, 1e6, at_rest)
            == tower_mode.tower_base_moment(p.q, x, 1e6, at_rest))
    heel = shifted.static_offsets(1.0e6)[1] - p.static_offsets(1.0e6)[1]
    assert heel * v["pitch_stiffness"] / 1.0e7 == pytest.approx(1.0, abs=0.15)  # the platform heels, about 1e7 / k_t


def test_abm4_where_the_structure_allows_it(iea):
    """ABM4 integrates the rotor and structure where h times the fastest structural rate (here the
    coupled tower mode, 3.2 rad/s) is within its stability limit; beyond, every step is RK4."""
    from discon_py.sim import simulator, wind
    p = Plant.from_parameters(iea)
    assert p.fastest_rate() == pytest.approx(3.24, abs=0.02)
    assert p.multistep_from(0.01, 100) == integrator.ABM4_START
    assert p.multistep_from(0.3, 100) == 101  # none: 0.3 x 3.24 > ABM4_STEP_LIMIT
    ts = simulator.simulate(iea, wind.steady(14.0, 2.0), 2.0, 0.01, plant=p, waves=None)
    assert ts.meta["scheme"].startswith("rotor and structure by fourth-order Adams-Bashforth-Moulton")
