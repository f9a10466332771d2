"""Benchmark: the DISCON library per call and at start-up, against ROSCO's libdiscon.so.

    .venv/bin/python bench/bench_library.py [--calls N] [--repeats R] [--startup K] [--log-repeats L]
        [--work-kb KB] [--write]

Everything runs through the C test host (tests/c/host.c), which behaves like
ServoDyn: dlopen by path, 3300-record avrSWAP, iStatus 0, then steps.

* Per call: N calls (default 1e6) of our library with the full USFLOWT law
  (pitch and torque compensation, ballast, cables, notch, platform-rate and
  schedule filters, nonzero gains), stepping with the compiled step linked
  into the library (the default) and with the JIT-compiled one
  (DISCON_PY_STEP=jit), and of ROSCO 2.10.6's compiled libdiscon.so with its
  NREL 5 MW DISCON.IN (LoggingLevel 0, in a temporary copy that points at
  its Cp_Ct_Cq file), alternating R times in the same run.  Each call is timed with CLOCK_MONOTONIC (mean, p50, p99, p99.9, max;
  two clock reads included), then the same number of calls is run untimed
  ("loop mean", the host's own input generation subtracted).
* Logging: four turbines in one host, called round robin with the same
  inputs and a busy-wait between calls (a stand-in for the solver's work):
  no log, a log row every step, a row every 10th step, and a second one
  without a log (an A/A control), L times, the roles moving to the next
  turbine slot in each run (L a multiple of 4 puts each role in each slot
  equally often); the cost is the logged minus the unlogged turbine of the
  same run (the machine's speed changes between runs by up to 2x, and both
  turbines of a run share it), and the control minus the unlogged turbine
  is the method's own spread.  Each of the L runs is repeated with a solver's work between calls:
  the host stores to every cache line of a KB-KiB buffer (default 1024, the
  core's L2) before each call, so the controller's memory is evicted from
  the caches as in an aeroelastic solver, where the step is dearer and the
  log row's store costs what it costs.  Then the every-step log in a tight
  loop, where the writer thread's formatting sets the pace.
* Start-up: dlopen plus the first call (iStatus 0), in a fresh process each
  time, with a warm Numba cache and with an empty one (NUMBA_CACHE_DIR set
  to a new temporary folder), K times each with the linked compiled step,
  and K and 2 times with the JIT-compiled step (the fallback after an edit
  of the sources); and K times from the same parameter file's pack
  (`discon-py pack`, read by the shim without starting Python), alternating
  with the YAML start-ups of the linked step.  ``--startup-only`` runs this
  part alone, with the pack also through the pack-only library
  (libdiscon_py_pack.so, an empty environment), the YAML file with the pack
  cache warm (its entry there: no Python) and cold (a new empty cache folder
  each run: the Python path, then the entry written), ROSCO's library with its
  DISCON.IN, and where the YAML file's start goes (its phases in a fresh
  interpreter).  Every other YAML row runs with the pack cache off
  (``DISCON_PY_PACK_CACHE=off``): they measure the Python path.

``--write`` appends the Markdown summary to BENCHMARKS.md.
"""
from __future__ import annotations

import argparse
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "tests"))

from host_runner import compile_host, run_host  # noqa: E402
from library_support import full_features as all_features  # noqa: E402  (the tests' full law)

from discon_py.discon.build import build_library  # noqa: E402
from discon_py.discon.entry import log_columns  # noqa: E402
from discon_py.discon.pack_cache import CACHE_VARIABLE as PACK_CACHE_VARIABLE  # noqa: E402
from discon_py.params.parameter_file import load  # noqa: E402

ROSCO_LIB = ROOT / ".venv/lib/python3.11/site-packages/rosco/lib/libdiscon.so"
ROSCO_CASE = ROOT / ".venv/lib/python3.11/site-packages/Examples/Test_Cases/NREL-5MW"


