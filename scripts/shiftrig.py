"""The shift-test rig through its SSP (target/fmu/ShiftRig.ssp: ShiftRobot.fmu as `robot`,
RigController.fmu as `controller`; target/fmu/3.0/ShiftRig.ssp holds the FMI 3.0 pair) in a
system tool: libcosim (`CosimExecution.from_ssp_file`), Ecos (ecospy, either SSP) or fmpy (its
SSP reader and FMU functions). Every component's parameter set is named `rig`. Prints the test
report, one row per shift, and writes the shift-force diagram and the lever angle over the
sequence.

Usage: python scripts/shiftrig.py [--ssp target/fmu/ShiftRig.ssp] [--tool libcosim|ecos|fmpy]
                                  [--step 0.001] [--no-limit-block] [--out out]
                                  [--fmi3 target/fmu/3.0] [--shifter FILE]
                                  [--slider-speed MM_S] [--overtravel DEG] [--release-torque NM]
                                  [--slider-accel MM_S2] [--rest-speed DEG_S] [--hold-time S]
                                  [--dwell S] [--timeout S]
                                  [--report DIR [--spec FILE]]

With --report DIR it also runs the force-travel characteristic through the SSP beside --ssp,
ShiftCharacteristic.ssp (the controller's sweep from P's notch to S's), in the same tool, and
writes what both recorded (DIR/rig.json, with the robot's and the controller's parameters as the
run had them and the communication step, DIR/rig.csv, DIR/characteristic.csv) and the test
report DIR/report.html from them (`shift-robot report DIR`, with --spec judged there). As the
command line's, the exit status is 3 when the verdict FAILS the spec, with everything written.

With --shifter FILE (a shifter file, as the CLI's --shifter) the robot gets the file's parameters
and plate, starts in the notch of P on that plate, and the controller gets its crests (from
`shift-robot --json --shifter FILE plate`), as start values over the SSP's parameter set.

--slider-speed, --overtravel, --release-torque, --slider-accel, --rest-speed, --hold-time, --dwell
and --timeout set the controller's push, release, rest judgement and timing as the command line's
`rig` options of those names do (mm/s, deg, N m, mm/s2, deg/s, s), as start values over the SSP's
parameter set.

With --fmi3 DIR the FMI 3.0 FMUs of DIR take the places of the SSP's FMI 2.0 ones, coupled as the
SSD connects them and parameterized by its parameter set, through fmpy's FMI 3.0 functions (the
SSP readers of libcosim 0.0.6 and fmpy 0.3.32 load FMI 1.0 and 2.0 FMUs only; Ecos loads
target/fmu/3.0/ShiftRig.ssp itself), each with the files the SSP's FMU carries in its resources
beyond the built one's (the plate of an SSP that fmu-build wrote for a shifter).
"""

import argparse
import json
import math
import io
import pathlib
import sys
import tomllib
import zipfile

import checks
import shift_robot_cli

DEG = math.pi / 180
GEARS = ["P", "R", "N", "D", "S"]
# RigController's stages (docs/fmi.md): the sequence done, and stopped by a fault
DONE, FAULT = 3, 4
NS = 1_000_000_000
# the longest the sequence runs (s), and the most communication points it records (each a row
# held in memory until it ends, as the command line's `rig`)
T_MAX = 30.0
MAX_STEPS = 1e7
FIELDS = ["from", "to", "released_at", "peak_effort", "displacement", "rest_angle",
          "gear_reached", "gear_skip", "settle_time"]
SERIES = {"robot": ["phi1", "robot_torque"], "controller": ["stage", "locked", "shift", "effort"]}


def shifts_from(get):
    """The completed shifts, from a function giving a controller output by name."""
    out = []
    for k in range(1, 5):
        s = {f: get(f"shift{k}_{f}") for f in FIELDS}
        if s["gear_reached"] < 0:
            break
        out.append(s)
    return out


