"""Co-simulation of BallScrewEHSA (suspension) with QuarterCarRoad (wheel and road).

Two masters over the same two FMUs, and the exact monolithic reference:

* ``run_fmpy(..., scheme="jacobi")``: the fixed-step Jacobi scheme of libcosim's
  ``fixedStep`` algorithm, reproduced with fmpy. After every step, every output is read,
  then every connected input is set from those values (zero-order hold over the next step),
  then both FMUs step from the same time. The loop ``a_hub -> a_base -> F_base -> F_strut``
  is algebraic (both links are direct feedthrough); Jacobi breaks it with a one-step delay.
* ``run_fmpy(..., scheme="gauss-seidel")``: the wheel steps first with the strut force
  extrapolated linearly (its rate from ``fmi2GetRealOutputDerivatives`` of ``F_base``, passed
  with ``fmi2SetRealInputDerivatives``); the harvester then steps with ``a_base`` interpolated
  linearly between the wheel's accelerations at both ends of the step (order-1 input
  derivative); at the new time the algebraic loop is closed exactly with the directional
  derivative d F_base / d a_base: ``a = a_w + (F_e - F_x) / (m_u - J)``.
* ``run_libcosim(...)``: libcosim (Open Simulation Platform, ``libcosimpy``) on
  ``examples/cosim/OspSystemStructure.xml``.
* ``reference(...)``: the monolithic 2-DOF quarter car solved exactly in the Rust core
  (``examples/quarter_car_reference.rs``).
"""

import os
import tempfile

import numpy as np

from . import paths, rust_examples
from .fmu import FmuInstance, unique_name

ROOT = str(paths.ROOT)
EHSA_FMU = str(paths.fmu("BallScrewEHSA"))
WHEEL_FMU = str(paths.fmu("QuarterCarRoad"))
# Its FMU paths are relative to it (../../target/fmu).
OSP_STRUCTURE = str(paths.ROOT / "examples" / "cosim" / "OspSystemStructure.xml")

# The vehicle of the examples: a 300-kg quarter body on a 20 kN/m spring (1.27 Hz with the
# harvester's inertance) and the harvester at 10 Ohm (damping ratio 0.34), on the
# QuarterCarRoad defaults (40 kg, 200 kN/m tyre). The same values are in
# OspSystemStructure.xml.
EHSA_START = {"A": 0.0, "m": 300.0, "k": 20000.0, "R_load": 10.0}
BUMP = {"road": 1, "speed": 10.0, "bump_height": 0.05, "bump_length": 2.0, "bump_position": 5.0}

SIGNALS = ["z", "v", "y_hub", "v_hub", "a_hub", "a_body", "F_base", "P_load", "E_load"]


def run_fmpy(step, t_end, ehsa_start=EHSA_START, wheel_start=BUMP, scheme="jacobi"):
    """Runs the coupled pair with fmpy; returns a dict of arrays over the communication points."""
    ehsa = FmuInstance(EHSA_FMU, name=unique_name("ehsa"))
    wheel = FmuInstance(WHEEL_FMU, name=unique_name("wheel"))
    ehsa.set(ehsa_start)
    wheel.set(wheel_start)
    for f in (ehsa, wheel):
        f.slave.setupExperiment(startTime=0.0)
        f.slave.enterInitializationMode()
        f.time = f.start = 0.0
    m_u = wheel.get("m_u")

    def transfer():
        hub = wheel.get("y_hub", "v_hub", "a_hub")
        force = ehsa.get("F_base")
        ehsa.set(dict(zip(["y_base", "v_base", "a_base"], hub, strict=True)))
        wheel.set({"F_strut": force})

    transfer()
    for f in (ehsa, wheel):
        f.slave.exitInitializationMode()
    transfer()
    steps = int(round(t_end / step))
    record = {name: np.empty(steps + 1) for name in SIGNALS}
    record["time"] = np.arange(steps + 1) * step

    def sample(i):
        for name, value in zip(
            ["z", "v", "a_body", "F_base", "P_load", "E_load"],
            ehsa.get("z", "v", "a_body", "F_base", "P_load", "E_load"),
        ):
            record[name][i] = value
        for name, value in zip(["y_hub", "v_hub", "a_hub"], wheel.get("y_hub", "v_hub", "a_hub")):
            record[name][i] = value

    sample(0)
    ehsa_vr = ehsa.vr
    for i in range(steps):
        t = i * step
        h = (i + 1) * step - t
        if scheme == "jacobi":
            # As libcosim: both step, the outputs are observed, then they move
            # to the inputs for the next step.
            ehsa.slave.doStep(t, h)
            wheel.slave.doStep(t, h)
            sample(i + 1)
            transfer()
            continue
        elif scheme == "gauss-seidel":
            # dF/dt and the hub's jerk depend on each other through the same loop:
            # F' = F'_0 + J j and j = j_0 + F' / m_u, with F'_0 and j_0 the rates
            # each FMU reports for a zero rate of its input.
            jacobian = ehsa.slave.getDirectionalDerivative([ehsa_vr["F_base"]], [ehsa_vr["a_base"]], [1.0])[0]
            force_rate_0 = ehsa.slave.getRealOutputDerivatives([ehsa_vr["F_base"]], [1])[0]
            jerk_0 = wheel.slave.getRealOutputDerivatives([wheel.vr["a_hub"]], [1])[0]
            force_rate = (force_rate_0 + jacobian * jerk_0) / (1.0 - jacobian / m_u)
            wheel.slave.setRealInputDerivatives([wheel.vr["F_strut"]], [1], [force_rate])
            a_start = wheel.get("a_hub")
            wheel.slave.doStep(t, h)
            y1, v1, a1 = wheel.get("y_hub", "v_hub", "a_hub")
            ehsa.slave.setRealInputDerivatives([ehsa_vr["a_base"]], [1], [(a1 - a_start) / h])
            ehsa.slave.doStep(t, h)
            # Close the loop at t + h: F = F_e + J (a - a1) and a = a1 + (F - F_x) / m_u.
            ehsa.set({"y_base": y1, "v_base": v1, "a_base": a1})
            force_e = ehsa.get("F_base")
            force_x = wheel.get("F_strut")
            a = a1 + (force_e - force_x) / (m_u - jacobian)
            ehsa.set({"a_base": a})
            wheel.set({"F_strut": ehsa.get("F_base")})
        else:
            raise ValueError(f"unknown scheme {scheme}")
        sample(i + 1)
    ehsa.close()
    wheel.close()
    return record


