"""Run a shift-robot design study through ShiftRobot.fmu on a Dask cluster.

The study file is the native one (studies/*.toml). `shift-robot study FILE --plan` writes every
run's FMU parameter values (the same draws as the native runner: one sampling code for both);
each Dask worker unzips the FMU once (a worker plugin, FmuOnWorker), with the plates the plan
names in its resources (a worker may be a machine without the client's files), and each task runs a batch
of those rows through fmpy in Co-Simulation until the lever settles, each run from a reset of
its thread's instance; the results table has the native table's columns, and
`shift-robot study FILE --summarize` makes the same summary from it. This is the path for
systems that include the user's own FMUs: replace `run_batch` with the system's simulation.

Usage:
  python scripts/study_dask.py studies/limit_block.toml [--scheduler ADDRESS] [--out DIR]
      [--workers N] [--batch N] [--step H] [--json]
      [--shifter FILE] [--profile FILE] [--profile-noise SIGMA] [--min-detent-depth D] [--rel-tol R] [--abs-tol A]

Without --scheduler a LocalCluster with one single-threaded worker process per core (or
--workers N) runs it; --workers cannot apply to --scheduler's cluster.
"""

import argparse
from ctypes import byref
import contextlib
import csv
import math
import os
import pathlib
import shutil
import sys
import tempfile
import threading
import time
import tomllib

import checks
import shift_robot_cli

from dask.distributed import WorkerPlugin

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEG = 3.141592653589793 / 180
# the outcome columns in the native table's order, and the FMU outputs they come from
OUTCOMES = ["gear", "target_gear", "gear_skip", "fall_back", "limit_hits", "secondary_collision", "settled",
            "settle_time", "final_angle"]
# the name of the FMU's worker plugin (FmuOnWorker)
PLUGIN = "shiftrobot-fmu"
# the plan's columns that are not FMU variables: where a run sits in the study, and the grid axis
# that places the limit block by its lever angle (the plan has its joint angle too)
PLAN_COLUMNS = {"run", "grid_point", "sample", "limit_block_lever_angle_deg"}
# the FMU's String parameter that names a plate file, and where a worker puts the plates under
# the unzipped FMU's resources/
PLATE_PARAMETER = "detent_profile"
PLATE_DIR = "plate"
# the CLI's global options that the plan and the summary take (a measured plate, its noise, the
# gears' least depth, the tolerances): given here, they reach both, and the plan hands them to
# the FMU
CLI_OPTIONS = ["--shifter", "--profile", "--profile-noise", "--min-detent-depth", "--rel-tol", "--abs-tol"]


class FmuOnWorker(WorkerPlugin):
    """The FMU on each Dask worker, as a worker plugin (registered under PLUGIN).

    A task's function arrives pickled by value with its globals, so a cache in this module's
    globals would be a new one for every task: the plugin is what stays on the worker. Its setup
    unzips the FMU once per worker, in a directory of the worker's own (Dask removes it with the
    worker, or the next worker on the machine does if this one died); each thread that runs tasks
    gets its own instance (a worker of an existing cluster may run several tasks at once); the
    teardown, when the study unregisters the plugin or the worker closes, frees them.

    `plates` ({the client's path: the file's bytes}) are the plate files the plan's runs name:
    each goes into the unzipped FMU's resources, and a run that names the client's path reads
    that copy (`plate`), since the worker may not see the client's files."""

    def __init__(self, fmu_bytes, plates=None):
        self.fmu_bytes = fmu_bytes
        self.plate_files = dict(plates or {})

    def setup(self, worker):
        import fmpy
        self.directory = tempfile.mkdtemp(prefix="shiftrobot-", dir=worker.local_directory)
        path = os.path.join(self.directory, "ShiftRobot.fmu")
        with open(path, "wb") as f:
            f.write(self.fmu_bytes)
        self.md = fmpy.read_model_description(path)
        self.unzipped = fmpy.extract(path, os.path.join(self.directory, "unzipped"))
        self.plates = {}
        for k, (client_path, data) in enumerate(sorted(self.plate_files.items())):
            # one directory per file: two plates of one name from two directories stay apart
            name = f"{PLATE_DIR}/{k}/{pathlib.PurePath(client_path).name}"
            target = pathlib.Path(self.unzipped, "resources", name)
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
            self.plates[client_path] = name
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.instances = {}  # thread id -> (instance, its callbacks, kept alive with it)
        self.lock = threading.Lock()

    def plate(self, cell):
        """The FMU's `detent_profile` for a plan's cell: the worker's copy of the plate it names."""
        return self.plates.get(cell, cell)

    def instance(self):
        """This thread's FMU instance, instantiated on the thread's first task."""
        with self.lock:
            ident = threading.get_ident()
            if ident not in self.instances:
                self.instances[ident] = self._instantiate()
            return self.instances[ident][0]

    def _instantiate(self):
        import fmpy
        from fmpy.fmi2 import (FMU2Slave, addLoggerProxy, fmi2CallbackAllocateMemoryTYPE,
                               fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipped,
                          modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="study")

        # the FMU's messages go to stderr: stdout is the summary's (JSON with --json)
        def logger(env, name, status, category, message):
            print(f"[{name.decode()}] {message.decode(errors='replace')}", file=sys.stderr)

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)
        addLoggerProxy(byref(callbacks))
        slave.instantiate(callbacks=callbacks)
        return slave, callbacks

    def teardown(self, worker):
        from fmpy.fmi2 import addLoggerProxy, defaultCallbacks, fmi2CallbackLoggerTYPE, printLogMessage
        with self.lock:
            for slave, _ in self.instances.values():
                slave.freeInstance()  # and fmpy unloads the library
            self.instances.clear()
            # fmpy's logger proxy keeps a bare pointer to the last logger it was given, these
            # instances' (freed with them), and fmpy's default callbacks reach their printer only
            # through it: point it back at a printer that fmpy's default callbacks keep alive, so
            # that a later FMU on this worker does not call freed memory (as shiftrig's
            # restore_fmpy_logger, written here as the plugin has only fmpy on a worker)
            defaultCallbacks.logger = fmi2CallbackLoggerTYPE(printLogMessage)
            addLoggerProxy(byref(defaultCallbacks))
        shutil.rmtree(self.directory, ignore_errors=True)