def record(get, advance, step, t_max, from_start=True):
    """Step a system with `advance(t)` (one communication step from t) until the controller is
    done or `t_max`, recording SERIES at every communication point through `get(component,
    name)`; the shifts, the series, the last stage, the shifts the sequence holds (the
    controller's `shifts_planned`) and the end time. Without `from_start` the
    first point recorded is the first step's end (an engine that shows no values before it)."""
    series = {n: [] for n in ["time"] + SERIES["robot"] + SERIES["controller"]}
    t, k = 0.0, 0
    if not from_start:
        advance(t)
        t, k = step, 1
    while True:
        series["time"].append(t)
        for comp, names in SERIES.items():
            for n in names:
                series[n].append(get(comp, n))
        if get("controller", "done") or t >= t_max:
            break
        advance(t)
        k += 1
        t = k * step
    return dict(shifts=shifts_from(lambda n: get("controller", n)), series=series,
                stage=get("controller", "stage"), planned=get("controller", "shifts_planned"), t_end=t)


def run_libcosim(ssp, step=1e-3, overrides=(), t_max=T_MAX):
    """Run the SSP as shipped in libcosim; `overrides` are (component, name, value) start values."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * NS)))
    idx = {n: ex.slave_index_from_instance_name(n) for n in ("robot", "controller")}
    var = {n: {v.name.decode(): (v.reference, v.type) for v in ex.slave_variables(i)} for n, i in idx.items()}
    for comp, name, value in overrides:
        ref, _ = var[comp][name]
        setter = {bool: ex.boolean_initial_value, int: ex.integer_initial_value,
                  str: ex.string_initial_value}.get(type(value), ex.real_initial_value)
        setter(idx[comp], ref, value)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)

    def get(comp, name):
        ref, ty = var[comp][name]
        read = {0: obs.last_real_values, 1: obs.last_integer_values, 3: obs.last_boolean_values}[int(ty)]
        return read(idx[comp], [ref])[0]

    def advance(_t):
        assert ex.step(), "libcosim step failed"

    # libcosim initializes the system in its first step: its observer has no values before it
    return record(get, advance, step, t_max, from_start=False)


PARAMETER_SET = "rig"
ROOT = pathlib.Path(__file__).resolve().parent.parent


def shifter_overrides(path, cli=shift_robot_cli.CLI):
    """(component, name, value) start values for the shifter file `path`: the robot's
    parameters and plate, its start in P's notch, and the controller's crests of that plate."""
    path = pathlib.Path(path)
    # the tool reads the file first: a missing or malformed one is refused in its words, with the line
    plate = json.loads(shift_robot_cli.run(["--json", "--shifter", path, "plate"], cli))
    values = tomllib.loads(path.read_text())
    out = []
    for key, value in values.items():
        if key == "profile":
            out.append(("robot", "detent_profile", str((path.parent / value).resolve())))
        else:
            out.append(("robot", key, float(value)))
    if plate["controller"] is None:
        raise ValueError(f"{path}: the rig needs a plate with the five gears P, R, N, D, S")
    out += [("controller", name, value) for name, value in plate["controller"].items()]
    notch = {g["name"]: g["notch_rad"] for g in plate["gears"]}
    out.append(("robot", "phi0", notch["P"]))
    # ShiftCharacteristic.ssp's sweep ends in S's notch of this plate (unused by ShiftRig.ssp)
    out.append(("controller", "characteristic_end", notch["S"]))
    return out


def run_ecos(ssp, step=1e-3, overrides=(), t_max=T_MAX):
    """Run the SSP as shipped in Ecos (ecospy), with the parameter set every component shares.
    Ecos applies that set at initialization over any value set before, and the FMUs' parameters
    are fixed after it: other values need an SSP of their own (fmu-build), so `overrides` are
    refused."""
    from ecospy import EcosSimulation

    if overrides:
        raise ValueError("Ecos runs the SSP's parameter set as shipped: overrides "
                         f"{list(overrides)} cannot apply (write an SSP for them with fmu-build)")
    with EcosSimulation(step_size=step, ssp_path=str(ssp)) as sim:
        assert sim.init(0, PARAMETER_SET), "Ecos could not initialize the system"
        ints = {"stage", "shift", "shifts_planned"} | {f"shift{k}_{f}" for k in range(1, 5) for f in ("from", "to", "gear_reached")}
        bools = {"locked", "done"} | {f"shift{k}_gear_skip" for k in range(1, 5)}

        def get(comp, name):
            read = sim.get_integer if name in ints else sim.get_bool if name in bools else sim.get_real
            return read(f"{comp}::{name}")

        result = record(get, lambda _t: sim.step(1), step, t_max)
        sim.terminate()
    return result


def parameter_values(components, overrides):
    """{(component, parameter): value} from the SSD's inline parameter sets, then `overrides`."""
    values = {}
    for c in components.values():
        for binding in c.parameterBindings:
            for ps in binding.parameterValues:
                for p in ps.parameters:
                    values[(c.name, p.name)] = p.value
    for comp, name, value in overrides:
        values[(comp, name)] = value
    return values