def run_libcosim(step, t_end, structure=OSP_STRUCTURE):
    """Runs OspSystemStructure.xml (whose step is replaced by `step`) in libcosim."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    with open(structure) as f:
        text = f.read().replace("<BaseStepSize>0.001</BaseStepSize>", f"<BaseStepSize>{step!r}</BaseStepSize>")
    # The FMU paths in the structure are relative to it: write the copy beside it.
    path = os.path.join(os.path.dirname(structure), f".osp-{os.getpid()}.xml")
    with open(path, "w") as f:
        f.write(text)
    try:
        execution = CosimExecution.from_osp_config_file(path)
    finally:
        os.remove(path)
    if True:
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer)
        ehsa = execution.slave_index_from_instance_name("ehsa")
        wheel = execution.slave_index_from_instance_name("wheel")
        refs = {
            (index, v.name.decode()): v.reference for index in (ehsa, wheel) for v in execution.slave_variables(index)
        }
        steps = int(round(t_end / step))
        record = {name: np.empty(steps + 1) for name in SIGNALS}
        record["time"] = np.arange(steps + 1) * step
        ehsa_names = ["z", "v", "a_body", "F_base", "P_load", "E_load"]
        wheel_names = ["y_hub", "v_hub", "a_hub"]
        for i in range(steps + 1):
            if i > 0:
                execution.step(1)
            for index, names in ((ehsa, ehsa_names), (wheel, wheel_names)):
                values = observer.last_real_values(index, [refs[(index, n)] for n in names])
                for name, value in zip(names, values):
                    record[name][i] = value
        return record


def reference(t_end, dt, ehsa_start=EHSA_START, wheel_start=BUMP):
    """The exact monolithic solution from the Rust core, at multiples of `dt`."""
    road = {0: "flat", 1: "bump", 2: "sine", 3: "iso"}[int(wheel_start.get("road", 1))]
    keys = {
        "m": "m",
        "k": "k",
        "R_load": "r_load",
        "m_u": "m_u",
        "k_t": "k_t",
        "c_t": "c_t",
        "speed": "speed",
        "bump_height": "bump_height",
        "bump_length": "bump_length",
        "bump_position": "bump_position",
        "sine_amplitude": "sine_amplitude",
        "sine_wavelength": "sine_wavelength",
        "road_class": "class",
        "seed": "seed",
        "iso_n_min": "n_min",
        "iso_n_max": "n_max",
        "iso_count": "count",
    }
    args = [f"road={road}", f"t_end={t_end!r}", f"dt={dt!r}"]
    for name, value in {**ehsa_start, **wheel_start}.items():
        if name in keys:
            args.append(f"{keys[name]}={value!r}")
    with tempfile.NamedTemporaryFile(suffix=".csv", delete=False) as f:
        out = f.name
    try:
        rust_examples.run("quarter_car_reference", [*args, f"out={out}"])
        data = np.genfromtxt(out, delimiter=",", names=True)
    finally:
        os.remove(out)
    return {name: data[name] for name in data.dtype.names}


def stroke_error(coupled, exact):
    """max |z - z_ref| / max |z_ref| on the common time points."""
    every = int(round((coupled["time"][1] - coupled["time"][0]) / (exact["time"][1] - exact["time"][0])))
    z_ref = exact["z"][::every][: len(coupled["z"])]
    return np.max(np.abs(coupled["z"] - z_ref)) / np.max(np.abs(z_ref))
