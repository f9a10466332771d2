"""IEC NTM turbulence, rotor-effective averaging, synthesis statistics and wind file readers.

Targets are computed here independently of discon_py.sim.wind: the NTM sigma from
the IEC formula, the rotor-averaging filter by Monte Carlo over pairs of
points of the rotor disc (not the module's closed-form distance density and
quadrature), the Kaimal spectrum from its formula.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import require_openfast_io
from hypothesis import given, settings, strategies as st

from discon_py.errors import ParameterError
from discon_py.params.parameter_file import load
from discon_py.sim import wind

R_DTU = 89.15
Z_DTU = 119.0
L_DTU = 8.1 * 42.0  # hub above 60 m: Lambda_1 = 42 m


def kaimal(f, v, sigma, length):
    return 4.0 * sigma ** 2 * (length / v) / (1.0 + 6.0 * f * length / v) ** (5.0 / 3.0)


@pytest.fixture(scope="module")
def disc_pairs():
    """Distances between 200 000 pairs of independent uniform points of the DTU 10 MW rotor disc."""
    rng = np.random.default_rng(12345)
    n = 200_000

    def points():
        r = R_DTU * np.sqrt(rng.uniform(size=n))
        a = rng.uniform(0.0, 2.0 * math.pi, size=n)
        return r * np.cos(a), r * np.sin(a)

    x1, y1 = points()
    x2, y2 = points()
    return np.hypot(x1 - x2, y1 - y2)


def chi_monte_carlo(f, v, r):
    f = np.atleast_1d(f)
    out = np.empty(f.size)
    for i, fi in enumerate(f):
        out[i] = np.mean(np.exp(-12.0 * np.sqrt((fi * r / v) ** 2 + (0.12 * r / L_DTU) ** 2)))
    return out


def chi_trapezoid(f, v):
    """chi(f) = int Coh(r, f) p(r) dr with the disc distance density (checked against Monte Carlo
    in test_disc_distance_density_matches_monte_carlo) on a fine trapezoid grid."""
    r = np.concatenate(([0.0], np.geomspace(1e-4, 2.0 * R_DTU, 6000)))
    p = wind.disc_distance_density(r, R_DTU)
    f = np.atleast_1d(f)
    coh = np.exp(-12.0 * np.sqrt((f[:, None] * r[None, :] / v) ** 2 + (0.12 * r[None, :] / L_DTU) ** 2))
    return np.trapezoid(coh * p[None, :], r, axis=1)


def target_spectrum(f, v, turbulence_class):
    sigma = {"A+": 0.18, "A": 0.16, "B": 0.14, "C": 0.12}[turbulence_class] * (0.75 * v + 5.6)
    grid = np.logspace(-5, 1.5, 300)
    chi = chi_trapezoid(grid, v)
    return kaimal(f, v, sigma, L_DTU) * np.exp(np.interp(np.log(f), np.log(grid), np.log(chi)))


def factor_monte_carlo(v, r_pairs):
    n = np.logspace(-6, 3, 400)  # reduced frequency f L / V
    f = n * v / L_DTU
    chi = chi_monte_carlo(f, v, r_pairs)
    s = 4.0 / (1.0 + 6.0 * n) ** (5.0 / 3.0)  # S df / sigma^2 = s dn
    head = 4.0 * chi[0] * n[0]
    tail = 4.0 / 6.0 ** (5.0 / 3.0) * chi[-1] * 1.5 * n[-1] ** (-2.0 / 3.0)
    return math.sqrt(head + np.trapezoid(s * chi * n, np.log(n)) + tail)


# ---------------------------------------------------------------- the model
@pytest.mark.parametrize("cls, i_ref", [("A+", 0.18), ("A", 0.16), ("B", 0.14), ("C", 0.12)])
def test_ntm_sigma_per_class(cls, i_ref):
    for v in (4.0, 12.0, 24.0):
        assert wind.ntm_sigma(v, cls) == pytest.approx(i_ref * (0.75 * v + 5.6), rel=1e-15)


def test_unknown_turbulence_class_is_rejected():
    with pytest.raises(ValueError, match="turbulence class must be one of A\\+, A, B, C, found 'D'"):
        wind.ntm_sigma(10.0, "D")


def test_length_scales():
    assert wind.turbulence_scale(119.0) == 42.0
    assert wind.turbulence_scale(50.0) == pytest.approx(35.0)
    assert wind.kaimal_length_scale(119.0) == pytest.approx(340.2)


def test_kaimal_spectrum_integrates_to_variance():
    f = np.logspace(-7, 4, 20001)
    s = wind.kaimal_spectrum(f, 16.0, 2.0, L_DTU)
    np.testing.assert_allclose(s, kaimal(f, 16.0, 2.0, L_DTU), rtol=1e-13)
    total = np.trapezoid(s * f, np.log(f)) + s[0] * f[0]
    assert total == pytest.approx(4.0, rel=2e-3)


def test_disc_distance_density_matches_monte_carlo(disc_pairs):
    r = np.linspace(0.0, 2.0 * R_DTU, 2001)
    p = wind.disc_distance_density(r, R_DTU)
    assert np.trapezoid(p, r) == pytest.approx(1.0, abs=1e-4)
    hist, edges = np.histogram(disc_pairs, bins=20, range=(0.0, 2.0 * R_DTU), density=True)
    mids = 0.5 * (edges[1:] + edges[:-1])
    np.testing.assert_allclose(wind.disc_distance_density(mids, R_DTU), hist, atol=0.03 * hist.max())


def test_rotor_averaging_filter_matches_monte_carlo_and_quadrature(disc_pairs):
    f = np.array([0.0, 0.01, 0.05])  # Monte Carlo is precise where most pairs are coherent
    chi = wind.rotor_averaging_filter(f, 12.0, R_DTU, L_DTU)
    np.testing.assert_allclose(chi, chi_monte_carlo(f, 12.0, disc_pairs), rtol=5e-3)
    f = np.logspace(-3, 1, 30)  # up to 10 Hz, where chi ~ 2 (V / (12 f R))^2 is tiny
    chi = wind.rotor_averaging_filter(f, 12.0, R_DTU, L_DTU)
    np.testing.assert_allclose(chi, chi_trapezoid(f, 12.0), rtol=2e-3)
    assert np.all(np.diff(chi) < 0.0)  # more averaging at higher frequency
    # large-f asymptote: p(r) ~ 2 r / R^2 - 4 r^2 / (pi R^3) gives chi ~ 2 / (R a)^2 - 8 / (pi R^3 a^3)
    a = 12.0 * math.hypot(10.0 / 12.0, 0.12 / L_DTU)
    assert chi[-1] == pytest.approx(2.0 / (R_DTU * a) ** 2 - 8.0 / (math.pi * R_DTU ** 3 * a ** 3), rel=2e-3)


def test_rotor_averaging_factor_dtu10mw(disc_pairs):
    """The reference notes: about 0.62 for R = 89 m at 8 to 18 m/s; independent of speed."""
    factor = wind.rotor_averaging_factor(R_DTU, Z_DTU)
    for v in (8.0, 12.0, 18.0):
        assert factor_monte_carlo(v, disc_pairs) == pytest.approx(factor, rel=3e-3)
    assert abs(factor - 0.62) < 0.01
    assert wind.rotor_averaging_factor(0.0, Z_DTU) == 1.0
    assert wind.rotor_averaging_factor(30.0, Z_DTU) > factor  # a smaller rotor averages less


# ------------------------------------------------------------- synthesis
def _series(v, seed, cls="B", radius=R_DTU, duration=800.0, dt=0.05):
    return wind.generate(v, seed, duration, dt, cls, rotor_radius=radius, hub_height=Z_DTU)


@pytest.mark.parametrize("v, cls", [(12.0, "B"), (16.0, "A"), (24.0, "C")])
def test_series_std_is_ntm_sigma_times_rotor_factor(v, cls, disc_pairs):
    s = _series(v, 3, cls)
    expected = {"A+": 0.18, "A": 0.16, "B": 0.14, "C": 0.12}[cls] * (0.75 * v + 5.6) * factor_monte_carlo(v, disc_pairs)
    assert s.speed.mean() == pytest.approx(v, abs=1e-9)
    assert s.speed.std() == pytest.approx(expected, rel=4e-3)
    assert s.time[0] == 0.0 and s.time[-1] >= 800.0
    assert s.meta["variance_scale"] == pytest.approx(1.0, abs=5e-3)  # the scaling corrects little


def test_hub_point_series_std_is_ntm_sigma():
    s = _series(16.0, 1, "B", radius=0.0)
    assert s.speed.std() == pytest.approx(0.14 * (0.75 * 16.0 + 5.6), rel=1e-9)


@pytest.fixture(scope="module")
def many_seeds():
    return [_series(16.0, seed) for seed in range(40)]


def test_window_mean_and_variance_within_sampling_error(many_seeds):
    """Statistics of the study's analysis window (200 to 800 s) over 40 seeds."""
    T = many_seeds[0].time.size * 0.05  # period
    windows = [s.speed[(s.time >= 200.0) & (s.time <= 800.0)] for s in many_seeds]
    means = np.array([w.mean() for w in windows])
    assert abs(means.mean() - 16.0) < 4.0 * means.std(ddof=1) / math.sqrt(means.size)
    # expected window variance: sum_k s_k (1 - sinc^2(pi f_k T_w)) for random phases
    k = np.arange(1, (many_seeds[0].time.size - 1) // 2 + 1)
    f = k / T
    s_k = target_spectrum(f, 16.0, "B") / T
    s_k *= many_seeds[0].sigma_target ** 2 / s_k.sum()
    tw = 600.0
    expected = float(np.sum(s_k * (1.0 - np.sinc(f * tw) ** 2)))
    var = np.array([w.var() for w in windows])
    assert abs(var.mean() - expected) < 4.0 * var.std(ddof=1) / math.sqrt(var.size)
    assert expected < many_seeds[0].sigma_target ** 2  # the window loses the slowest content


def _welch(x, dt, segment):
    n = int(round(segment / dt))
    w = np.hanning(n)
    step = n // 2
    acc = None
    count = 0
    for start in range(0, x.size - n + 1, step):
        seg = x[start:start + n]
        seg = (seg - seg.mean()) * w
        p = np.abs(np.fft.rfft(seg)) ** 2 * 2.0 * dt / np.sum(w ** 2)
        acc = p if acc is None else acc + p
        count += 1
    return np.fft.rfftfreq(n, dt), acc / count


def test_full_record_periodogram_is_the_target_spectrum():
    """Random phases, deterministic amplitudes: the full-record periodogram is the target."""
    s = _series(16.0, 5)
    x = s.speed - s.speed.mean()
    n = x.size
    p = 2.0 * np.abs(np.fft.rfft(x)) ** 2 * 0.05 / n
    f = np.fft.rfftfreq(n, 0.05)
    target = target_spectrum(np.maximum(f, 1e-9), 16.0, "B")
    for lo, hi in [(0.002, 0.01), (0.01, 0.05), (0.05, 0.2), (0.2, 1.0), (1.0, 5.0)]:
        band = (f >= lo) & (f < hi)
        assert p[band].mean() / target[band].mean() == pytest.approx(1.0, abs=0.01), (lo, hi)


def test_spectrum_matches_target_within_sampling_error(many_seeds):
    """Welch estimate (100 s Hann segments) on the analysis window, averaged over 40 seeds."""
    psd = np.mean([_welch(s.speed[(s.time >= 200.0) & (s.time <= 800.0)], 0.05, 100.0)[1]
                   for s in many_seeds], axis=0)
    f = _welch(many_seeds[0].speed[:4000], 0.05, 100.0)[0]
    target = target_spectrum(np.maximum(f, 1e-6), 16.0, "B")
    hub = kaimal(np.maximum(f, 1e-6), 16.0, 0.14 * (0.75 * 16 + 5.6), L_DTU)
    for lo, hi in [(0.05, 0.1), (0.1, 0.2), (0.2, 0.5), (0.5, 1.0), (1.0, 2.0)]:
        band = (f >= lo) & (f < hi)
        ratio = psd[band].mean() / target[band].mean()
        assert ratio == pytest.approx(1.0, abs=0.06), (lo, hi, ratio)
    high = (f >= 0.5) & (f < 1.0)
    assert psd[high].mean() < 0.2 * hub[high].mean()  # the rotor filters the small eddies


def test_same_speed_and_seed_give_the_same_series():
    a = _series(14.0, 7)
    b = _series(14.0, 7)
    np.testing.assert_array_equal(a.speed, b.speed)
    assert a.seed == 7 and a.mean_speed == 14.0


def test_seed_and_speed_both_change_the_phases():
    base = _series(14.0, 7)
    other_seed = _series(14.0, 8)
    other_speed = _series(15.0, 7)

    def corr(x, y):
        x = x - x.mean()
        y = y - y.mean()
        return float(np.dot(x, y) / math.sqrt(np.dot(x, x) * np.dot(y, y)))

    assert not np.array_equal(base.speed, other_seed.speed)
    assert abs(corr(base.speed, other_seed.speed)) < 0.5
    assert abs(corr(base.speed, other_speed.speed)) < 0.5
    # the class scales the amplitudes only: same phases
    c = _series(14.0, 7, "A")
    assert corr(base.speed, c.speed) == pytest.approx(1.0, abs=1e-9)
    assert c.speed.std() / base.speed.std() == pytest.approx(0.16 / 0.14, rel=1e-9)


def test_bad_seed_and_speed_are_rejected():
    with pytest.raises(ValueError, match="seed must be a non-negative integer"):
        wind.generate(10.0, -1, 10.0)
    with pytest.raises(ValueError, match="mean wind speed must be positive"):
        wind.generate(0.0, 1, 10.0)


def test_wind_series_interpolates_and_holds_ends():
    s = wind.WindSeries(np.array([0.0, 1.0, 3.0]), np.array([10.0, 12.0, 8.0]))
    assert s(0.5) == pytest.approx(11.0)
    assert s(2.0) == pytest.approx(10.0)
    assert s(-5.0) == 10.0 and s(10.0) == 8.0
    assert s.mean_speed == pytest.approx(10.0)
    with pytest.raises(ValueError, match="strictly increasing"):
        wind.WindSeries(np.array([0.0, 0.0]), np.array([1.0, 1.0]))


def test_for_turbine_uses_the_parameter_file_rotor():
    from discon_py.params.parameter_file import load
    ps = load("params/usflowt.yaml")
    s = wind.for_turbine(ps, 16.0, 2, 100.0)
    assert s.meta["rotor_radius"] == ps["rotor_radius"]
    assert s.meta["rotor_averaging_factor"] == pytest.approx(wind.rotor_averaging_factor(89.15, 119.0))


# ---------------------------------------------------------------- readers
def test_read_csv_with_units_in_header(tmp_path):
    p = tmp_path / "hub.csv"
    p.write_text("# measured at the hub\ntime [s],wind [m/s],direction [deg]\n0,10.5,0\n0.5,11.0,3\n1.0,9.5,5\n")
    s = wind.read_wind_file(p)
    np.testing.assert_array_equal(s.time, [0.0, 0.5, 1.0])
    np.testing.assert_array_equal(s.speed, [10.5, 11.0, 9.5])
    assert s(0.25) == pytest.approx(10.75)


def test_read_csv_finds_the_speed_column_by_name(tmp_path):
    p = tmp_path / "hub.csv"
    p.write_text("Time,direction,Wind_Speed\n0,0,8\n1,0,9\n")
    np.testing.assert_array_equal(wind.read_csv(p).speed, [8.0, 9.0])


@pytest.mark.parametrize("text, match", [
    ("time,wind\n0,10\n0,11\n", r"hub.csv: line 3, column time: expected strictly increasing time \(> 0.0\), found 0.0"),
    ("time,wind\n0,10\n1,abc\n", r"hub.csv: line 3, column wind: expected a number, found 'abc'"),
    ("time,wind\n0,10\n1,-2\n", r"line 3, column wind: expected a wind speed >= 0, found -2.0"),
    ("0,10\n1,11\n", r"line 1: expected a header row naming the columns"),
    ("speed,wind\n0,10\n1,11\n", r"expected a column whose name starts with 'time'"),
    ("time,wind\n0,10\n", r"expected at least two data rows"),
])
def test_read_csv_errors_name_file_line_and_column(tmp_path, text, match):
    p = tmp_path / "hub.csv"
    p.write_text(text)
    with pytest.raises(ParameterError, match=match):
        wind.read_csv(p)


WND = """! OpenFAST uniform wind file
! Time  Wind   Wind   Vert.  Horiz. Pwr.Law  Lin.Vert. Gust
! (s)   Speed  Dir    Speed  Shear  Vert.Shr Shear     Speed
!       (m/s)  (deg)  (m/s)  (-)    (-)      (-)       (m/s)
  0.0   12.0   0.0    0.0    0.0    0.14     0.0       0.0
  10.0  14.0   60.0   0.0    0.0    0.14     0.0       1.0
  20.0  16.0   0.0    0.0    0.0    0.14     0.0       0.0
"""


def test_read_openfast_uniform_wind(tmp_path):
    p = tmp_path / "case.wnd"
    p.write_text(WND)
    s = wind.read_wind_file(p)
    np.testing.assert_array_equal(s.time, [0.0, 10.0, 20.0])
    np.testing.assert_allclose(s.speed, [12.0, 15.0 * 0.5, 16.0], rtol=1e-12)
    np.testing.assert_allclose(s.meta["direction"], np.radians([0.0, 60.0, 0.0]))
    raw = wind.read_uniform_wind(p, project_direction=False)
    np.testing.assert_allclose(raw.speed, [12.0, 15.0, 16.0])


def test_read_hh_with_three_columns_and_single_line(tmp_path):
    p = tmp_path / "steady.hh"
    p.write_text("! steady\n0 11.4 0\n")
    s = wind.read_wind_file(p)
    assert s(0.0) == 11.4 and s(500.0) == 11.4


def test_read_uniform_wind_errors(tmp_path):
    p = tmp_path / "bad.hh"
    p.write_text("! header\n0 10 0\n5 ten 0\n")
    with pytest.raises(ParameterError, match=r"bad.hh: line 3: expected numbers"):
        wind.read_wind_file(p)
    p.write_text("0 10 0\n0 11 0\n")
    with pytest.raises(ParameterError, match=r"line 2, column time: expected strictly increasing time"):
        wind.read_wind_file(p)
    with pytest.raises(ParameterError, match=r"missing.wnd: <file>: expected a readable uniform wind file"):
        wind.read_wind_file(tmp_path / "missing.wnd")


# ------------------------------------------------------------ TurbSim full fields
def _write_bts(path, u_of_yz, y, z, t, z_ref, u_ref):
    turbsim_file = require_openfast_io("openfast_io.turbsim_file")  # the openfast extra reads .bts
    f = turbsim_file.TurbSimFile()
    u = np.zeros((3, t.size, y.size, z.size))
    u[0] = u_of_yz(t[:, None, None], y[None, :, None], z[None, None, :])
    f["u"], f["y"], f["z"], f["t"], f["zRef"], f["uRef"], f["zTwr"] = u, y, z, t, z_ref, u_ref, np.array([])
    f.write(str(path))
    return u[0]


def test_turbsim_field_reduces_to_the_rotor_equivalent_or_the_disc_mean(tmp_path):
    """A sheared, time-varying field: the default is (mean of u^3 over the disc)^(1/3), above the plain mean."""
    y = np.linspace(-140.0, 140.0, 15)
    z = np.linspace(10.0, 290.0, 15)
    t = np.arange(0.0, 30.0, 0.5)
    u = _write_bts(tmp_path / "shear.bts", lambda t, y, z: 12.0 * (z / 150.0) ** 0.14 * (1.0 + 0.05 * np.sin(t)) + 0 * y,
                   y, z, t, 150.0, 12.0)
    inside = (y[:, None] ** 2 + (z[None, :] - 150.0) ** 2) <= 120.0 ** 2
    equivalent = wind.read_turbsim(tmp_path / "shear.bts", 120.0, 150.0)
    mean = wind.read_turbsim(tmp_path / "shear.bts", 120.0, 150.0, average="mean")
    # OpenFAST's time: the plane of file time t reaches the rotor (140 m) / (12 m/s) later
    lead = 140.0 / 12.0
    kept = t >= lead
    np.testing.assert_allclose(equivalent.time, t[kept] - lead, atol=1e-5)
    # the file holds 16-bit integers: compare at its resolution
    np.testing.assert_allclose(equivalent.speed, np.cbrt((u[kept][:, inside] ** 3).mean(axis=1)), rtol=2e-4)
    np.testing.assert_allclose(mean.speed, u[kept][:, inside].mean(axis=1), rtol=2e-4)
    assert np.all(equivalent.speed > mean.speed * 1.001)
    assert equivalent.mean_speed == 12.0 and "rotor-equivalent" in equivalent.description
    with pytest.raises(ValueError, match="average must be one of"):
        wind.read_turbsim(tmp_path / "shear.bts", 120.0, 150.0, average="median")
    with pytest.raises(ParameterError, match="grid points inside the rotor disc"):
        wind.read_turbsim(tmp_path / "shear.bts", 120.0, 900.0)


def test_turbsim_field_sampled_by_three_blades(tmp_path):
    """The rotationally sampled reduction: a linear vertical shear cancels over three blades 120 deg
    apart (the blades' disc mean is the hub speed at every instant); a field faster on one side loads
    the rotor at 3P; over whole turns the blades' mean is the disc mean."""
    y = np.linspace(-140.0, 140.0, 29)
    z = np.linspace(10.0, 290.0, 29)
    t = np.arange(0.0, 80.0, 0.05)
    omega = 0.8
    _write_bts(tmp_path / "linear.bts", lambda t, y, z: 12.0 + 0.01 * (z - 150.0) + 0 * t + 0 * y, y, z, t, 150.0, 12.0)
    linear = wind.read_turbsim(tmp_path / "linear.bts", 120.0, 150.0, average="mean", rotor_speed=omega)
    np.testing.assert_allclose(linear.speed, 12.0, rtol=3e-4)
    assert "3 blades sampled at 7.639 rpm" in linear.description and linear.meta["rotor_speed"] == omega
    # the speed as a function of the field's mean speed (uRef, 12 m/s): one read of the file
    seen = []
    by_mean = wind.read_turbsim(tmp_path / "linear.bts", 120.0, 150.0, average="mean",
                                rotor_speed=lambda mean: seen.append(mean) or omega)
    assert seen == [12.0] and by_mean.meta["rotor_speed"] == omega
    np.testing.assert_array_equal(by_mean.speed, linear.speed)
    _write_bts(tmp_path / "side.bts", lambda t, y, z: 12.0 + 2.0 * np.tanh(y / 20.0) ** 3 + 0 * t + 0 * z, y, z, t,
               150.0, 12.0)
    sampled = wind.read_turbsim(tmp_path / "side.bts", 120.0, 150.0, average="mean", rotor_speed=omega)
    disc = wind.read_turbsim(tmp_path / "side.bts", 120.0, 150.0, average="mean")
    v = sampled.speed - sampled.speed.mean()
    spectrum = np.abs(np.fft.rfft(v)) ** 2
    f = np.fft.rfftfreq(v.size, 0.05)
    assert f[np.argmax(spectrum)] == pytest.approx(3.0 * omega / (2.0 * math.pi), abs=0.02)  # 3P
    assert v.std() > 0.05
    turns = sampled.time <= sampled.time[0] + 10 * 2.0 * math.pi / omega  # a whole number of turns
    assert sampled.speed[turns].mean() == pytest.approx(disc.speed.mean(), rel=2e-3)
    # the disc average of a constant field does not move
    assert disc.speed.std() < 1e-3
    with pytest.raises(ValueError, match="rotor_speed must be finite and >= 0"):
        wind.read_turbsim(tmp_path / "side.bts", 120.0, 150.0, rotor_speed=-1.0)
    with pytest.raises(ParameterError, match="side.bts: wind file: expected a grid covering the rotor"):
        wind.read_turbsim(tmp_path / "side.bts", 139.0, 130.0, rotor_speed=omega)


# ------------------------------------------------------------ vertical shear
@settings(max_examples=60, deadline=None)
@given(a=st.floats(5.0, 25.0), b=st.floats(-0.05, 0.05), c=st.floats(-0.05, 0.05), radius=st.floats(20.0, 150.0))
def test_disc_shear_recovers_a_planes_vertical_slope(a, b, c, radius):
    s = np.linspace(-radius, radius, 41)
    y, z = np.meshgrid(s, s, indexing="ij")
    assert wind.disc_shear(y, z, a + b * z + c * y, radius) == pytest.approx(b, abs=1e-12)
    # points outside the disc do not count
    u = np.where(y ** 2 + z ** 2 <= radius ** 2, a + b * z + c * y, 1e3)
    assert wind.disc_shear(y, z, u, radius) == pytest.approx(b, abs=1e-12)


def test_disc_shear_needs_points_in_the_disc_and_the_series_fits_each_time():
    with pytest.raises(ValueError, match="3 or more points inside the disc of radius 1 m"):
        wind.disc_shear([50.0, 60.0, 70.0], [0.0, 0.0, 0.0], [1.0, 2.0, 3.0], 1.0)
    y = np.linspace(-130.0, 130.0, 27)
    z = np.linspace(-130.0, 130.0, 27)
    slopes = np.array([0.0, 0.01, -0.02, 0.035])
    u = 10.0 + slopes[:, None, None] * z[None, None, :] + 0.003 * y[None, :, None] + 0.0 * z
    np.testing.assert_allclose(wind.disc_shear_series(y, z, u, 120.0), slopes, atol=1e-13)


def test_power_law_shear_is_about_alpha_v_over_hub_height():
    """The plane fitted over the disc to V (z / z_hub)^alpha: alpha V / z_hub at the hub, a little more
    for the profile's third-order term (the second cancels over the disc)."""
    s = wind.power_law_shear(14.0, 150.0, 0.14, 120.0)
    assert 0.14 * 14.0 / 150.0 < s < 1.15 * 0.14 * 14.0 / 150.0
    # the quadrature is the plane fitted to the profile over a fine grid of the disc
    g = (np.arange(601) + 0.5) / 601 * 240.0 - 120.0
    y, z = np.meshgrid(g, g, indexing="ij")
    assert s == pytest.approx(wind.disc_shear(y, z, 14.0 * ((150.0 + z) / 150.0) ** 0.14, 120.0), rel=1e-4)
    assert wind.power_law_shear(14.0, 150.0, 0.0, 120.0) == pytest.approx(0.0, abs=1e-15)
    assert wind.power_law_shear(14.0, 1500.0, 0.14, 1.0) == pytest.approx(0.14 * 14.0 / 1500.0, rel=1e-6)
    with pytest.raises(ValueError, match="must lie above the ground"):
        wind.power_law_shear(14.0, 100.0, 0.14, 120.0)


def test_wind_series_carries_the_vertical_shear():
    t = np.array([0.0, 1.0, 2.0])
    assert np.array_equal(wind.WindSeries(t, np.full(3, 10.0)).vertical_shear, np.zeros(3))
    assert np.array_equal(wind.WindSeries(t, np.full(3, 10.0), vertical_shear=0.02).vertical_shear, np.full(3, 0.02))
    with pytest.raises(ValueError, match=r"vertical_shear must be a number or one value per time \(3\), found shape \(2,\)"):
        wind.WindSeries(t, np.full(3, 10.0), vertical_shear=np.zeros(2))
    with pytest.raises(ValueError, match="vertical_shear must be finite"):
        wind.WindSeries(t, np.full(3, 10.0), vertical_shear=np.array([0.0, np.nan, 0.0]))
    with pytest.raises(ValueError, match=r"vertical_shear must be numbers \[1/s\], found 'steep'"):
        wind.WindSeries(t, np.full(3, 10.0), vertical_shear="steep")
    ps = load("params/iea15mw_volturnus.yaml")
    w = wind.for_turbine(ps, 14.0, 1, 20.0)
    expected = wind.power_law_shear(14.0, ps["hub_height"], wind.NORMAL_SHEAR_EXPONENT, ps["rotor_radius"])
    np.testing.assert_array_equal(w.vertical_shear, np.full(w.time.size, expected))


def test_turbsim_field_gives_its_vertical_shear_at_each_time(tmp_path):
    y = np.linspace(-140.0, 140.0, 15)
    z = np.linspace(10.0, 290.0, 15)
    t = np.arange(0.0, 30.0, 0.5)
    _write_bts(tmp_path / "slope.bts", lambda t, y, z: 12.0 + (0.01 + 0.005 * np.sin(t)) * (z - 150.0) + 0.002 * y,
               y, z, t, 150.0, 12.0)
    w = wind.read_turbsim(tmp_path / "slope.bts", 120.0, 150.0)
    lead = 140.0 / 12.0
    expected = 0.01 + 0.005 * np.sin(t[t >= lead])
    np.testing.assert_allclose(w.vertical_shear, expected, atol=2e-5)  # the file's 16-bit resolution