def run_fmpy(ssp, step=1e-3, overrides=(), t_max=T_MAX):
    """Run the SSP with fmpy's SSP functions: the SSD's parameter bindings are applied and the
    connections exchanged once before the first step (fmpy's simulate_ssp does neither: it starts
    every connection at 0, which would hand the robot x = 0 and locked = false)."""
    from fmpy import extract
    from fmpy.ssp.simulation import add_path, do_step, free_fmu, get_value, instantiate_fmu
    from fmpy.ssp.ssd import find_components, get_connections, read_ssd

    ssd = read_ssd(str(ssp))
    add_path(ssd.system)
    components = {c.name: c for c in find_components(ssd.system)}
    unzipdir = extract(str(ssp))
    values = parameter_values(components, overrides)
    for c in components.values():
        instantiate_fmu(c, unzipdir, 0.0, None)
    # the FMUs are instantiated and initialized with their defaults; apply the parameter sets
    # through a reset so that they take effect at initialization
    for c in components.values():
        fmu = c.fmu
        fmu.reset()
        fmu.setupExperiment(startTime=0.0)
        set_start_values(fmu, c.variables, {n: v for (comp, n), v in values.items() if comp == c.name})
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    connections = get_connections(ssd.system)
    for a, b in connections:
        b.value = get_value(a.parent, a.name)

    def advance(t):
        for c in components.values():
            do_step(c, t, step)
        for a, b in connections:
            b.value = a.value

    result = record(lambda comp, n: get_value(components[comp], n), advance, step, t_max)
    for c in components.values():
        free_fmu(c)
    return result


def carried_resources(ssp, source):
    """The files under `resources/` of the FMU at `source` in the SSP (`resources/ShiftRobot.fmu`):
    {name under resources/: bytes}. An SSP fmu-build wrote for a shifter carries its plate there."""
    with zipfile.ZipFile(ssp) as z, zipfile.ZipFile(io.BytesIO(z.read(source))) as fmu:
        return {n.removeprefix("resources/"): fmu.read(n) for n in fmu.namelist()
                if n.startswith("resources/") and not n.endswith("/")}


