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
    # Identical tracks (no roll) and front and rear decoupled (pitch inertia m_s a b): four
    # independent quarter cars, so the total is four closed-form wheels but for the road's
    # band (0.011-2.83 cycles/m; the closed form integrates a white velocity over all
    # frequencies) and its finite set of cosines, which the quarter car on the same road shows
    # alone: measured 0.99724 against 0.99718. The car of the report (coherent tracks: roll,
    # and a rear road correlated with the body's response to the front's) departs by 2 %
    # (measured 0.980), independent tracks by 4 % (0.956): the limit makes the agreement.
    ratios = {name: r["total"] for name, r in vehicle_report.departure().items()}
    limit = ratios["identical tracks, pitch inertia m_s a b (the closed form's limit)"]
    quarter = ratios["quarter car (examples/quarter_car_reference.rs), the same left track"]
    assert abs(limit - quarter) < 5e-4, ratios
    assert abs(limit - 1.0) < 5e-3, ratios
    assert abs(ratios["coherent tracks (the report's car)"] - 1.0) > 0.01, ratios
    assert abs(ratios["independent tracks"] - 1.0) > 0.02, ratios


def test_passive_ride_statistics_on_a_short_run():
    # Harvest and comfort over 1-2 s: more load resistance, less damping and a larger load share
    # of the damper's power (R / (R_int + R)): more harvest, and a rougher ride.
    low, high = (vehicle_report.passive_ride(r, 2.0, skip=1.0) for r in (10.0, 160.0))
    for ride in (low, high):
        assert ride["P_load"] == pytest.approx(sum(ride["P_corner"].values()), rel=1e-12)
        assert 0.0 < ride["a_w"] < 5.0
    assert high["P_load"] > low["P_load"] and high["a_w"] > low["a_w"]


SKYHOOK_SIGNALS = (
    ssp.SIGNALS
    + [(ssp.CONTROLLERS[c], "R_load") for c in ssp.CORNERS]
    + [(ssp.CAR, f"{q}_{c}") for c in ssp.CORNERS for q in ("v_body", "v_stroke")]
)


def skyhook_law(v_body, v_stroke, c_sky=1500.0, k=34_835.86, r_int=10.2, r_min=10.0, r_max=490.0):
    """The issue's law, restated: c_des = c_sky v_body / v_stroke where dissipative, R_load =
    K / c_des - R_int clipped to [R_min, R_max] (R_max where c_des is 0)."""
    dissipative = v_body * v_stroke > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.where(dissipative, k / (c_sky * v_body / v_stroke) - r_int, np.inf)
    return np.clip(r, r_min, r_max)


@pytest.fixture(scope="module")
def skyhook_fmpy(archive):
    return ssp.run_fmpy(1e-3, 0.5, case="skyhook_iso_c_50", signals=SKYHOOK_SIGNALS)


def test_the_skyhook_case_moves_the_load_within_its_range(skyhook_fmpy):
    loads = np.concatenate([skyhook_fmpy[f"{ssp.CONTROLLERS[c]}.R_load"] for c in ssp.CORNERS])
    assert loads.min() >= 10.0 and loads.max() <= 490.0
    # Both ends of the range and loads between them (not a passive case by mistake).
    assert np.any(loads == 10.0) and np.any(loads == 490.0)
    assert np.any((loads > 10.0) & (loads < 490.0))


def test_the_skyhook_case_in_ecos_and_the_fmpy_master_within_the_coupling_error(skyhook_fmpy):
    # Both step every FMU and then transfer, but the controller is direct feedthrough: the
    # fmpy master (libcosim's Jacobi) reads every output before it sets any input, so R_load
    # reaches the strut from the controller's inputs of the point before (one step late), while
    # Ecos transfers link after link and passes on the R_load of the car's new velocities. Each
    # follows the skyhook law on its own samples, and their cars differ by less than Jacobi's
    # coupling error at 1 ms (3.7e-2 of the stroke on the bump, README); measured: 5e-3 to
    # 2.4e-2 of the scale of each (pitch the largest).
    ecos = ssp.run_ecos(1e-3, 0.5, case="skyhook_iso_c_50", signals=SKYHOOK_SIGNALS)
    for c in ssp.CORNERS:
        v = {run: (r[f"car.v_body_{c}"], r[f"car.v_stroke_{c}"]) for run, r in (("fmpy", skyhook_fmpy), ("ecos", ecos))}
        load = f"{ssp.CONTROLLERS[c]}.R_load"
        np.testing.assert_allclose(skyhook_fmpy[load][1:], skyhook_law(*(x[:-1] for x in v["fmpy"])), rtol=1e-9)
        np.testing.assert_allclose(ecos[load][1:], skyhook_law(*(x[1:] for x in v["ecos"])), rtol=1e-9)
    for name in ["car.heave", "car.pitch", "car.roll", *(f"car.stroke_{c}" for c in ssp.CORNERS)]:
        scale = np.max(np.abs(skyhook_fmpy[name]))
        difference = np.max(np.abs(ecos[name] - skyhook_fmpy[name]))
        assert difference < 5e-2 * scale, (name, difference / scale)


def test_the_skyhook_case_differs_from_the_passive_one(skyhook_fmpy):
    # The controller's loads reach the struts: the same road with 10 Ohm fixed moves the body
    # differently (a check that the skyhook case is not the passive one under another name).
    passive = ssp.run_fmpy(1e-3, 0.5, case="iso_c_50")
    heave = skyhook_fmpy["car.heave"]
    assert np.max(np.abs(passive["car.heave"] - heave)) > 0.05 * np.max(np.abs(heave))


def test_the_skyhook_is_more_comfortable_than_a_passive_load_at_its_mean_resistance():
    # 3 s of the class C road, statistics over 1-3 s: the skyhook (c_sky 1500, fmpy master,
    # Jacobi at 1 ms) against every corner held at the skyhook's time-mean load on the same
    # road (monolithic). Measured over 2-6 s: a_w 0.95 against 1.44 m/s^2 (the skyhook damps
    # the body where a high fixed load would not), harvest 155 against 240 W.
    sky = vehicle_report.cosim_ride({"c_sky": 1500.0}, 3.0, 1e-3, skip=1.0)
    same = vehicle_report.passive_ride(sky["R_mean"], 3.0, skip=1.0)
    assert 10.0 < sky["R_mean"] < 490.0
    assert sky["a_w"] < 0.85 * same["a_w"], (sky, same)
