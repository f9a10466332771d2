"""Benchmark: what a log row costs the DISCON call, for variants of the shim's log path.

    .venv/bin/python bench/bench_log_variants.py [--repeats R] [--calls N] [--block B] [--work-kb KB]
        [--before REV] [--only VARIANT ...] [--roles ROLE ...] [--write]

Each variant is the library's C sources (``discon/csrc/``: the hot path in
``discon_shim.c``, the ring's size in ``discon_py_internal.h``, the ring's
allocation in ``log_writer.c``) with one textual change (below), made in the
one file that holds the text, built into its own library
(``build_library(sources=...)``; the shipped sources are not touched).  Every repeat runs each library once, in alternation, in the
C test host: a turbine without a log and one logging every step, called round
robin with a 20 us busy-wait before each call (as bench/bench_library.py).
The figure per run is the logged turbine's mean (also the mean of its
fastest 99 % of calls, and the median) minus the unlogged one's, in ns per
call.  ``--block B`` calls each turbine B times in a row instead of
alternating every call (the host's ``block``), like a host with one turbine.
``--work-kb KB`` has the host store to every cache line of a KB-KiB buffer
before each call (the host's ``work``), as a solver's step evicts the
controller's memory.  ``--roles nolog log1 log10 nolog`` calls the four
turbines of bench/bench_library.py (a third logging every 10th step, a fourth
unlogged), the roles moving to the next turbine slot in each repeat.
The variants are of the shim whose step writes a logged call's inputs and
outputs straight into the ring row; those of the design before it, which
copied the row from the state (a writer that reads nothing, hot scratch
lines, staged rows, float32 rows, non-temporal stores, AVX-512 copies), are
in this file's git history and their figures in BENCHMARKS.md.

``--before REV`` adds the shim of a git revision as variant ``before`` (an A/B
against it); ``--only`` runs the variants named.  ``--write`` appends the
Markdown table to BENCHMARKS.md.
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "bench"))
sys.path.insert(0, str(ROOT / "tests"))

from bench_library import all_features, load_average, publish, timing, turbine_lines  # noqa: E402
from host_runner import compile_host, run_host  # noqa: E402

from discon_py.discon.build import SHIM_NAME, build_library, c_sources  # noqa: E402
from discon_py.params.parameter_file import load  # noqa: E402

STEP = "    int32_t r = t->step(c->avrSWAP, n_records, t->info.params, t->info.state, io, t->last_io);\n"
RESERVE = "        double *row = log_reserve(t->log);\n"
IN_ROW = "            io = row;\n"
PUBLISH = "    uint64_t n = ++w->written;\n    atomic_store_explicit(&w->head, n, memory_order_release);\n"
PREFETCH_NEXT = ("    const char *next = (const char *)(w->ring + (size_t)(n % LOG_RING_ROWS) * (size_t)w->stride);\n"
                 "    for (int k = 0; k < w->stride * (int)sizeof(double); k += 64)\n"
                 "        prefetch_for_write(next + k, w->prefetchw);\n")
RING = "#define LOG_RING_ROWS 4096 "
INCLUDE = "#include <stdatomic.h>\n"


def _prefetchw(row: str, stride: str) -> str:
    """Prefetch-for-writing every cache line of a ring row (C statements)."""
    return (f"    {{ const char *pf = (const char *)({row});\n"
            f"      for (int k = 0; k < ({stride}) * 8; k += 64)\n"
            "          __asm__ volatile(\"prefetchw %0\" : : \"m\"(pf[k])); }\n")


NEXT_ROW = "w->ring + (size_t)(n % LOG_RING_ROWS) * (size_t)w->stride"
# the design before the step wrote its log row itself: the step writes the state's own io
# slots and the shim copies them, whole cache lines, into the ring row
COPY_ROW = [(STEP, STEP.replace(", io, t->last_io)", ", t->io, t->last_io)")
             + "    if (log != NULL)\n        for (int k = 0; k < log->stride; k += 8)\n"
               "            __builtin_memcpy(io + k, t->io + k, 64);\n")]
# the ring on a transparent huge page: one TLB entry for 2 MiB instead of 4 KiB pages
HUGE = [(INCLUDE, INCLUDE + "#include <sys/mman.h>\n"),
        ("    w->ring = aligned_alloc(64, ring_bytes);\n",
         "    ring_bytes = (ring_bytes + (2u << 20) - 1) / (2u << 20) * (2u << 20);\n"
         "    w->ring = aligned_alloc(2u << 20, ring_bytes);\n"
         "    if (w->ring != NULL) madvise(w->ring, ring_bytes, MADV_HUGEPAGE);\n")]
# the row's lines written once (a store, not a hint) after the publication, so the next
# call's row is owned by this core when its step writes it (the writer must not have it yet:
# it is the row after the head, not read before the next publication)
TOUCH_NEXT = ("    { volatile double *next = " + NEXT_ROW + ";\n"
              "      for (int k = 0; k < w->stride; k += 8)\n          next[k] = 0.0; }\n")


def variants(shim: str) -> dict[str, tuple[str, list[tuple[str, str]]]]:
    """name -> (description, [(old, new), ...]) applied to the shim's text."""
    return {
        "shipped": ("the step writes its inputs and outputs straight into the ring row; the next row's lines "
                    "prefetched for writing after the publication", []),
        "no_log_row": ("no row reserved: the logged turbine steps in its state's io slots (A/A)",
                       [(RESERVE, "        double *row = NULL;\n")]),
        "copy_row": ("the step writes the state's io slots, then the shim copies them into the ring row "
                     "(the design before, with the prefetch)", COPY_ROW),
        "prefetchw_this": ("the row's lines prefetched for writing before the step",
                           [(IN_ROW, IN_ROW + _prefetchw("row", "t->log->stride"))]),
        "no_prefetch": ("the next row's lines not prefetched for writing after the publication (the step "
                        "writing into the ring row before that)", [(PREFETCH_NEXT, "")]),
        "touch_next": ("the next row's lines written once (a store, not a hint) after the publication",
                       [(PUBLISH, PUBLISH + TOUCH_NEXT)]),
        "ring_256": ("a ring of 256 rows (112 KiB) instead of 4096", [(RING, "#define LOG_RING_ROWS 256 ")]),
        "ring_16": ("a ring of 16 rows (7 KiB, fits the L1 cache) instead of 4096",
                    [(RING, "#define LOG_RING_ROWS 16 ")]),
        "huge_pages": ("the ring on a transparent huge page (madvise)", HUGE),
    }