def rosco_input(folder: Path) -> Path:
    """ROSCO's NREL 5 MW DISCON.IN with logging off and an absolute Cp_Ct_Cq path."""
    text = (ROSCO_CASE / "DISCON.IN").read_text()
    text = re.sub(r"^\s*\d+(\s+! LoggingLevel)", r"0\1", text, count=1, flags=re.M)
    text = text.replace('"Cp_Ct_Cq.NREL5MW.txt"', f'"{ROSCO_CASE / "Cp_Ct_Cq.NREL5MW.txt"}"')
    path = folder / "DISCON.IN"
    path.write_text(text)
    return path


def turbine_lines(k: int, infile: Path, root: Path, kind: str) -> list[str]:
    """A turbine fed turbulence-like sinusoids, with pitch and torque fed back as ServoDyn would."""
    if kind == "rosco":  # NREL 5 MW: 122.9 rad/s rated generator speed, gearbox 97, 5 MW
        sig = ["signal 20 122.9 3.0 0.3", "signal 21 1.267 0.03 0.3", "signal 27 15 1 0.1",
               "set 61 3", "set 14 5e6", "set 15 5e6"]
        first = "step 0 2=0 3=0.0125 4=0.1 33=0.1 34=0.1 20=122.9 21=1.267 27=15 23=43093"
    else:  # USFLOWT: 50.25 rad/s rated generator speed
        sig = ["signal 20 50.25 2.5 0.3", "signal 21 1.005 0.05 0.3", "signal 27 15 1 0.1",
               "signal 1005 0.05 0.01 0.23", "signal 1011 0.0023 0.001 0.23", "signal 83 0.001 0.001 0.23",
               "signal 53 0.1 0.1 0.23", "set 15 9.5e6"]
        first = "step 0 2=0 3=0.0125 4=0.1 20=50.25 21=1.005 27=15 1005=0.05"
    fb = ["feedback 45 4", "feedback 45 33", "feedback 45 34", "feedback 47 23"]
    return [f"turbine {k} {infile} {root} 3300", "watch 45 47", *sig, *fb, first]


def timing(run, turbine=None):
    rows = [r for r in run.timings if turbine is None or int(r[7]) == turbine]
    loops = [r for r in run.loop_means if turbine is None or int(r[2]) == turbine]
    n, mean, p50, p99, p999, mx, fails = rows[0][:7]
    return {"mean": float(mean), "p50": int(p50), "p99": int(p99), "p999": int(p999), "max": int(mx),
            "fails": int(fails), "loop": float(loops[0][0]), "mean99": float(rows[0][8])}


def publish(text: str, write: bool) -> None:
    """Print a benchmark's Markdown report; with ``write``, append it to BENCHMARKS.md."""
    print(text)
    if write:
        with open(ROOT / "BENCHMARKS.md", "a") as f:
            f.write(text)


def row_cost(runs: list[list[dict]], other: int = 1) -> str:
    """The cost of a log row every step over runs of (unlogged, every step, ...)
    turbines: the logged (``other``) minus the unlogged turbine of each run (the
    two share the run's machine phase), the median over the runs and every run's mean."""
    d_mean = [r[other]["mean"] - r[0]["mean"] for r in runs]
    d_p50 = [r[other]["p50"] - r[0]["p50"] for r in runs]
    rel_mean = [d / r[0]["mean"] * 100 for d, r in zip(d_mean, runs)]
    rel_p50 = [d / r[0]["p50"] * 100 for d, r in zip(d_p50, runs)]
    return (f"mean {statistics.median(d_mean):+.0f} ns ({statistics.median(rel_mean):+.1f} % of the unlogged call), "
            f"median {statistics.median(d_p50):+.0f} ns ({statistics.median(rel_p50):+.1f} %); median over the runs. "
            "Per run, mean: " + ", ".join(f"{d:+.0f} ns ({x:+.0f} %)" for d, x in zip(d_mean, rel_mean)) + ". ")


def load_average() -> str:
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "?"