def run_fmpy3(ssp, fmu_dir, step=1e-3, overrides=(), t_max=T_MAX):
    """The SSD's system with the FMI 3.0 FMUs of `fmu_dir` in place of its FMI 2.0 ones: the
    same parameter set and connections, and the files the SSP's FMUs carry in their resources that
    the FMI 3.0 ones lack, stepped together as run_fmpy does."""
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave
    from fmpy.ssp.ssd import find_components, get_connections, read_ssd

    ssd = read_ssd(str(ssp))
    components = {c.name: c for c in find_components(ssd.system)}
    values = parameter_values(components, overrides)
    fmus, variables = {}, {}
    for c in components.values():
        path = str(pathlib.Path(fmu_dir) / pathlib.Path(c.source).name)
        md = read_model_description(path)
        assert md.fmiVersion == "3.0", path
        unzipped = pathlib.Path(extract(path))
        for name, data in carried_resources(ssp, c.source).items():
            carried = unzipped / "resources" / name
            if not carried.exists():
                carried.parent.mkdir(parents=True, exist_ok=True)
                carried.write_bytes(data)
        fmu = FMU3Slave(guid=md.guid, unzipDirectory=str(unzipped), modelIdentifier=md.coSimulation.modelIdentifier,
                        instanceName=c.name)
        fmu.instantiate()
        fmus[c.name], variables[c.name] = fmu, {v.name: v for v in md.modelVariables}

    def access(comp, name):
        v = variables[comp][name]
        fmu = fmus[comp]
        return {"Float64": (fmu.getFloat64, fmu.setFloat64), "Int32": (fmu.getInt32, fmu.setInt32),
                "Boolean": (fmu.getBoolean, fmu.setBoolean), "String": (fmu.getString, fmu.setString)}[v.type], v

    def get(comp, name):
        (getter, _), v = access(comp, name)
        return getter([v.valueReference])[0]

    def put(comp, name, value):
        (_, setter), v = access(comp, name)
        cast = {"Float64": float, "Int32": int, "String": str,
                "Boolean": lambda x: x is True or str(x).lower() == "true"}[v.type]
        setter([v.valueReference], [cast(value)])

    for (comp, name), value in values.items():
        put(comp, name, value)
    for fmu in fmus.values():
        fmu.enterInitializationMode(startTime=0.0)
        fmu.exitInitializationMode()
    links = [((a.parent.name, a.name), (b.parent.name, b.name)) for a, b in get_connections(ssd.system)]

    # as run_fmpy's connectors do: every output is read after the step, and the inputs are set
    # just before the next one (the robot's outputs feed through its rod position)
    def outputs():
        return [get(ca, na) for (ca, na), _ in links]

    def set_inputs(values):
        for (_, (cb, nb)), value in zip(links, values):
            put(cb, nb, value)

    pending = [outputs()]

    def advance(t):
        set_inputs(pending[0])
        for fmu in fmus.values():
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        pending[0] = outputs()

    result = record(get, advance, step, t_max)
    for fmu in fmus.values():
        fmu.terminate()
        fmu.freeInstance()
    return result


def outcome(s):
    """SKIP past the target gear, BACK before it (fell back or stayed), - in it: as the rig prints."""
    return "SKIP" if s["gear_skip"] else "BACK" if s["gear_reached"] < s["to"] else "-"


def report(result):
    lines = ["shift  released at (deg)  peak effort (N m)  displacement (deg)  rest (deg)  gear  skip  settle (s)"]
    for s in result["shifts"]:
        lines.append("{}->{}  {:>17.4f}  {:>17.3f}  {:>18.4f}  {:>10.4f}  {:>4}  {:<4}  {:>10.4f}".format(
            GEARS[s["from"]], GEARS[s["to"]], s["released_at"] / DEG, s["peak_effort"], s["displacement"] / DEG,
            s["rest_angle"] / DEG, GEARS[s["gear_reached"]], outcome(s), s["settle_time"]))
    return "\n".join(lines)


def summary(result):
    """How the sequence ended, in the sentence `shift-robot rig` says it with: a sequence done
    with fewer shifts than the controller's `shift_order` holds ended early."""
    shifts = result["shifts"]
    if result["stage"] == DONE and len(shifts) < result["planned"]:
        how = "fall-back" if shifts and outcome(shifts[-1]) == "BACK" else "gear-skip"
        return (f"The sequence ended after shift {len(shifts)} ({how}): the next shift would start from a gear "
                "the lever is not in.")
    if result["stage"] == DONE:
        return f"All {len(shifts)} shifts done."
    if result["stage"] == FAULT:
        return f"The sequence stopped with a fault after {len(shifts)} shifts."
    return f"The sequence did not end within {result['t_end']:g} s."


def parameter_sets(ssp):
    """(the SSD's root, {component: (set name, {parameter: (type, value text)})}) of an SSP's
    inline parameter sets."""
    import xml.etree.ElementTree as ET

    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    sets = {}
    for c in root.iter(f"{{{ns['ssd']}}}Component"):
        for ps in c.iter(f"{{{ns['ssv']}}}ParameterSet"):
            values = {}
            for p in ps.iter(f"{{{ns['ssv']}}}Parameter"):
                (v,) = list(p)
                values[p.get("name")] = (v.tag.split("}")[1], v.get("value"))
            sets[c.get("name")] = (ps.get("name"), values)
    return root, sets


def component_parameters(ssp, component, overrides=()):
    """The parameter values of `component` ("robot", "controller") a run of `ssp` has where they
    differ from the FMU's start values: its parameter set, then the component's `overrides`
    (what rig.json records for the report)."""
    def value(tag, text):
        if tag == "Boolean":
            return text == "true"
        if tag == "String":
            return text
        return int(text) if tag.startswith("Int") else float(text)

    values = {name: value(tag, text)
              for name, (tag, text) in parameter_sets(ssp)[1].get(component, ("", {}))[1].items()}
    values.update({name: v for comp, name, v in overrides if comp == component})
    return values