def run_batch(names, rows, t_end, step):
    """Run plan rows (lists of cells under `names`) through the FMU; one outcome dict per row."""
    from dask.distributed import get_worker
    fmu = get_worker().plugins[PLUGIN]
    slave, variables = fmu.instance(), fmu.variables
    vr = lambda n: variables[n].valueReference  # noqa: E731
    out = []
    for row in rows:
        slave.reset()
        result = {"error": ""}
        try:
            slave.setupExperiment(startTime=0.0)
            for name, cell in zip(names, row):
                if name in PLAN_COLUMNS:
                    continue  # run, grid_point, sample, the block's lever angle
                v = variables[name]  # checked against the FMU before the study ran
                if v.type == "Boolean":
                    slave.setBoolean([v.valueReference], [cell in ("true", "1", "1.0")])
                elif v.type == "String":
                    slave.setString([v.valueReference], [fmu.plate(cell) if name == PLATE_PARAMETER else cell])
                else:
                    slave.setReal([v.valueReference], [float(cell)])
            slave.enterInitializationMode()
            slave.exitInitializationMode()
            t = 0.0
            while t < t_end - 1e-12:
                h = min(step, t_end - t)
                slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                t += h
                if slave.getBoolean([vr("settled")])[0]:
                    break
            gear, target, hits = slave.getInteger([vr("gear"), vr("target_gear"), vr("limit_hits")])
            skip, back, settled = slave.getBoolean([vr("gear_skip"), vr("fall_back"), vr("settled")])
            settle_time, phi1 = slave.getReal([vr("settle_time"), vr("phi1")])
            result.update(gear=gear, target_gear=target, gear_skip=int(skip), fall_back=int(back), limit_hits=hits,
                          secondary_collision=int(hits > 1), settled=int(settled),
                          settle_time=settle_time, final_angle=phi1 / DEG)
        except Exception as e:  # the FMU refused a value or the lever left the plate
            result.update(gear=-1, target_gear=-1, gear_skip=0, fall_back=0, limit_hits=0, secondary_collision=0,
                          settled=0, settle_time=-1.0, final_angle=float("nan"),
                          error=str(e).replace(",", ";").replace("\n", " "))
        out.append(result)
    return out


def plan_plates(names, rows):
    """{path: bytes} of the plate files the plan's runs name (absolute paths on this machine; a
    relative name is one of the FMU's own resources)."""
    if PLATE_PARAMETER not in names:
        return {}
    k = names.index(PLATE_PARAMETER)
    paths = {row[k] for row in rows if pathlib.Path(row[k]).is_absolute()}
    return {p: pathlib.Path(p).read_bytes() for p in sorted(paths)}