def startup_runs(host, library, work: Path, infile: Path, step: str, cache: str, runs: int,
                 name: str, kind: str = "ours", env: dict | None = None,
                 pack_cache: str = "off") -> list[tuple[float, float]]:
    """(dlopen, first call) seconds of ``runs`` fresh host processes opening ``infile`` (``env``: the
    host's whole environment instead of this process's; ``pack_cache``: the pack cache's folder, "empty"
    for a new empty one each run, or "off")."""
    first = "\n".join(["load", *turbine_lines(0, infile, work / "start", kind)]) + "\n"
    out = []
    for r in range(runs):
        run_env = dict(os.environ if env is None else env, DISCON_PY_STEP=step)
        run_env[PACK_CACHE_VARIABLE] = (tempfile.mkdtemp(prefix="pack_cache_", dir=work) if pack_cache == "empty"
                                        else pack_cache)
        if cache == "empty":
            run_env["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="numba_cache_", dir=work)
        run = run_host(host, library, first, work, env=run_env, name=f"start_{name}{r}", timeout=600)
        assert run.calls and run.calls[0].fail == 0, (run.calls[0].message if run.calls else run.stderr)
        out.append((run.loads[0], run.calls[0].seconds))
    return out


#: where a YAML file's first call goes, in a fresh interpreter of this environment: the steps the
#: library's embedded start takes (numpy with one BLAS thread, as csrc/python_start.c imports it)
PHASES = (("import numpy (one BLAS thread)", "import numpy"),
          ("import discon_py (its source hash)", "import discon_py"),
          ("import discon_py.discon.entry (PyYAML, the law's tables)", "from discon_py.discon import entry"),
          ("read and validate the YAML file, pack its record", "entry.load_parameters(PATH).record()"),
          ("the step choice and the tables digest", "entry.step_choice(''); "
           "from discon_py.discon.tables import tables_digest; tables_digest()"))


def startup_phases(parameter_file: Path, runs: int) -> tuple[list[float], list[list[float]]]:
    """(interpreter start and exit, per run) and (each of :data:`PHASES`' seconds, per run)."""
    code = "import time; PATH = %r; t = [time.perf_counter()]\n" % str(parameter_file)
    code += "".join(f"{stmt}; t.append(time.perf_counter())\n" for _, stmt in PHASES)
    code += "print(' '.join(f'{b - a:.5f}' for a, b in zip(t, t[1:])))\n"
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    bare, phases = [], []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], check=True, env=env)
        bare.append(time.perf_counter() - t0)
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env)
        phases.append([float(x) for x in out.stdout.split()])
    return bare, phases


