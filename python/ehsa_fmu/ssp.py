"""The full car with four harvesters as an SSP 1.0 archive, generated from one description,
and the masters that run it.

The system: ``car`` (FullCarRide, its passive struts set to zero), ``strut_fl`` ...
``strut_rr`` (BallScrewStrut, the harvester between body corner and hub) and ``skyhook_fl`` ...
``skyhook_rr`` (SkyhookController, the load of each harvester). Per corner the car's
body-corner motion drives the strut's top, its hub motion the strut's bottom, and the strut's
force drives the car's ``F_strut_*`` (docs/model-notes.md, Sect. 11); the car's body-corner
and stroke velocities drive the controller, whose ``R_load`` is the strut's load. A passive
case clamps the controller to one load (``R_min = R_max = R``); a skyhook case opens the
range.

``write()`` makes ``target/cosim/FullCarEHSA.ssp``: ``SystemStructure.ssd``, the two FMUs under
``resources/`` and one parameter set per case, ``resources/<case>.ssv`` (its ParameterSet named
after the case). Each component binds every case's file, the default case first: Ecos applies
the set named at its ``init``; libcosim's C API (which libcosimpy wraps) has no such choice: it
applies each component's first binding of the archive's ``SystemStructure.ssd`` (its C++ loader
keeps the other sets by name, but ``cosim_ssp_execution_create`` passes on only the default).
So the archive also holds, at its root, one SSP variant per other case, ``<case>.ssd``: the
same system with that case's binding first (``ssd(case)``), which libcosim loads by its path.
A case's file names each parameter once, by its variable name, and the
two component kinds share no parameter name, so binding the same file to every component sets
each parameter on the components that have it (SSP skips names a component lacks, as libcosim
does). Component-level bindings are what libcosim's SSP loader reads (it ignores system-level
ones and the binding ``prefix``).

``run_fmpy()`` is the project's master: it reads the archive (the .ssd, a case's .ssv, the FMUs)
and runs libcosim's fixed-step Jacobi scheme with fmpy, or a second-order scheme that closes
the algebraic loop and extrapolates the inputs; ``run_libcosim()`` runs the archive in
libcosim's SSP loader (the case's variant), ``run_ecos()`` in Ecos's (ecospy), both the Jacobi
scheme.
"""

import os
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import fmpy
import numpy as np

from . import paths
from .fmu import FmuInstance, unique_name

SSP = paths.TARGET / "cosim" / "FullCarEHSA.ssp"
CORNERS = ["fl", "fr", "rl", "rr"]
CAR = "car"
STRUTS = {c: f"strut_{c}" for c in CORNERS}
CONTROLLERS = {c: f"skyhook_{c}" for c in CORNERS}
COMPONENTS = {
    CAR: "FullCarRide",
    **{s: "BallScrewStrut" for s in STRUTS.values()},
    **{s: "SkyhookController" for s in CONTROLLERS.values()},
}

# The car's outputs that move each strut's ends, and the strut's force back.
_TOP_BOTTOM = [
    ("x_body", "x_top"),
    ("v_body", "v_top"),
    ("a_body", "a_top"),
    ("y_hub", "x_bottom"),
    ("v_hub", "v_bottom"),
    ("a_hub", "a_bottom"),
]


def connections():
    """(start element, start connector, end element, end connector), every link of the system."""
    links = []
    for corner, strut in STRUTS.items():
        links += [(CAR, f"{car}_{corner}", strut, end) for car, end in _TOP_BOTTOM]
        links.append((strut, "F_strut", CAR, f"F_strut_{corner}"))
        # The controller reads the car's velocities (states: no algebraic loop through it).
        controller = CONTROLLERS[corner]
        links += [(CAR, f"v_body_{corner}", controller, "v_body"), (CAR, f"v_stroke_{corner}", controller, "v_stroke")]
        links.append((controller, "R_load", strut, "R_load"))
    return links


# The harvester of the monolithic reference (examples/full_car_reference.rs): Table 1 on a
# 20 kN/m spring at 10 Ohm (the controller clamped to it); the car's own struts removed (the
# harvester brings spring and damper).
def passive(r_load):
    """A fixed load: the controller's range closed to `r_load` (Ohm)."""
    return {"R_min": float(r_load), "R_max": float(r_load)}


