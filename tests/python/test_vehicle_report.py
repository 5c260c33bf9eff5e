"""The full-car report's functions (ehsa_fmu.vehicle_report) on short horizons, and the SSP
archive's skyhook case: fmpy master against Ecos, skyhook against the passive load."""

import math

import numpy as np
import pytest
from ehsa_fmu import iso2631, paths, ssp, vehicle_report


@pytest.fixture(scope="module")
def archive():
    for identifier in set(ssp.COMPONENTS.values()):
        if not paths.fmu(identifier).is_file():
            pytest.fail(f"{identifier}.fmu is missing: run `cargo fmu` first", pytrace=False)
    return ssp.write()


def test_weighted_rms_of_sinusoids_is_wk_times_their_rms():
    # Whole periods in the record: the spectrum has one line per sinusoid, so the weighted
    # RMS is sqrt(sum (|Wk(f)| A / sqrt 2)^2) to rounding. A constant is weighted by Wk(0) = 0.
    dt, n = 1e-3, 20_000
    t = np.arange(n) * dt
    a = 0.7 + 1.5 * np.sin(2 * math.pi * 4.0 * t) + 0.4 * np.cos(2 * math.pi * 1.0 * t + 0.3)
    expected = math.hypot(iso2631.wk(4.0) * 1.5, iso2631.wk(1.0) * 0.4) / math.sqrt(2)
    assert vehicle_report.weighted_rms(a, dt) == pytest.approx(expected, rel=1e-12)
    # ISO 2631-1 Table 3 at 4 Hz is 0.967 (its rounding: 5e-4).
    assert vehicle_report.weighted_rms(np.sin(2 * math.pi * 4.0 * t), dt) * math.sqrt(2) == pytest.approx(
        0.967, abs=1e-3
    )


def test_the_closed_form_is_the_examples_and_zuo_zhangs_formula():
    # pi^2 k_t Gd(n0) n0^2 V: class C (Gd = 256e-6 m^3), 50 km/h, k_t = 200 kN/m, times 10/20.2.
    expected = math.pi**2 * 200e3 * 256e-6 * 0.01 * (50 / 3.6) * 10 / 20.2
    assert vehicle_report.zuo_zhang(2, 50 / 3.6) == pytest.approx(expected, rel=1e-14)
    _, example = vehicle_report.steady_power(2, 50 / 3.6)
    assert example == pytest.approx(expected, rel=1e-12)


def test_the_full_car_harvests_the_closed_form_in_its_limit():
    # Front and rear decoupled (pitch inertia m_s a b) and independent tracks: four
    # uncorrelated wheels, so the total is four closed-form wheels but for the road's band
    # (0.011-2.83 cycles/m: the closed form integrates a white velocity over all frequencies)
    # and its realisation's finite set of cosines. The departures of the real car (rear road
    # correlated with the front's response, coherent tracks) are larger: it is the limit that
    # makes the agreement, not the tolerance.
    ratios = vehicle_report.departure()
    limit = ratios["decoupled, independent tracks (the closed form's limit)"]
    assert abs(limit - 1.0) < 0.03, ratios
    as_is = ratios["as is (coherent tracks)"]
    assert abs(as_is - 1.0) > 2 * abs(limit - 1.0), ratios


def test_passive_ride_statistics_on_a_short_run():
    # Harvest and comfort over 1-3 s: more load resistance, less damping and less power.
    low, high = (vehicle_report.passive_ride(r, 3.0, skip=1.0) for r in (10.0, 160.0))
    for ride in (low, high):
        assert ride["P_load"] == pytest.approx(sum(ride["P_corner"].values()), rel=1e-12)
        assert 0.0 < ride["a_w"] < 5.0
    assert high["P_load"] < low["P_load"]


@pytest.fixture(scope="module")
def skyhook_fmpy(archive):
    return ssp.run_fmpy(1e-3, 1.0, case="skyhook_iso_c_50", signals=vehicle_report.RIDE_SIGNALS + ssp.SIGNALS)


def test_the_skyhook_case_moves_the_load_within_its_range(skyhook_fmpy):
    loads = np.concatenate([skyhook_fmpy[f"{ssp.CONTROLLERS[c]}.R_load"] for c in ssp.CORNERS])
    assert loads.min() >= 10.0 and loads.max() <= 490.0
    # Both ends of the range and loads between them (not a passive case by mistake).
    assert np.any(loads == 10.0) and np.any(loads == 490.0)
    assert np.any((loads > 10.0) & (loads < 490.0))


def test_the_skyhook_case_in_ecos_is_the_fmpy_masters_jacobi_scheme(skyhook_fmpy):
    # Same algorithm (Jacobi; the controller sees the car's velocities of the last point).
    # States agree to rounding; outputs that follow from inputs are Ecos's one sample later
    # (it reads after the transfer). Measured: 1e-13 of each signal's scale.
    ecos = ssp.run_ecos(1e-3, 1.0, case="skyhook_iso_c_50")
    for name in ssp.STATE_SIGNALS:
        values = skyhook_fmpy[name]
        scale = np.max(np.abs(values))
        assert np.max(np.abs(ecos[name] - values)) <= 1e-10 * scale, name
    for c in ssp.CORNERS:
        name = f"{ssp.CONTROLLERS[c]}.R_load"
        assert np.max(np.abs(ecos[name][:-1] - skyhook_fmpy[name][1:])) <= 1e-10 * 490.0, name


def test_the_skyhook_case_in_ecos_and_the_extrapolating_master_agree_within_the_coupling_error():
    # Different schemes: Jacobi's first-order coupling error (3.7e-2 of the stroke at 1 ms on
    # the bump, model notes Sect. 11 / README) bounds their difference.
    ecos = ssp.run_ecos(1e-3, 1.0, case="skyhook_iso_c_50")
    extrapolating = ssp.run_fmpy(1e-3, 1.0, case="skyhook_iso_c_50", scheme="extrapolating")
    strokes = [f"{ssp.CAR}.stroke_{c}" for c in ssp.CORNERS]
    scale = max(np.max(np.abs(extrapolating[s])) for s in strokes)
    difference = max(np.max(np.abs(ecos[s] - extrapolating[s])) for s in strokes) / scale
    assert difference < 0.05, difference


def test_the_skyhook_is_more_comfortable_than_a_passive_load_at_its_mean_resistance():
    # 4 s of the class C road (statistics over 1-4 s): the skyhook (c_sky 1500) against every
    # corner held at the skyhook's time-mean load on the same road. Measured (4 s): see the
    # report for long runs; the skyhook's a_w is clearly lower here.
    sky = vehicle_report.cosim_ride({"c_sky": 1500.0}, 4.0, 1e-3, skip=1.0)
    same = vehicle_report.passive_ride(sky["R_mean"], 4.0, skip=1.0)
    assert 10.0 < sky["R_mean"] < 490.0
    assert sky["a_w"] < 0.9 * same["a_w"], (sky, same)