def robot_parameters(ssp, overrides=()):
    """The robot's parameter values a run of `ssp` has where they differ from the FMU's start
    values."""
    return component_parameters(ssp, "robot", overrides)


def write_recording(result, sweep, out, ssp=None, overrides=(), step=None):
    """What `shift-robot report DIR` reads: the rig's shifts (rig.json, as `shift-robot --json
    rig` names them, with the robot's and the controller's parameter values a run of `ssp` with
    `overrides` had where they differ from the FMUs' start values, and the communication `step`),
    its series (rig.csv) and the characteristic's sweep (characteristic.csv). The robot's plate,
    where it is not the FMU's own (one the SSP's robot carries in its FMU, or a start value's
    file), is copied beside them (`plate/NAME`), and rig.json names it there: the recording
    holds what its report reads, wherever it is moved."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows = [dict(from_=GEARS[s["from"]], to=GEARS[s["to"]], released_at_deg=s["released_at"] / DEG,
                 release_time_s=None, peak_effort_nm=s["peak_effort"],
                 shift_displacement_deg=s["displacement"] / DEG, rest_angle_deg=s["rest_angle"] / DEG,
                 gear_reached=GEARS[s["gear_reached"]], gear_skip=bool(s["gear_skip"]),
                 fall_back=s["gear_reached"] < s["to"], settle_time_s=s["settle_time"])
            for s in result["shifts"]]
    for r in rows:
        r["from"] = r.pop("from_")
    recorded = dict(shifts=rows, summary=summary(result))
    if ssp is not None:
        robot = recorded["robot_parameters"] = component_parameters(ssp, "robot", overrides)
        plate = robot.get("detent_profile")
        if plate is not None:
            if pathlib.Path(plate).is_absolute():  # a start value: the file on this machine
                data, robot["detent_profile"] = pathlib.Path(plate).read_bytes(), f"plate/{pathlib.Path(plate).name}"
            else:  # the SSP's parameter set: the plate its robot's FMU carries
                (source,) = [c.get("source") for c in parameter_sets(ssp)[0].iter()
                             if c.tag.endswith("}Component") and c.get("name") == "robot"]
                data = carried_resources(ssp, source)[plate]
            (out / robot["detent_profile"]).parent.mkdir(parents=True, exist_ok=True)
            (out / robot["detent_profile"]).write_bytes(data)
        recorded["controller_parameters"] = component_parameters(ssp, "controller", overrides)
    if step is not None:
        recorded["communication_step_s"] = step
    (out / "rig.json").write_text(json.dumps(recorded, indent=1))

    def csv(path, series, names):
        lines = [",".join(names)]
        for row in zip(*(series[n] for n in names)):
            lines.append(",".join(repr(float(v)) for v in row))
        path.write_text("\n".join(lines) + "\n")

    csv(out / "rig.csv", result["series"], ["time", "phi1", "robot_torque", "locked", "stage", "shift"])
    csv(out / "characteristic.csv", sweep["series"], ["time", "phi1", "effort", "stage"])


def figures(result, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    s = result["series"]
    fig, ax = plt.subplots(figsize=(9, 5))
    for k in sorted(set(s["shift"])):
        pts = [(q / DEG, -tau) for q, tau, st, lk, sh in
               zip(s["phi1"], s["robot_torque"], s["stage"], s["locked"], s["shift"])
               if sh == k and st == 1 and not lk]
        if pts:
            ax.plot(*zip(*pts), label=f"{GEARS[k - 1]}->{GEARS[k]}")
    ax.invert_xaxis()
    ax.set_xlabel("lever angle (deg)")
    ax.set_ylabel("shift effort -robot_torque (N m)")
    ax.set_title("Shift-force diagram of the rig's pushes")
    ax.grid(True)
    ax.legend()
    files = [out / "rig_effort_vs_lever_angle.png"]
    fig.savefig(files[0], dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(11, 4.5))
    ax.plot(s["time"], [q / DEG for q in s["phi1"]])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("lever angle (deg)")
    ax.set_title("Lever angle over the test sequence")
    ax.grid(True)
    files.append(out / "rig_lever_angle.png")
    fig.savefig(files[1], dpi=110)
    plt.close(fig)
    return files


# the controller's options, as the native rig's of those names: each the controller's parameter
# of its name, in SI from the option's unit; (factor to SI, metavar, whether 0 is allowed, help).
# The values RigController refuses are refused here, before the run: libcosim ends the whole
# process when an FMU refuses a value
CONTROLLER_OPTIONS = {
    "slider_speed": (1e-3, "MM_S", False, "X slider speed limit (mm/s)"),
    "overtravel": (DEG, "DEG", False, "each push ends this far past its crest (deg) if the release rule has not fired"),
    "release_torque": (1.0, "NM", True, "release when robot_torque rises above this (N m)"),
    "slider_accel": (1e-3, "MM_S2", False, "X slider acceleration limit (mm/s2)"),
    "rest_speed": (DEG, "DEG_S", False, "the lever is at rest when its measured speed stays below this (deg/s) for --hold-time"),
    "hold_time": (1.0, "S", False, "how long the lever's speed stays below --rest-speed for rest (s)"),
    "dwell": (1.0, "S", True, "pause with the actuators locked before each push (s)"),
    "timeout": (1.0, "S", False, "longest time a phase may take (s) before the sequence stops with a fault"),
}


def refusal(ssp, overrides):
    """What a component of the SSP says when it refuses its start values (the SSP's parameter set,
    then `overrides`), as "component: message", or None: each FMU initialized alone through fmpy,
    before the run, because libcosim ends the whole process when an FMU refuses to initialize. The
    FMU's own check, so its rules (the relations between the controller's crests and overtravel,
    say) are written once."""
    import tempfile
    from ctypes import byref

    import fmpy
    from fmpy import extract, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import (FMU2Slave, addLoggerProxy, fmi2CallbackAllocateMemoryTYPE,
                           fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
    from fmpy.ssp.ssd import find_components, read_ssd

    components = {c.name: c for c in find_components(read_ssd(str(ssp)).system)}
    values = parameter_values(components, overrides)
    with tempfile.TemporaryDirectory() as tmp:
        unzipped = pathlib.Path(extract(str(ssp), unzipdir=tmp))
        for c in components.values():
            path = str(unzipped / c.source)
            md = read_model_description(path)
            variables = {v.name: v for v in md.modelVariables}
            said = []

            def logger(env, name, status, category, message):
                if status >= 3:  # error or fatal
                    said.append(message.decode(errors="replace"))

            callbacks = fmi2CallbackFunctions()
            callbacks.logger = fmi2CallbackLoggerTYPE(logger)
            callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
            callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)
            addLoggerProxy(byref(callbacks))
            fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path, unzipdir=f"{tmp}/{c.name}"),
                            modelIdentifier=md.coSimulation.modelIdentifier, instanceName=c.name)
            fmu.instantiate(callbacks=callbacks)
            try:
                fmu.setupExperiment(startTime=0.0)
                set_start_values(fmu, variables, {n: v for (comp, n), v in values.items() if comp == c.name})
                fmu.enterInitializationMode()
                fmu.exitInitializationMode()
            except FMICallException:
                # the message without the FMI function's name that the FMU puts before it
                text = said[-1] if said else "it refused to initialize"
                return f"{c.name}: {text.split(': ', 1)[1] if text.startswith('fmi2') else text}"
            finally:
                fmu.freeInstance()
                restore_fmpy_logger()
    return None


def restore_fmpy_logger():
    """Point fmpy's variadic-logger proxy back at fmpy's printer. The proxy keeps a bare pointer to
    the last Python logger it was given (the check's own, freed when the check returns), and
    fmpy's default callbacks (an FMU instantiated without its own) reach their printer only
    through it: left there, the next FMU message of any such instance would call freed memory.
    A printer set in fmpy's default callbacks is kept alive by them."""
    from ctypes import byref

    from fmpy.fmi2 import addLoggerProxy, defaultCallbacks, fmi2CallbackLoggerTYPE, printLogMessage

    defaultCallbacks.logger = fmi2CallbackLoggerTYPE(printLogMessage)
    addLoggerProxy(byref(defaultCallbacks))


def set_start_values(fmu, variables, values):
    """Set an FMI 2.0 instance's variables of `values` ({name: value}; a value as the SSD gives it,
    text or a number) by their types in `variables` ({name: fmpy variable})."""
    for name, value in values.items():
        v = variables[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [value is True or str(value).lower() == "true"])
        elif v.type == "Integer":
            fmu.setInteger([v.valueReference], [int(value)])
        else:
            fmu.setString([v.valueReference], [str(value)])


def controller_overrides(args):
    """(component, name, value) start values for the controller's options given."""
    return [("controller", name, getattr(args, name) * si) for name, (si, *_) in CONTROLLER_OPTIONS.items()
            if getattr(args, name, None) is not None]


def finite(text):
    """argparse type of a finite number."""
    value = float(text)
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text} is not a finite number")
    return value