_HARVESTER = {"k": 20000.0, **passive(10.0)}
_NO_PASSIVE_STRUT = {"k_s_front": 0.0, "k_s_rear": 0.0, "c_s_front": 0.0, "c_s_rear": 0.0}
_ISO_C_50 = {"road": 3, "road_class": 2, "tracks": 1, "speed": 50.0 / 3.6}
# The skyhook: the controller's defaults (c_sky = 1500 N s/m over the paper's 10-490 Ohm).
SKYHOOK = {"c_sky": 1500.0, "R_min": 10.0, "R_max": 490.0}
CASES = {
    # A 5-cm, 2-m bump under the left wheels at 72 km/h: heave, pitch and roll.
    "bump_left": {**_NO_PASSIVE_STRUT, **_HARVESTER, "road": 1, "road_sides": 1, "speed": 20.0},
    # The same bump under both tracks: no roll.
    "bump_both": {**_NO_PASSIVE_STRUT, **_HARVESTER, "road": 1, "road_sides": 0, "speed": 20.0},
    # ISO 8608 class C, coherent tracks, 50 km/h.
    "iso_c_50": {**_NO_PASSIVE_STRUT, **_HARVESTER, **_ISO_C_50},
    # The same road with the skyhook controlling each load.
    "skyhook_iso_c_50": {**_NO_PASSIVE_STRUT, **_HARVESTER, **_ISO_C_50, **SKYHOOK},
}
DEFAULT_CASE = "bump_left"
# The example's keys for each passive case (examples/full_car_reference.rs).
REFERENCE_ARGS = {
    "bump_left": {"road": "bump", "sides": "left", "speed": 20.0, "k": 20000.0, "r_load": 10.0},
    "bump_both": {"road": "bump", "sides": "both", "speed": 20.0, "k": 20000.0, "r_load": 10.0},
    "iso_c_50": {"road": "iso", "class": 2, "tracks": "coherent", "speed": 50.0 / 3.6, "k": 20000.0, "r_load": 10.0},
}

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
for _prefix, _uri in NS.items():
    ET.register_namespace(_prefix, _uri)


def _q(prefix, tag):
    return f"{{{NS[prefix]}}}{tag}"


_SSC_TYPE = {"Real": "Real", "Integer": "Integer", "Boolean": "Boolean"}


def _variables(model_identifier):
    md = fmpy.read_model_description(str(paths.require_fmu(model_identifier)))
    return {v.name: v for v in md.modelVariables}


def ssv(case):
    """The .ssv text of a case: one ParameterSet named after it."""
    types = {}
    for identifier in set(COMPONENTS.values()):
        for name, v in _variables(identifier).items():
            types.setdefault(name, v.type)
    root = ET.Element(_q("ssv", "ParameterSet"), {"version": "1.0", "name": case})
    parameters = ET.SubElement(root, _q("ssv", "Parameters"))
    for name, value in CASES[case].items():
        parameter = ET.SubElement(parameters, _q("ssv", "Parameter"), {"name": name})
        kind = types[name]
        text = repr(float(value)) if kind == "Real" else str(int(value))
        ET.SubElement(parameter, _q("ssv", kind), {"value": text})
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True)


def ssd(default_case=DEFAULT_CASE, t_end=2.0):
    """The SystemStructure.ssd text: the components with every connector the system uses
    (connections and the parameters of every case), their bindings to every case (the
    default first), the connections."""
    used = {name: set() for name in COMPONENTS}
    for start, start_conn, end, end_conn in connections():
        used[start].add(start_conn)
        used[end].add(end_conn)
    root = ET.Element(_q("ssd", "SystemStructureDescription"), {"name": "FullCarEHSA", "version": "1.0"})
    system = ET.SubElement(
        root,
        _q("ssd", "System"),
        {"name": "FullCarEHSA", "description": "FullCarRide with a BallScrewStrut harvester at each corner"},
    )
    elements = ET.SubElement(system, _q("ssd", "Elements"))
    for name, identifier in COMPONENTS.items():
        variables = _variables(identifier)
        component = ET.SubElement(
            elements,
            _q("ssd", "Component"),
            {"name": name, "type": "application/x-fmu-sharedlibrary", "source": f"resources/{identifier}.fmu"},
        )
        connectors = ET.SubElement(component, _q("ssd", "Connectors"))
        names = used[name] | {p for values in CASES.values() for p in values if p in variables}
        for connector in sorted(names, key=lambda n: variables[n].valueReference):
            v = variables[connector]
            ET.SubElement(
                ET.SubElement(connectors, _q("ssd", "Connector"), {"name": connector, "kind": v.causality}),
                _q("ssc", _SSC_TYPE[v.type]),
            )
        bindings = ET.SubElement(component, _q("ssd", "ParameterBindings"))
        for case in [default_case, *(c for c in CASES if c != default_case)]:
            ET.SubElement(bindings, _q("ssd", "ParameterBinding"), {"source": f"resources/{case}.ssv"})
    links = ET.SubElement(system, _q("ssd", "Connections"))
    for start, start_conn, end, end_conn in connections():
        ET.SubElement(
            links,
            _q("ssd", "Connection"),
            {"startElement": start, "startConnector": start_conn, "endElement": end, "endConnector": end_conn},
        )
    ET.SubElement(root, _q("ssd", "DefaultExperiment"), {"startTime": "0.0", "stopTime": repr(float(t_end))})
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True)