def at_least(kind, least):
    """An argparse type: a `kind` (int or float) that is finite and at least `least`."""
    def parse(text):
        value = kind(text)
        if not (math.isfinite(value) and value >= least):
            raise argparse.ArgumentTypeError(f"{text} is not a finite number of at least {least:g}")
        return value
    return parse


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--out", default="out/study-dask")
    ap.add_argument("--workers", type=at_least(int, 1),
                    help="LocalCluster worker processes (default: one per core); not with --scheduler")
    ap.add_argument("--batch", type=at_least(int, 1), default=100, help="runs per Dask task")
    ap.add_argument("--step", type=at_least(float, 1e-9), default=0.05,
                    help="communication step (s); events are located inside steps, and at 0.05 s the"
                         " solver stops where the native runner's does (its 50 ms chunks): bit for bit")
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/ShiftRobot.fmu"))
    ap.add_argument("--cli", default=str(ROOT / "target/release/shift-robot"))
    ap.add_argument("--json", action="store_true", help="print the summary as JSON")
    for opt in CLI_OPTIONS:
        ap.add_argument(opt, help=f"the CLI's {opt}, for the plan and the summary")
    args = ap.parse_args()
    if args.scheduler and args.workers is not None:
        ap.error("--workers sizes the LocalCluster: it cannot apply to the cluster of --scheduler")
    checks.refuse_unusable(ap, args, fmu=("FMU", "target/fmu/ShiftRobot.fmu"), out="directory", cli="program")
    cli_options = []
    for opt in CLI_OPTIONS:
        value = getattr(args, opt.lstrip("-").replace("-", "_"))
        if value is not None:
            cli_options += [opt, value]

    from dask.distributed import Client, LocalCluster, progress

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    plan_path = out / "plan.csv"
    # the tool reads the study first: a missing or malformed file is refused in its words, with the line
    shift_robot_cli.run([*cli_options, "study", args.study, "--plan", plan_path], args.cli, capture=False)
    spec = tomllib.loads(pathlib.Path(args.study).read_text())["study"]
    outcomes = spec.get("outcomes", OUTCOMES)
    t_end = float(spec.get("t_end", 10.0))
    with open(plan_path, newline="") as f:
        reader = csv.reader(f)
        names = next(reader)
        rows = list(reader)
    # every start value of the plan must reach the FMU: refuse a column it does not have
    import fmpy
    md = fmpy.read_model_description(args.fmu)
    # parameters, and the inputs a study holds constant (the base acceleration), set before
    # initialization as start values
    parameters = {v.name for v in md.modelVariables if v.causality in ("parameter", "input")}
    unknown = [n for n in names if n not in PLAN_COLUMNS and n not in parameters]
    if unknown:
        sys.exit(f"study_dask.py: the plan sets {', '.join(unknown)}, which {args.fmu} has no parameter or input of")

    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers or os.cpu_count(), threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    plugin = FmuOnWorker(pathlib.Path(args.fmu).read_bytes(), plan_plates(names, rows))
    client.register_plugin(plugin, name=PLUGIN)
    try:
        batches = [rows[i:i + args.batch] for i in range(0, len(rows), args.batch)]
        start = time.perf_counter()
        futures = [client.submit(run_batch, names, b, t_end, args.step, pure=False) for b in batches]
        with contextlib.redirect_stdout(sys.stderr):  # stdout is the summary's (JSON with --json)
            progress(futures)
        print(file=sys.stderr)
        results = [r for batch in client.gather(futures) for r in batch]
        wall = time.perf_counter() - start
        workers = len(client.scheduler_info()["workers"])
    finally:
        # the workers free their instances and unzipped FMUs, whether the study ran or failed:
        # an existing cluster is left as it was
        client.unregister_worker_plugin(PLUGIN)
        client.close()

    table = out / "runs.csv"
    with open(table, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(names + ["final_angle_deg" if o == "final_angle" else o for o in outcomes] + ["error"])
        for row, r in zip(rows, results):
            w.writerow(row + [repr(r[o]) if isinstance(r[o], float) else r[o] for o in outcomes] + [r["error"]])
    print(f"wrote {table} ({len(rows)} runs through the FMU on {workers} Dask workers in {wall:.2f} s: "
          f"{len(rows) / wall:.0f} runs/s, {1e3 * wall * workers / len(rows):.2f} ms per run per worker)",
          file=sys.stderr)
    cmd = [*cli_options] + (["--json"] if args.json else []) + ["study", args.study, "--summarize", table]
    shift_robot_cli.run(cmd, args.cli, capture=False)


if __name__ == "__main__":
    main()
