"""BallScrewStrut.fmu (models/ballscrew_strut) through fmpy: the force against the paper's
formulas (python/ehsa_fmu/reference.py), and the harvested energy over one step with
polynomial inputs (fmi2SetRealInputDerivatives) against numpy's exact polynomial integral."""

import pytest
from ehsa_fmu import paths
from ehsa_fmu import reference as ref
from ehsa_fmu.fmu import FmuInstance
from fmpy.fmi1 import FMICallException
from numpy.polynomial import Polynomial

K, R_LOAD = 20_000.0, 10.0


@pytest.fixture
def strut():
    path = paths.fmu("BallScrewStrut")
    if not path.is_file():
        pytest.fail("BallScrewStrut.fmu is missing: run `cargo fmu` first", pytrace=False)
    s = FmuInstance(str(path))
    s.init(k=K, R_load=R_LOAD)
    yield s
    s.close()


def test_the_force_is_spring_damper_and_inertance_on_the_stroke(strut):
    top, bottom = (0.012, 0.4, 3.0), (0.002, -0.1, -5.0)
    strut.set(dict(zip(["x_top", "v_top", "a_top", "x_bottom", "v_bottom", "a_bottom"], top + bottom, strict=True)))
    p = ref.params(k=K)
    z, v, a = (t - b for t, b in zip(top, bottom, strict=True))
    expected = K * z + ref.c_eq(p, R_LOAD) * v + ref.added_mass(p) * a
    # Independent formulas of the same quantities: rounding only.
    assert strut.get("F_strut") == pytest.approx(expected, rel=1e-13)
    assert strut.get("stroke", "v_stroke", "a_stroke") == pytest.approx([z, v, a], rel=1e-15)
    assert strut.get("P_load") == pytest.approx(ref.load_power_gain(p, R_LOAD) * v * v, rel=1e-13)


def test_energy_over_a_step_is_exact_for_quadratic_velocities(strut):
    vr = strut.vr
    strut.set({"v_top": 0.3, "v_bottom": -0.05})
    strut.slave.setRealInputDerivatives([vr["v_top"], vr["v_top"], vr["v_bottom"]], [1, 2, 1], [2.0, -40.0, -1.0])
    h = 0.05
    strut.slave.doStep(0.0, h)
    velocity = Polynomial([0.35, 3.0, -20.0])  # 0.35 + (2 + 1) t - 40 t^2 / 2
    square = (velocity**2).integ()(h)
    g = ref.load_power_gain(ref.params(k=K), R_LOAD)
    assert strut.get("E_load") == pytest.approx(g * square, rel=1e-13)
    # The inputs end the step on their polynomials.
    assert strut.get("v_stroke") == pytest.approx(velocity(h), rel=1e-14)


def test_a_rate_of_r_load_is_refused(strut):
    with pytest.raises(FMICallException):
        strut.slave.setRealInputDerivatives([strut.vr["R_load"]], [1], [1.0])
    assert any("R_load" in m for m in strut.errors())