def startup_only(args, host, library, work: Path, ours: Path, ours_pack: Path, load_before: str,
                 started: float) -> int:
    """The start-up part alone: the YAML file (linked compiled step, warm cache), its pack through the
    full library and through the pack-only library (with an empty environment), and ROSCO's library
    with its DISCON.IN, alternating; then where the YAML file's start goes."""
    from discon_py.discon.build import pack_library_path
    pack_only = pack_library_path()
    rosco = rosco_input(work)
    startup_runs(host, library, work, ours, "compiled", "warm", 1, "prime")
    forms = {"yaml": [], "cached": [], "cache_cold": [], "pack": [], "pack_only": [], "rosco": [], "before": []}
    warm_cache = str(work / "pack_cache")  # the pack cache entry of `ours`, written by the priming run
    startup_runs(host, library, work, ours, "compiled", "warm", 1, "prime_cache", pack_cache=warm_cache)
    if args.before:
        startup_runs(host, args.before, work, ours, "compiled", "warm", 1, "prime_before")
    for r in range(args.startup):
        if args.before:  # another build's library (its own Python and sources) on the same YAML file
            forms["before"] += startup_runs(host, args.before, work, ours, "compiled", "warm", 1, f"before{r}_")
        forms["yaml"] += startup_runs(host, library, work, ours, "compiled", "warm", 1, f"yaml{r}_")
        forms["cached"] += startup_runs(host, library, work, ours, "compiled", "warm", 1, f"cached{r}_",
                                        pack_cache=warm_cache)
        forms["cache_cold"] += startup_runs(host, library, work, ours, "compiled", "warm", 1, f"cold{r}_",
                                            pack_cache="empty")
        forms["pack"] += startup_runs(host, library, work, ours_pack, "compiled", "warm", 1, f"pack{r}_")
        forms["pack_only"] += startup_runs(host, pack_only, work, ours_pack, "compiled", "warm", 1,
                                           f"packonly{r}_", env={})
        forms["rosco"] += startup_runs(host, ROSCO_LIB, work, rosco, "compiled", "warm", 1, f"rosco{r}_",
                                       kind="rosco")
    bare, phases = startup_phases(ours, args.startup)
    load_after = load_average()
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((line.split(":", 1)[1].strip() for line in cpu.splitlines() if line.startswith("Model name")), "?")

    def row(label: str, xs: list[tuple[float, float]], target: float | None) -> str:
        total = [a + b for a, b in xs]
        m = statistics.median(total)
        verdict = ("| — | — |" if target is None else
                   f"| <= {1e3 * target:.0f} | {'met' if m <= target else '**missed**'} |")
        return (f"| {label} | {len(xs)} | {1e3 * statistics.median(a for a, _ in xs):.1f} | "
                f"{1e3 * statistics.median(b for _, b in xs):.1f} | {1e3 * m:.1f} | {1e3 * min(total):.1f} | "
                f"{1e3 * max(total):.1f} {verdict}")
    medians = [statistics.median(p[k] for p in phases) for k in range(len(PHASES))]
    lines = [
        "",
        "## DISCON library start-up: YAML, its pack, the pack-only library and ROSCO "
        "(bench/bench_library.py --startup-only)",
        "",
        f"Command: `.venv/bin/python bench/bench_library.py --startup-only --startup {args.startup}"
        f"{f' --before {args.before}' if args.before else ''}{' --write' if args.write else ''}`",
        f"Machine: {os.cpu_count()} cores, `lscpu`: {model}; {platform.system()} {platform.release()}, "
        f"Python {platform.python_version()}; load average {load_before} at the start, {load_after} at the end "
        f"(the machine is shared); {time.time() - started:.0f} s.",
        "",
        "Start-up in a fresh C host process each time (dlopen, then the first call, iStatus 0), the full USFLOWT "
        "law, the forms alternating (ms); the target is issue 30's, the first call within 50 ms:",
        "",
        "| parameter file | runs | dlopen | first call | total, median | min | max | target | met? |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        *([row(f"YAML, the library of `--before` ({args.before_label})", forms["before"], 0.05)]
          if args.before else []),
        row("YAML (starts Python, linked compiled step), pack cache off", forms["yaml"], 0.05),
        row("YAML, pack cache cold (Python, then the entry written)", forms["cache_cold"], 0.05),
        row("YAML, pack cache warm (its entry, no Python)", forms["cached"], 0.05),
        row("its pack (`discon-py pack`), full library", forms["pack"], 0.05),
        row("its pack, pack-only library, empty environment", forms["pack_only"], 0.05),
        row("ROSCO 2.10.6 `libdiscon.so`, NREL 5 MW DISCON.IN", forms["rosco"], None),
        "",
        f"Where the YAML file's start goes (a fresh interpreter, median of {len(phases)}, ms): interpreter start "
        f"and exit {1e3 * statistics.median(bare):.1f}; "
        + "; ".join(f"{name} {1e3 * m:.1f}" for (name, _), m in zip(PHASES, medians)) + ".",
        "",
    ]
    publish("\n".join(lines), args.write)
    return 0


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--calls", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--startup", type=int, default=5)
    ap.add_argument("--log-calls", type=int, default=100_000)
    ap.add_argument("--log-repeats", type=int, default=7)
    ap.add_argument("--pace-ns", type=int, default=20_000)
    ap.add_argument("--work-kb", type=int, default=1024,
                    help="the logging runs again with the host storing to this many KiB between calls (0: not)")
    ap.add_argument("--startup-only", action="store_true", help="only the start-up part")
    ap.add_argument("--before", default=None,
                    help="with --startup-only: also start the YAML file with this library (another build's "
                         "libdiscon_py.so, which starts its own Python and sources), alternating")
    ap.add_argument("--before-label", default="another build", help="how the report names --before")
    ap.add_argument("--write", action="store_true", help="append the summary to BENCHMARKS.md")
    args = ap.parse_args()
    # the YAML rows measure the Python path: the pack cache is off unless a row names its folder
    os.environ[PACK_CACHE_VARIABLE] = "off"

    work = Path(tempfile.mkdtemp(prefix="bench_library_"))
    library = build_library()
    host = compile_host(work)
    base = all_features(load(ROOT / "params" / "usflowt.yaml"))
    ours = work / "usflowt_all_features.yaml"
    base.write(ours)
    logged = work / "usflowt_log.yaml"
    base.replace(log_enabled=True, log_decimation=1).write(logged)
    logged10 = work / "usflowt_log10.yaml"
    base.replace(log_enabled=True, log_decimation=10).write(logged10)
    rosco = rosco_input(work)
    load_before = load_average()
    started = time.time()

    from discon_py.discon.pack import write_pack
    ours_pack = write_pack(ours, work / "usflowt_all_features.dpk")
    if args.startup_only:
        return startup_only(args, host, library, work, ours, ours_pack, load_before, started)

    # ---- per call, alternating
    per_call = {"ours": [], "jit": [], "rosco": []}
    for r in range(args.repeats):
        for kind, lib, infile in (("ours", library, ours), ("jit", library, ours), ("rosco", ROSCO_LIB, rosco)):
            text = "\n".join(["load", *turbine_lines(0, infile, work / f"{kind}{r}", kind),
                              f"time {args.calls} 0.0125", "step -1"]) + "\n"
            env = dict(os.environ, DISCON_PY_STEP="jit" if kind == "jit" else "compiled")
            run = run_host(host, lib, text, work, env=env, name=f"{kind}{r}", timeout=3600)
            if run.returncode != 0 or not run.timings:
                raise SystemExit(f"{kind}: host failed: {run.stderr[-2000:]}")
            per_call[kind].append(timing(run))

    # ---- logging, round robin under the same conditions: the roles (unlogged, every step,
    # every 10th, a second unlogged turbine as an A/A control) move to the next turbine slot
    # in each run, so that where a slot's memory lands is not counted as a role's cost
    roles = [(ours, "nolog"), (logged, "log1"), (logged10, "log10"), (ours, "control")]

    def log_script(work_kb: int, run: int) -> str:
        slots = [roles[(k - run) % len(roles)] for k in range(len(roles))]
        return "\n".join(["load", *[x for k, (infile, name) in enumerate(slots)
                                    for x in turbine_lines(k, infile, work / name, "ours")], f"work {work_kb}",
                          f"time {args.log_calls} 0.0125 {args.pace_ns} " + " ".join(map(str, range(len(roles)))),
                          "step -1"]) + "\n"

    def by_role(run, r: int) -> list[dict]:
        return [timing(run, (role + r) % len(roles)) for role in range(len(roles))]

    log_runs, work_runs = [], []
    for r in range(args.log_repeats):
        run = run_host(host, library, log_script(0, r), work, name=f"log{r}", timeout=3600)
        log_runs.append(by_role(run, r))
        if args.work_kb > 0:  # the same, with a solver's work between calls (the host's `work`)
            run = run_host(host, library, log_script(args.work_kb, r), work, name=f"logwork{r}", timeout=3600)
            work_runs.append(by_role(run, r))
    tight = run_host(host, library, "\n".join(["load", *turbine_lines(0, logged, work / "tight", "ours"),
                                               f"time {args.log_calls} 0.0125", "step -1"]) + "\n",
                     work, name="tight", timeout=3600)
    tight_t = timing(tight)

    # ---- start-up
    first = "\n".join(["load", *turbine_lines(0, ours, work / "start", "ours")]) + "\n"
    run_host(host, library, first, work, env=dict(os.environ, DISCON_PY_STEP="jit"),
             name="prime")  # make sure the default cache is warm

    def startups(step: str, cache: str, runs: int) -> list[float]:
        seconds = []
        for r in range(runs):
            env = dict(os.environ, DISCON_PY_STEP=step)
            if cache == "empty":
                env["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="numba_cache_", dir=work)
            run = run_host(host, library, first, work, env=env, name=f"start_{step}_{cache}{r}", timeout=600)
            assert run.calls[0].fail == 0, run.calls[0].message
            seconds.append(run.loads[0] + run.calls[0].seconds)
        return seconds

    start = {("compiled", "warm"): startups("compiled", "warm", args.startup),
             ("compiled", "empty"): startups("compiled", "empty", args.startup),
             ("jit", "warm"): startups("jit", "warm", args.startup),
             ("jit", "empty"): startups("jit", "empty", 2)}
    # where a start-up goes: the same imports in a fresh interpreter
    phases_code = (
        "import time; t=[time.perf_counter()]\n"
        "import numpy; t.append(time.perf_counter())\n"
        "from discon_py.discon import entry as library_entry; t.append(time.perf_counter())\n"
        "p = library_entry.load_parameters(%r); p.record(); t.append(time.perf_counter())\n"
        "import numba; t.append(time.perf_counter())\n"
        "from discon_py.law import step as law; t.append(time.perf_counter())\n"
        "from discon_py.discon import record_map as swap; t.append(time.perf_counter())\n"
        "print(' '.join(f'{b - a:.4f}' for a, b in zip(t, t[1:])))\n" % str(ours))
    phases = []
    for r in range(args.startup):
        out = subprocess.run([sys.executable, "-c", phases_code], capture_output=True, text=True, check=True)
        phases.append([float(x) for x in out.stdout.split()])
    phase_names = ("import numpy", "import discon_py.discon.entry", "read the parameter file",
                   "(JIT step only) import numba", "import the law's modules",
                   "load the record map from Numba's cache")
    load_after = load_average()

    # ---- report
    def med(rows, key):
        return statistics.median(x[key] for x in rows)

    o, oj, ro = per_call["ours"], per_call["jit"], per_call["rosco"]
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((line.split(":", 1)[1].strip() for line in cpu.splitlines() if line.startswith("Model name")), "?")
    lines = [
        "",
        "## DISCON library: per call and start-up, against ROSCO (bench/bench_library.py)",
        "",
        f"Command: `.venv/bin/python bench/bench_library.py --calls {args.calls} --repeats {args.repeats} "
        f"--startup {args.startup} --log-repeats {args.log_repeats}"
        f"{f' --work-kb {args.work_kb}' if args.work_kb != 1024 else ''}{' --write' if args.write else ''}`",
        f"Machine: {os.cpu_count()} cores, `lscpu`: {model}; {platform.system()} {platform.release()}, "
        f"Python {platform.python_version()}; load average {load_before} at the start, {load_after} at the end "
        f"(the machine is shared); {time.time() - started:.0f} s.",
        "",
        f"Per call, {args.calls:,} calls per run, {args.repeats} runs alternating our library and ROSCO's in the "
        "same benchmark run (each call timed with two CLOCK_MONOTONIC reads; \"loop mean\" is an untimed loop "
        "of as many calls). Median over the runs (ns):",
        "",
        "| library | mean | p50 | p99 | p99.9 | max | loop mean | failures |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
        f"| discon_py, full USFLOWT law, linked compiled step | {med(o, 'mean'):.0f} | {med(o, 'p50'):.0f} | "
        f"{med(o, 'p99'):.0f} | {med(o, 'p999'):.0f} | {med(o, 'max'):.0f} | {med(o, 'loop'):.0f} | "
        f"{sum(x['fails'] for x in o)} |",
        f"| discon_py, the same, JIT-compiled step (DISCON_PY_STEP=jit) | {med(oj, 'mean'):.0f} | "
        f"{med(oj, 'p50'):.0f} | {med(oj, 'p99'):.0f} | {med(oj, 'p999'):.0f} | {med(oj, 'max'):.0f} | "
        f"{med(oj, 'loop'):.0f} | {sum(x['fails'] for x in oj)} |",
        f"| ROSCO 2.10.6 libdiscon.so, NREL 5 MW, LoggingLevel 0 | {med(ro, 'mean'):.0f} | {med(ro, 'p50'):.0f} | "
        f"{med(ro, 'p99'):.0f} | {med(ro, 'p999'):.0f} | {med(ro, 'max'):.0f} | {med(ro, 'loop'):.0f} | "
        f"{sum(x['fails'] for x in ro)} |",
        "",
        f"Ratio of means, ours / ROSCO: {med(o, 'mean') / med(ro, 'mean'):.3f} (timed), "
        f"{med(o, 'loop') / med(ro, 'loop'):.3f} (loop means). Target: <= 0.1. "
        f"Our p99.9: {med(o, 'p999'):.0f} ns (target < 1000 ns); per run: "
        + ", ".join(f"{x['p999']}" for x in o) + ". "
        f"Linked compiled step / JIT-compiled step: {med(o, 'mean') / med(oj, 'mean'):.3f} (timed means), "
        f"{med(o, 'loop') / med(oj, 'loop'):.3f} (loop means).",
        "",
        f"Logging ({args.log_calls:,} calls per turbine, four turbines round robin, {args.pace_ns / 1000:g} us "
        f"busy-wait before each call; the roles move to the next turbine slot in each run; median of "
        f"{args.log_repeats} runs, ns):",
        "",
        "| turbine | mean | p50 | p99 | p99.9 |",
        "| --- | --- | --- | --- | --- |",
    ]
    for k, label in enumerate(("no log", "log every step", "log every 10th step", "no log (A/A control)")):
        rows = [r[k] for r in log_runs]
        lines.append(f"| {label} | {med(rows, 'mean'):.0f} | {med(rows, 'p50'):.0f} | {med(rows, 'p99'):.0f} | "
                     f"{med(rows, 'p999'):.0f} |")
    work_text = ""
    if work_runs:
        work_text = (
            f"With a solver's work between calls (the host stores to every cache line of {args.work_kb} KiB "
            f"before each call; {len(work_runs)} runs, each after the run above): unlogged call mean "
            f"{statistics.median(r[0]['mean'] for r in work_runs):.0f} ns, log every step "
            f"{statistics.median(r[1]['mean'] for r in work_runs):.0f} ns, every 10th "
            f"{statistics.median(r[2]['mean'] for r in work_runs):.0f} ns, the A/A control "
            f"{statistics.median(r[3]['mean'] for r in work_runs):.0f} ns; cost of a row every step: "
            + row_cost(work_runs) + "The A/A control minus the unlogged turbine: " + row_cost(work_runs, 3))
    lines += [
        "",
        f"Cost of a log row every step, logged minus unlogged turbine of the same run ({args.log_repeats} runs): "
        + row_cost(log_runs) + "Target: < 10 %. The A/A control (a second unlogged turbine) minus the "
        "unlogged turbine, the spread of the method itself: " + row_cost(log_runs, 3)
        + work_text
        + "In a tight loop (no busy-wait) the writer thread's formatting sets the pace: "
        f"{tight_t['loop']:.0f} ns per logged call, i.e. the writer sustains about "
        f"{1e9 / tight_t['loop'] / 1e3:.0f} k rows/s of {len(log_columns(base))} columns; a host slower than "
        "that per logged call only pays for writing its row into the ring buffer.",
        "",
        "Start-up, dlopen + first call (iStatus 0) in a new process (s):",
        "",
        "| step | Numba cache | runs | median | min | max | target |",
        "| --- | --- | --- | --- | --- | --- | --- |",
        *[f"| {'linked compiled step (default)' if step == 'compiled' else 'JIT-compiled step (after an edit)'} | "
          f"{cache} | {len(xs)} | {statistics.median(xs):.3f} | {min(xs):.3f} | {max(xs):.3f} | "
          f"{'<= 0.5' if cache == 'warm' else '<= 5'} |" for (step, cache), xs in start.items()],
        "",
        "Where a start-up goes (the same imports in a fresh interpreter, median of "
        f"{args.startup}): " + ", ".join(f"{name} {statistics.median(r[k] for r in phases):.3f}"
                                         for k, name in enumerate(phase_names)),
        "",
    ]
    publish("\n".join(lines), args.write)
    return 0


if __name__ == "__main__":
    sys.exit(main())