def variant(case):
    """The archive member of a case's variant: an .ssd at the root (SSP's variants),
    the system with that case bound first, for libcosim (`run_libcosim`)."""
    return f"{case}.ssd"


def write(path=SSP, default_case=DEFAULT_CASE):
    """Writes the archive (from the packaged FMUs of target/fmu); returns its path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_suffix(".ssp.partial")
    with zipfile.ZipFile(partial, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("SystemStructure.ssd", ssd(default_case))
        for identifier in sorted(set(COMPONENTS.values())):
            archive.write(paths.require_fmu(identifier), f"resources/{identifier}.fmu")
        for case in CASES:
            archive.writestr(f"resources/{case}.ssv", ssv(case))
        for case in CASES:
            if case != default_case:
                archive.writestr(variant(case), ssd(case))
    os.replace(partial, path)
    return path


# --- reading an archive ----------------------------------------------------------------


def read(directory):
    """An extracted archive's system: {component: (fmu path, [.ssv paths])} and the connections."""
    return read_description(Path(directory) / "SystemStructure.ssd")


def read_description(path):
    """An .ssd's system (paths relative to its folder, the archive's root), as `read`."""
    directory = Path(path).parent
    root = ET.parse(path).getroot()
    system = root.find("ssd:System", NS)
    components = {}
    for component in system.find("ssd:Elements", NS).findall("ssd:Component", NS):
        sources = [
            directory / b.get("source") for b in component.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS)
        ]
        components[component.get("name")] = (directory / component.get("source"), sources)
    links = [
        (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        for c in system.find("ssd:Connections", NS).findall("ssd:Connection", NS)
    ]
    return components, links


def parameters(ssv_path):
    """{name: value} of a .ssv file (a path or a file object) (Real as float, Integer as int, Boolean as bool)."""
    values = {}
    for p in ET.parse(ssv_path).getroot().findall("ssv:Parameters/ssv:Parameter", NS):
        (value,) = list(p)
        kind = value.tag.split("}")[1]
        text = value.get("value")
        values[p.get("name")] = {"Real": float, "Integer": int, "Boolean": lambda s: s == "true"}[kind](text)
    return values


def _set_name(ssv_path):
    return ET.parse(ssv_path).getroot().get("name")


# Signals the masters record: (component, variable). The car's are its states (or follow from
# them); a strut's stroke, force and power follow from its inputs, so a master that reads
# outputs before moving them to the inputs (libcosim, this project's) sees them a step late
# against one that reads after (Ecos); its E_load is a state.
SIGNALS = (
    [(CAR, q) for q in ("heave", "pitch", "roll")]
    + [(CAR, f"stroke_{c}") for c in CORNERS]
    + [(STRUTS[c], q) for c in CORNERS for q in ("stroke", "v_stroke", "F_strut", "P_load", "E_load")]
)
STATE_SIGNALS = [f"{c}.{v}" for c, v in SIGNALS if c == CAR or v == "E_load"]


def run_fmpy(step, t_end, case=None, ssp=SSP, signals=SIGNALS, scheme="jacobi", overrides=None):
    """Runs the archive with fmpy. `scheme`:

    * ``"jacobi"``: libcosim's fixed-step scheme: every FMU steps from the same time, then
      every connected input takes its output's new value (held over the next step); the
      outputs are read before that transfer, as libcosim's observer does. First order.
    * ``"extrapolating"``: at each communication point the master closes the algebraic loop
      (accelerations -> strut force -> accelerations) exactly, and likewise the loop of their
      first derivatives, which it passes on as input derivatives, so every input moves
      linearly over the step; outputs are read after the loop is closed. Second order in the
      car-strut loop. The controllers read the car's velocities (states) at the point, so
      their ``R_load`` is known before the loop is closed and held over the step (it is
      Discrete): a sampled controller with a zero-order hold at the communication step.

    `case` picks the parameter set of that name instead of the first bound; `overrides`
    ({name: value}) then sets those parameters on every component that has them. Returns
    {"time": ..., "component.variable": ...} over the communication points."""
    with tempfile.TemporaryDirectory() as tmp:
        with zipfile.ZipFile(ssp) as archive:
            archive.extractall(tmp)
        components, links = read(tmp)
        instances = {}
        try:
            for name, (fmu, sources) in components.items():
                instance = FmuInstance(str(fmu), name=unique_name(name))
                instances[name] = instance
                # The set named `case`, else the first binding (as libcosim and Ecos do).
                sets = [(_set_name(source), source) for source in sources]
                chosen = [src for set_name, src in sets if set_name == case] if case is not None else [sets[0][1]]
                if not chosen:
                    raise ValueError(f"{name} has no parameter set named {case!r}")
                for source in chosen:
                    # As SSP allows and libcosim does: a name the component lacks is skipped.
                    instance.set({k: v for k, v in parameters(source).items() if k in instance.vr})
                instance.set({k: v for k, v in (overrides or {}).items() if k in instance.vr})
            schemes = {"jacobi": _jacobi, "extrapolating": _extrapolating}
            if scheme not in schemes:
                raise ValueError(f"unknown scheme {scheme!r} (jacobi or extrapolating)")
            return schemes[scheme](instances, links, step, t_end, signals)
        finally:
            for instance in instances.values():
                instance.close()


def _drive(instances, step, t_end, signals, close, before_step=lambda: None, sample_last=False):
    """Initialises the FMUs (closing the links in Initialization Mode and after it), then steps
    them together; `close` moves the outputs to the inputs after every step, and the record is
    read before it (libcosim's order) or after (`sample_last`)."""
    for f in instances.values():
        f.slave.setupExperiment(startTime=0.0)
        f.slave.enterInitializationMode()
        f.time = f.start = 0.0
    close()
    for f in instances.values():
        f.slave.exitInitializationMode()
    close()
    steps = int(round(t_end / step))
    record = {f"{c}.{v}": np.empty(steps + 1) for c, v in signals}
    record["time"] = np.arange(steps + 1) * step

    by_component = {}
    for c, v in signals:
        by_component.setdefault(c, []).append(v)

    def sample(i):
        # One fmi2GetReal per component (an FMU may compute its outputs per call).
        for c, names in by_component.items():
            values = instances[c].slave.getReal([instances[c].vr[v] for v in names])
            for v, value in zip(names, values, strict=True):
                record[f"{c}.{v}"][i] = value

    sample(0)
    for i in range(steps):
        t = i * step
        h = (i + 1) * step - t
        before_step()
        for f in instances.values():
            f.slave.doStep(t, h)
        if sample_last:
            close()
            sample(i + 1)
        else:
            sample(i + 1)
            close()
    return record


def _group(links, key):
    """{component: [indices of links]} in the order the components first appear."""
    groups = {}
    for i, link in enumerate(links):
        groups.setdefault(link[key], []).append(i)
    return groups


def _get(instances, links, rates=False):
    """The start connectors' values (or first derivatives) of `links`, in their order, with
    one call per component."""
    values = [0.0] * len(links)
    for start, indices in _group(links, 0).items():
        f = instances[start]
        refs = [f.vr[links[i][1]] for i in indices]
        got = f.slave.getRealOutputDerivatives(refs, [1] * len(refs)) if rates else f.slave.getReal(refs)
        for i, value in zip(indices, got, strict=True):
            values[i] = value
    return values


def _set(instances, links, values, rates=False):
    """Sets the end connectors of `links` to `values` (or their first derivatives), one call
    per component."""
    for end, indices in _group(links, 2).items():
        f = instances[end]
        refs = [f.vr[links[i][3]] for i in indices]
        vals = [float(values[i]) for i in indices]
        if rates:
            f.slave.setRealInputDerivatives(refs, [1] * len(refs), vals)
        else:
            f.slave.setReal(refs, vals)


def _jacobi(instances, links, step, t_end, signals):
    def transfer():
        # Every output read before any input moves: all links at once.
        _set(instances, links, _get(instances, links))

    return _drive(instances, step, t_end, signals, transfer)


def _fixed_point(affine, x0):
    """x = G(x) for an affine G (A x + c), from len(x) + 1 evaluations; leaves G evaluated at x."""
    g0 = affine(x0)
    a = np.column_stack([affine(x0 + e) - g0 for e in np.eye(len(x0))])
    x = x0 + np.linalg.solve(np.eye(len(x0)) - a, g0 - x0)
    affine(x)
    return x


def _extrapolating(instances, links, step, t_end, signals):
    # The tear variables: the car's strut-force inputs. At a fixed time every output is affine
    # in the inputs, so the loop car -> struts -> car is an affine map of them, and so is the
    # loop of their first derivatives.
    tear = [link for link in links if link[2] == CAR]
    forward = [link for link in links if link[2] != CAR]
    # R_load is Discrete (held over the step, no rate): the rate loop is car <-> struts only.
    controllers = set(CONTROLLERS.values())
    forward_rates = [link for link in forward if link[0] not in controllers and link[2] not in controllers]

    # Forward links by their start component, in order (the car's, then the controllers',
    # which read inputs the car's links have just set).
    def stages(subset):
        return [[subset[i] for i in indices] for indices in _group(subset, 0).values()]

    forward_stages, rate_stages = stages(forward), stages(forward_rates)

    def values_loop(force):
        _set(instances, tear, force)
        for stage in forward_stages:
            _set(instances, stage, _get(instances, stage))
        return np.array(_get(instances, tear))

    def rates_loop(force_rate):
        _set(instances, tear, force_rate, rates=True)
        for stage in rate_stages:
            _set(instances, stage, _get(instances, stage, rates=True), rates=True)
        return np.array(_get(instances, tear, rates=True))

    state = {"force": np.zeros(len(tear)), "rate": np.zeros(len(tear))}

    def close():
        state["force"] = _fixed_point(values_loop, state["force"])

    def rates():
        state["rate"] = _fixed_point(rates_loop, state["rate"])

    return _drive(instances, step, t_end, signals, close, before_step=rates, sample_last=True)


def run_libcosim(step, t_end, case=DEFAULT_CASE, ssp=SSP, signals=SIGNALS):
    """Runs the archive in libcosim's SSP loader (the fixed-step algorithm at `step`) with
    the parameter set `case`; the same record as run_fmpy. libcosim applies each component's
    first binding of the .ssd it loads, so this loads, from the extracted archive, the .ssd
    whose components bind `case` first (SystemStructure.ssd for the default case, else the
    case's variant)."""
    with tempfile.TemporaryDirectory() as tmp:
        return _libcosim(_description_of(ssp, case, tmp), step, t_end, signals)


def libcosim_values(case, variables, ssp=SSP):
    """The values libcosim holds for `variables` ([(component, name)], Real or Integer)
    after its initialization and one step with the parameter set `case` (the variant as in
    run_libcosim): {(component, name): value}."""
    with tempfile.TemporaryDirectory() as tmp:
        execution, observer, refs = _libcosim_execution(_description_of(ssp, case, tmp), 1e-3)
        execution.step(1)
        values = {}
        for (c, v), (index, ref, kind) in ((key, refs[key]) for key in variables):
            read = observer.last_integer_values if kind == "integer" else observer.last_real_values
            (values[(c, v)],) = read(index, [ref])
        return values


def _description_of(ssp, case, directory):
    """Extracts the archive into `directory`; the path of its .ssd that binds `case` first."""
    with zipfile.ZipFile(ssp) as archive:
        archive.extractall(directory)
    firsts = {}
    for description in sorted(Path(directory).glob("*.ssd")):
        components, _ = read_description(description)
        firsts[description] = {_set_name(sources[0]) for _, sources in components.values() if sources}
    chosen = [d for d, names in firsts.items() if names == {case}]
    if not chosen:
        bound = sorted(n for names in firsts.values() for n in names)
        raise ValueError(f"{ssp} has no system description binding {case!r} first (only {bound})")
    return str(chosen[0])


def _libcosim_execution(description, step):
    """A libcosim execution of an .ssd at `step`, its last-value observer, and
    {(component, variable): (slave index, reference, "real" or "integer")}."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    # libcosim's durations are integer nanoseconds.
    execution = CosimExecution.from_ssp_file(description, step_size=int(round(step * 1e9)))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    refs = {}
    for name, index in ((info.name.decode(), info.index) for info in execution.slave_infos()):
        for v in execution.slave_variables(index):
            kind = "integer" if v.type == CosimVariableType.INTEGER.value else "real"
            refs[(name, v.name.decode())] = (index, v.reference, kind)
    return execution, observer, refs


def _libcosim(description, step, t_end, signals):
    execution, observer, variables = _libcosim_execution(description, step)
    index = {key: i for key, (i, _, _) in variables.items()}
    refs = {key: ref for key, (_, ref, _) in variables.items()}
    index = {c: index[(c, v)] for c, v in signals}
    steps = int(round(t_end / step))
    record = {f"{c}.{v}": np.empty(steps + 1) for c, v in signals}
    record["time"] = np.arange(steps + 1) * step
    for i in range(steps + 1):
        if i > 0:
            execution.step(1)
        for c, v in signals:
            (record[f"{c}.{v}"][i],) = observer.last_real_values(index[c], [refs[(c, v)]])
    return record


def run_ecos(step, t_end, case=DEFAULT_CASE, ssp=SSP, signals=SIGNALS):
    """Runs the archive in Ecos (ecospy, its SSP loader, fixed step `step`) with the
    parameter set `case`; the same record as run_fmpy."""
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.lib import EcosLib

    # Ecos warns for each name of a case's set that a component lacks (by design, above).
    EcosLib.set_log_level("err")
    steps = int(round(t_end / step))
    record = {f"{c}.{v}": np.empty(steps + 1) for c, v in signals}
    record["time"] = np.arange(steps + 1) * step
    with EcosSimulation(step_size=step, ssp_path=str(ssp)) as sim:
        if not sim.init(parameter_set=case):
            raise RuntimeError(f"Ecos did not initialise {ssp} with {case!r}: {EcosLib.get_last_error()}")
        for i in range(steps + 1):
            if i > 0:
                sim.step(1)
            for c, v in signals:
                record[f"{c}.{v}"][i] = sim.get_real(f"{c}::{v}")
        sim.terminate()
    return record


MASTERS = {
    "fmpy (Jacobi)": run_fmpy,
    "libcosim": run_libcosim,
    "ecos": run_ecos,
    "fmpy (extrapolating)": lambda step, t_end, case: run_fmpy(step, t_end, case=case, scheme="extrapolating"),
}
TABLE_STEPS = (1e-4, 1e-3, 1e-2)


def coupling_errors(run, exact):
    """max |q - q_ref| / max |q_ref| over the common points, for the car's strokes (all
    four corners together), heave, pitch and roll."""
    every = int(round((run["time"][1] - run["time"][0]) / (exact["time"][1] - exact["time"][0])))
    n = len(run["time"])

    def error(names, refs):
        ref = [exact[r][::every][:n] for r in refs]
        scale = max(np.max(np.abs(r)) for r in ref)
        return max(np.max(np.abs(run[name] - r)) for name, r in zip(names, ref, strict=True)) / scale

    errors = {"stroke": error([f"{CAR}.stroke_{c}" for c in CORNERS], [f"stroke_{c}" for c in CORNERS])}
    for q in ("heave", "pitch", "roll"):
        errors[q] = error([f"{CAR}.{q}"], [q])
    return errors


def error_table(t_end=1.0, case=DEFAULT_CASE, steps=TABLE_STEPS, masters=MASTERS):
    """The coupling error of each master at each step against the exact monolithic car
    (examples/full_car_reference.rs), as Markdown."""
    from . import vehicle

    exact = vehicle.reference(t_end, min(steps), **REFERENCE_ARGS[case])
    lines = [
        f"Coupling error against the monolithic full car, case `{case}`, 0-{t_end:g} s "
        "(max |error| / max |reference|; stroke: the four corners together)",
        "",
        "| master | step | stroke | heave | pitch | roll |",
        "|---|---|---|---|---|---|",
    ]
    for name, master in masters.items():
        for step in steps:
            run = master(step, t_end, case=case)
            e = coupling_errors(run, exact)
            lines.append(
                f"| {name} | {step * 1e3:g} ms | {e['stroke']:.3e} | {e['heave']:.3e} | {e['pitch']:.3e} | {e['roll']:.3e} |"
            )
    return "\n".join(lines) + "\n"


def main():
    """`python -m ehsa_fmu.ssp`: writes the archive and target/cosim/error_table.md."""
    print(paths.relative(write()))
    table = error_table()
    out = SSP.parent / "error_table.md"
    out.write_text(table)
    print(table)
    print(paths.relative(out))


if __name__ == "__main__":
    main()
