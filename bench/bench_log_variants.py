"""Benchmark: what a log row costs the DISCON call, for variants of the shim's log path.

    .venv/bin/python bench/bench_log_variants.py [--repeats R] [--calls N] [--write]

Each variant is ``csrc/discon_shim.c`` with one textual change (below), built
into its own library (``build_library(shim_source=...)``; the shipped source
is not touched).  Every repeat runs each library once, in alternation, in the
C test host: a turbine without a log and one logging every step, called round
robin with a 20 us busy-wait before each call (as bench/bench_library.py).
The figure per run is the logged turbine's mean (and median) minus the
unlogged one's, in ns per call.  Variants that change what is logged (no
copy, no writer) are measurements, not candidates.

``--write`` appends the Markdown table to BENCHMARKS.md.
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "bench"))
sys.path.insert(0, str(ROOT / "tests"))

from bench_library import all_features, load_average, timing, turbine_lines  # noqa: E402
from discon_py.library_build import build_library, shim_source_path  # noqa: E402
from discon_py.library_harness import compile_host, run_host  # noqa: E402
from discon_py.parameter_file import load  # noqa: E402

COPY = "    memcpy(row, src, sizeof(double) * (size_t)w->size);\n"
STEP = "    int32_t r = t->step(c->avrSWAP, n_records, t->info.params, t->info.state);\n"
RING = "#define LOG_RING_ROWS 4096"
WRITER_LOOP = "        for (; tail != head; tail++) {\n            const double *row"
FORMAT = "            char *p = line;\n"
LOG_CALL = "        log_row(t->log, t->info.state);\n"
INCLUDE_SSE2 = ("#include <unistd.h>\n", "#include <unistd.h>\n#include <emmintrin.h>\n")
STREAM = ("    for (int k = 0; k < w->size; k += 2)\n"
          "        _mm_stream_pd(row + k, _mm_loadu_pd(src + k));\n"
          "    _mm_sfence();\n")
PUBLISH = "    w->written = ++n;\n    atomic_store_explicit(&w->head, n, memory_order_release);\n"
BATCHED_PUBLISH = ("    w->written = ++n;\n    if ((n & 31) == 0)\n"
                   "        atomic_store_explicit(&w->head, n, memory_order_release);\n")
CLOSE = "    atomic_store_explicit(&w->stop, 1, memory_order_release);\n    pthread_join(w->thread, NULL);\n"
FINAL_PUBLISH = "    atomic_store_explicit(&w->head, w->written, memory_order_release);\n"
PREFETCH = ("    if (t->log != NULL && t->log_countdown <= 1) {\n"
            "        struct log_writer *w = t->log;\n"
            "        double *next = w->ring + (size_t)(w->written % LOG_RING_ROWS) * (size_t)w->stride;\n"
            "        for (int k = 0; k < w->size; k += 8) __builtin_prefetch(next + k, 1, 3);\n"
            "    }\n")


def variants(shim: str) -> dict[str, tuple[str, list[tuple[str, str]]]]:
    """name -> (description, [(old, new), ...]) applied to the shim's text."""
    return {
        "shipped": ("4096-row ring, contiguous memcpy of the logged slot range", []),
        "no_copy": ("the row is not copied (the head is still published): what the copy costs",
                    [(COPY, "    (void)row; (void)src;\n")]),
        "row_in_turbine_struct": ("the row copied over the turbine's own struct (memory the call has just "
                                  "touched; the log is then wrong): what cold ring memory costs",
                                  [(LOG_CALL, "        memcpy(t->failure + 64, t->info.state + t->log->first,\n"
                                              "               sizeof(double) * (size_t)t->log->size);\n")]),
        "no_writer_8_rows": ("8-row ring the writer never reads (stays in the step core's L1)",
                             [(RING, "#define LOG_RING_ROWS 8"),
                              (WRITER_LOOP, "        atomic_store_explicit(&w->tail, head, memory_order_release);\n"
                                            "        tail = head;\n" + WRITER_LOOP),
                              ("    if (n - w->tail_seen >= LOG_RING_ROWS) {", "    if (0) {")]),
        "ring_256": ("256-row ring (L2-resident)", [(RING, "#define LOG_RING_ROWS 256")]),
        "prefetch": ("the next row's lines prefetched for write before the step runs", [(STEP, PREFETCH + STEP)]),
        "scalar_copy": ("a scalar copy loop instead of memcpy",
                        [(COPY, "    for (int k = 0; k < w->size; k++) ((volatile double *)row)[k] = src[k];\n")]),
        "streaming_stores": ("non-temporal (streaming) stores, no ring line enters the step core's caches",
                             [INCLUDE_SSE2, (COPY, STREAM)]),
        "head_every_32_rows": ("the head published to the writer every 32 rows (and at close), not every row",
                               [(PUBLISH, BATCHED_PUBLISH), (CLOSE, FINAL_PUBLISH + CLOSE)]),
        "streaming_head_every_32_rows": ("streaming stores and one store fence per 32 rows before the head",
                                         [INCLUDE_SSE2, (COPY, STREAM.replace("    _mm_sfence();\n", "")),
                                          (PUBLISH, BATCHED_PUBLISH.replace("== 0)\n", "== 0) {\n        _mm_sfence();\n")
                                           .replace("release);\n", "release);\n    }\n")),
                                          (CLOSE, "    _mm_sfence();\n" + FINAL_PUBLISH + CLOSE)]),
        "writer_formats_3x": ("the writer formats every row three times (more work on the other core)",
                              [(FORMAT, "            for (int again = 0; again < 2; again++) {\n"
                                        "                char *q = line;\n"
                                        "                for (int k = 0; k < w->ncols; k++)\n"
                                        "                    q = put_number(q, row[w->cols[k]]);\n"
                                        "            }\n" + FORMAT)]),
    }


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--calls", type=int, default=100_000)
    ap.add_argument("--pace-ns", type=int, default=20_000)
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    shim = shim_source_path().read_text()
    work = Path(tempfile.mkdtemp(prefix="bench_log_variants_"))
    libraries = {}
    table = variants(shim)
    for name, (_, edits) in table.items():
        text = shim
        for old, new in edits:
            if old not in text:
                raise SystemExit(f"variant {name}: the shim no longer contains {old!r}")
            text = text.replace(old, new)
        libraries[name] = build_library(target=work / name / "libdiscon_py.so", force=True, shim_source=text)
    host = compile_host(work)
    base = all_features(load(ROOT / "params" / "usflowt.yaml"))
    plain, logged = work / "plain.yaml", work / "logged.yaml"
    base.write(plain)
    base.replace(log_enabled=True, log_decimation=1).write(logged)
    load_before, started = load_average(), time.time()
    extra = {name: [] for name in libraries}
    for r in range(args.repeats):
        for name, library in libraries.items():
            script = "\n".join(["load", *turbine_lines(0, plain, work / f"plain_{name}", "ours"),
                                *turbine_lines(1, logged, work / f"logged_{name}", "ours"),
                                f"time {args.calls} 0.0125 {args.pace_ns} 0 1", "step -1"]) + "\n"
            run = run_host(host, library, script, work, env=dict(os.environ, DISCON_PY_STEP="compiled"),
                           name=f"{name}{r}", timeout=3600)
            if run.returncode != 0 or not run.timings:
                raise SystemExit(f"{name}: host failed: {run.stderr[-2000:]}")
            t0, t1 = timing(run, 0), timing(run, 1)
            extra[name].append((t1["mean"] - t0["mean"], t1["p50"] - t0["p50"], t0["mean"]))
    lines = [
        "",
        "## DISCON library: what a log row costs, variants of the shim's log path (bench/bench_log_variants.py)",
        "",
        f"Command: `.venv/bin/python bench/bench_log_variants.py --repeats {args.repeats} --calls {args.calls}"
        f"{' --write' if args.write else ''}`",
        f"Machine: {os.cpu_count()} cores, {platform.system()} {platform.release()}, Python "
        f"{platform.python_version()}; load average {load_before} at the start, {load_average()} at the end; "
        f"{time.time() - started:.0f} s. {args.calls:,} calls per turbine, a turbine logging every step and one "
        f"without a log round robin, {args.pace_ns / 1000:g} us busy-wait; the variants alternate in each of "
        f"{args.repeats} repeats. Extra cost of the logged call (ns): median over the repeats, and every repeat.",
        "",
        "| variant | what changes | extra mean | extra median | per repeat (mean) | unlogged mean |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for name, xs in extra.items():
        lines.append(f"| {name} | {table[name][0]} | {statistics.median(x[0] for x in xs):.0f} | "
                     f"{statistics.median(x[1] for x in xs):.0f} | {', '.join(f'{x[0]:.0f}' for x in xs)} | "
                     f"{statistics.median(x[2] for x in xs):.0f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.write:
        with open(ROOT / "BENCHMARKS.md", "a") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