def _sources_of(rev: str) -> dict[str, str]:
    """The library's C sources at git revision ``rev`` (one discon_shim.c before they were split)."""
    csrc = "src/discon_py/discon/csrc"
    names = subprocess.run(["git", "-C", str(ROOT), "ls-tree", "--name-only", f"{rev}:{csrc}"],
                           capture_output=True, text=True, check=True).stdout.split()
    return {name: subprocess.run(["git", "-C", str(ROOT), "show", f"{rev}:{csrc}/{name}"], capture_output=True,
                                 text=True, check=True).stdout
            for name in names if name.endswith((".c", ".h")) and name != "numba_runtime.c"}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--calls", type=int, default=100_000)
    ap.add_argument("--pace-ns", type=int, default=20_000)
    ap.add_argument("--block", type=int, default=1, help="calls of one turbine before the other's (host `block`)")
    ap.add_argument("--work-kb", type=int, default=0,
                    help="the host stores to every cache line of this many KiB before each call (host `work`)")
    ap.add_argument("--before", metavar="REV", help="also the shim of this git revision (variant 'before')")
    ap.add_argument("--only", nargs="+", metavar="VARIANT", help="these variants only")
    ap.add_argument("--roles", nargs="+", default=["nolog", "log1"], metavar="ROLE",
                    help="the turbines called round robin: nolog, log1 (the two compared), then more of "
                         "nolog, log1, log10 (bench_library.py runs nolog log1 log10 nolog)")
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    shipped = c_sources()
    work = Path(tempfile.mkdtemp(prefix="bench_log_variants_"))
    libraries = {}
    table = variants(shipped[SHIM_NAME])
    if args.only:
        table = {name: table[name] for name in args.only}
    sources = {name: shipped for name in table}
    if args.before:
        table["before"] = (f"the shim of {args.before}", [])
        sources["before"] = _sources_of(args.before)
    for name, (_, edits) in table.items():
        texts = dict(sources[name])
        for old, new in edits:
            found = [f for f, text in texts.items() if old in text]
            if len(found) != 1 or texts[found[0]].count(old) != 1:  # a second match would be edited too, silently
                raise SystemExit(f"variant {name}: the sources contain {old!r} "
                                 f"{sum(text.count(old) for text in texts.values())} times, not once")
            texts[found[0]] = texts[found[0]].replace(old, new)
        libraries[name] = build_library(target=work / name / "libdiscon_py.so", force=True, sources=texts)
    host = compile_host(work)
    base = all_features(load(ROOT / "params" / "usflowt.yaml"))
    files = {"nolog": work / "plain.yaml", "log1": work / "logged.yaml", "log10": work / "logged10.yaml"}
    base.write(files["nolog"])
    base.replace(log_enabled=True, log_decimation=1).write(files["log1"])
    base.replace(log_enabled=True, log_decimation=10).write(files["log10"])
    roles = args.roles
    if roles[:2] != ["nolog", "log1"] or any(x not in files for x in roles):
        raise SystemExit(f"--roles: nolog, log1, then any of {', '.join(files)}")
    load_before, started = load_average(), time.time()
    extra = {name: [] for name in libraries}
    for r in range(args.repeats):
        for name, library in libraries.items():
            # the roles move to the next turbine slot in each repeat (as in bench_library.py)
            slots = [roles[(k - r) % len(roles)] for k in range(len(roles))]
            script = "\n".join(["load", *[x for k, role in enumerate(slots)
                                          for x in turbine_lines(k, files[role], work / f"{name}_{r}_{k}", "ours")],
                                f"block {args.block}", f"work {args.work_kb}",
                                f"time {args.calls} 0.0125 {args.pace_ns} " + " ".join(map(str, range(len(roles)))),
                                "step -1"]) + "\n"
            run = run_host(host, library, script, work, env=dict(os.environ, DISCON_PY_STEP="compiled"),
                           name=f"{name}{r}", timeout=3600)
            if run.returncode != 0 or not run.timings:
                raise SystemExit(f"{name}: host failed: {run.stderr[-2000:]}")
            t0, t1 = timing(run, (0 + r) % len(roles)), timing(run, (1 + r) % len(roles))
            extra[name].append({"mean": t1["mean"] - t0["mean"], "mean99": t1["mean99"] - t0["mean99"],
                                "p50": t1["p50"] - t0["p50"], "unlogged": t0["mean"]})
    lines = [
        "",
        "## DISCON library: what a log row costs, variants of the shim's log path (bench/bench_log_variants.py)",
        "",
        f"Command: `.venv/bin/python bench/bench_log_variants.py --repeats {args.repeats} --calls {args.calls}"
        f"{f' --block {args.block}' if args.block != 1 else ''}{f' --work-kb {args.work_kb}' if args.work_kb else ''}"
        f"{f' --before {args.before}' if args.before else ''}"
        f"{' --only ' + ' '.join(args.only) if args.only else ''}"
        f"{' --roles ' + ' '.join(roles) if roles != ['nolog', 'log1'] else ''}{' --write' if args.write else ''}`",
        f"Machine: {os.cpu_count()} cores, {platform.system()} {platform.release()}, Python "
        f"{platform.python_version()}; load average {load_before} at the start, {load_average()} at the end; "
        f"{time.time() - started:.0f} s. {args.calls:,} calls per turbine, a turbine logging every step and one "
        f"without a log round robin{' with ' + ', '.join(roles[2:]) + ' (the roles rotating over the slots)' if roles[2:] else ''}, "
        f"{args.pace_ns / 1000:g} us busy-wait"
        f"{f' and {args.work_kb} KiB of the host stored to' if args.work_kb else ''} before each call; "
        "the variants alternate in each of "
        f"{args.repeats} repeats. Extra cost of the logged call (ns): median over the repeats, and every repeat.",
        "",
        "| variant | what changes | extra mean | extra mean of the fastest 99 % | extra median | per repeat (mean) "
        "| unlogged mean |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name, xs in extra.items():
        med = {key: statistics.median(x[key] for x in xs) for key in xs[0]}
        per_repeat = ", ".join(f"{x['mean']:.0f}" for x in xs)
        lines.append(f"| {name} | {table[name][0]} | {med['mean']:.0f} | {med['mean99']:.0f} | {med['p50']:.0f} | "
                     f"{per_repeat} | {med['unlogged']:.0f} |")
    publish("\n".join(lines) + "\n", args.write)
    return 0


if __name__ == "__main__":
    sys.exit(main())