def nonnegative(text):
    """argparse type of a finite number of 0 or more."""
    value = finite(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text} must be >= 0")
    return value


def positive(text):
    """argparse type of a finite number above 0."""
    value = finite(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{text} must be > 0")
    return value


def communication_step(text):
    """argparse type of --step: seconds, finite, and at least the engines' 1 ns resolution."""
    step = float(text)
    if not (math.isfinite(step) and step >= 1e-9):
        raise argparse.ArgumentTypeError(f"{text} s is not a communication step (a finite time of 1 ns or more)")
    return step


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ssp", default="target/fmu/ShiftRig.ssp")
    ap.add_argument("--tool", choices=["libcosim", "ecos", "fmpy"], help="the engine (default libcosim)")
    ap.add_argument("--step", type=communication_step, default=1e-3, help="communication step (s)")
    ap.add_argument("--no-limit-block", action="store_true", help="run without the SSP's limit block")
    ap.add_argument("--out", default="out")
    ap.add_argument("--fmi3", metavar="DIR", help="the FMI 3.0 FMUs of DIR in the SSP's places (fmpy)")
    ap.add_argument("--shifter", metavar="FILE", help="a shifter file for the robot and the controller's crests")
    for name, (_, metavar, zero, text) in CONTROLLER_OPTIONS.items():
        ap.add_argument("--" + name.replace("_", "-"), type=nonnegative if zero else positive, metavar=metavar,
                        help=text + ", as rig's")
    ap.add_argument("--report", metavar="DIR", help="also run ShiftCharacteristic.ssp and write DIR/report.html")
    ap.add_argument("--spec", metavar="FILE", help="with --report: judge the shifts and the characteristic (exit status 3 when some metric FAILS)")
    args = ap.parse_args()
    if T_MAX / args.step > MAX_STEPS:
        ap.error(f"--step {args.step:g} s over the sequence's {T_MAX:g} s is {T_MAX / args.step:.3e} "
                 f"communication points, more than {MAX_STEPS:.0e} (each is recorded): a larger --step")
    checks.refuse_unusable(ap, args, ssp=("SSP", "target/fmu/ShiftRig.ssp"), out="directory", report="directory")
    if args.report:
        # the characteristic's SSP, beside --ssp
        problem = checks.archive_problem(pathlib.Path(args.ssp).with_name("ShiftCharacteristic.ssp"), "SSP",
                                         "target/fmu/ShiftCharacteristic.ssp beside ShiftRig.ssp")
        if problem:
            ap.error(f"--report runs the characteristic's SSP beside --ssp: {problem}")
    if args.fmi3:
        missing = [n for n in ("ShiftRobot.fmu", "RigController.fmu") if not (pathlib.Path(args.fmi3) / n).is_file()]
        if missing:
            ap.error(f"--fmi3 {args.fmi3}: no {' or '.join(missing)} in it (target/fmu/3.0 holds the FMI 3.0 FMUs)")
        for n in ("ShiftRobot.fmu", "RigController.fmu"):
            problem = checks.archive_problem(pathlib.Path(args.fmi3) / n, "FMU", f"target/fmu/3.0/{n}")
            if problem:
                ap.error(f"--fmi3 {problem}")
    if args.spec and not args.report:
        ap.error("--spec judges the report: give --report DIR with it")
    if args.spec:
        # its limits are the report command's to check, after the runs; a file it cannot read,
        # or that is not TOML, is refused here, before them
        try:
            tomllib.loads(pathlib.Path(args.spec).read_text())
        except OSError as e:
            ap.error(f"--spec {args.spec}: {e.strerror}")
        except (UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
            ap.error(f"--spec {args.spec}: {e}")
    overrides = [("robot", "limit_block_enabled", False)] if args.no_limit_block else []
    if args.shifter:
        if args.tool == "ecos":
            ap.error("--shifter cannot apply in Ecos: it applies the SSP's parameter set as shipped "
                     "(write an SSP for the shifter: fmu-build --ssp-shifter FILE)")
        overrides += shifter_overrides(args.shifter)
    pushed = controller_overrides(args)
    if pushed and args.tool == "ecos":
        given = "/".join("--" + name.replace("_", "-") for _, name, _ in pushed)
        ap.error(f"{given} cannot apply in Ecos: it applies the SSP's parameter set as shipped")
    overrides += pushed
    if args.fmi3 and args.tool not in (None, "fmpy"):
        ap.error(f"--fmi3 runs the FMI 3.0 FMUs through fmpy, not {args.tool} (Ecos loads the FMI 3.0 SSP: "
                 "--tool ecos --ssp target/fmu/3.0/ShiftRig.ssp)")
    if args.tool == "ecos" and args.no_limit_block:
        ap.error("--no-limit-block cannot apply in Ecos: it applies the SSP's parameter set as shipped")
    # the systems to run with their start values: the rig, and with --report the characteristic,
    # which has no limit block (the rig's switch does not apply to it)
    char_ssp = pathlib.Path(args.ssp).with_name("ShiftCharacteristic.ssp")
    systems = [(args.ssp, overrides)] + ([(char_ssp, [o for o in overrides if o[1] != "limit_block_enabled"])]
                                         if args.report else [])
    # the SSP's own parameter set too: one fmu-build wrote, or one edited, may hold a value an
    # FMU refuses (a plate no longer there), and libcosim would abort the process on it
    if args.tool != "ecos":
        for ssp, values in systems:
            refused = refusal(ssp, values)
            if refused:
                ap.error(f"{ssp}: {refused}")
    args.tool = args.tool or "libcosim"
    if args.fmi3:
        args.tool = "fmpy with the FMI 3.0 FMUs of " + args.fmi3

        def run(ssp, step, overrides):
            return run_fmpy3(ssp, args.fmi3, step, overrides)
    else:
        run = {"libcosim": run_libcosim, "ecos": run_ecos, "fmpy": run_fmpy}[args.tool]
    result = run(args.ssp, args.step, overrides)
    print(f"Rig test sequence through {args.ssp} in {args.tool}, communication step {args.step * 1e3:g} ms, "
          + ("no limit block" if args.no_limit_block else "limit block as in the SSP's parameter set"))
    print(report(result))
    print(summary(result))
    for f in figures(result, args.out):
        print(f"wrote {f}")
    if args.report:
        char_ssp, char_overrides = systems[1]
        sweep = run(str(char_ssp), args.step, char_overrides)
        if sweep["stage"] != DONE:
            raise SystemExit(f"{char_ssp}: the controller's sweep did not end (stage {sweep['stage']})")
        # the report describes the robot and the controller as they ran: the SSP's parameter set
        # and our start values
        write_recording(result, sweep, args.report, args.ssp, overrides, args.step)
        cmd = ["--json", "report", args.report] + (["--spec", args.spec] if args.spec else [])
        made = json.loads(shift_robot_cli.run(cmd, judged=True))
        print(f"characteristic through {char_ssp}:")
        for t in made["transitions"]:
            print(f"  {t['from']}->{t['to']}  peak {t['peak_effort_Nm']:.3f} N m  snap ratio {t['snap_ratio']:.3f}")
        if made["verdict"] is not None:
            print(made["verdict"])
        print(f"wrote {made['report']}")
        if made["pass"] is False:
            sys.exit(shift_robot_cli.SPEC_FAILS)


if __name__ == "__main__":
    main()
