"""Benchmark: what a log row costs the DISCON call, for variants of the shim's log path.

    .venv/bin/python bench/bench_log_variants.py [--repeats R] [--calls N] [--block B] [--before REV]
        [--only VARIANT ...] [--write]

Each variant is ``csrc/discon_shim.c`` with one textual change (below), built
into its own library (``build_library(shim_source=...)``; the shipped source
is not touched).  Every repeat runs each library once, in alternation, in the
C test host: a turbine without a log and one logging every step, called round
robin with a 20 us busy-wait before each call (as bench/bench_library.py).
The figure per run is the logged turbine's mean (also the mean of its
fastest 99 % of calls, and the median) minus the unlogged one's, in ns per
call.  ``--block B`` calls each turbine B times in a row instead of
alternating every call (the host's ``block``), like a host with one turbine.
Variants that change what is logged or lose rows (no copy, one line, a
writer that reads nothing, a hot scratch line or row, staged rows, float32
rows) are measurements, not candidates.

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
from discon_py.library_build import build_library, shim_source_path  # noqa: E402
from discon_py.library_harness import compile_host, run_host  # noqa: E402
from discon_py.parameter_file import load  # noqa: E402

COPY = "    for (int k = 0; k < w->stride; k += 8)\n        __builtin_memcpy(row + k, src + k, 64);\n"
STEP = "    int32_t r = t->step(c->avrSWAP, n_records, t->info.params, t->info.state);\n"
LOG_CALL = "        log_row(t->log, t->info.state);\n"
WAIT = "        log_writer_wait(w, tail, wait_ns);\n"
PUBLISH = "    w->written = ++n;\n    atomic_store_explicit(&w->head, n, memory_order_release);\n"
PREFETCHW_NEXT = ("    { const char *next = (const char *)(w->ring + (size_t)(n % LOG_RING_ROWS) * (size_t)w->stride);\n"
                  "      for (int k = 0; k < w->stride * 8; k += 64)\n"
                  "          __asm__ volatile(\"prefetchw %0\" : : \"m\"(next[k])); }\n")
# the row copied at the start of the next call, before that call's step (a hot-path
# measurement: the last row of a run is not flushed at the close)
DEFERRED = [(STEP, "    if (t->log_row_pending) {\n        t->log_row_pending = 0;\n"
                   "        log_row(t->log, t->info.state);\n    }\n" + STEP),
            ("    if (t->log != NULL && --t->log_countdown <= 0) {\n" + LOG_CALL,
             "    if (t->log != NULL && --t->log_countdown <= 0) {\n        t->log_row_pending = 1;\n"),
            ("    int64_t log_countdown; ", "    int log_row_pending;\n    int64_t log_countdown; ")]
TOUCH_NEXT = ("    { volatile double *next = w->ring + (size_t)(n % LOG_RING_ROWS) * (size_t)w->stride;\n"
              "      for (int k = 0; k < w->stride; k += 8)\n          next[k] = 0.0; }\n")
INCLUDE = "#include <stdatomic.h>\n"
SSE2 = (INCLUDE, INCLUDE + "#include <emmintrin.h>\n")
# non-temporal stores: the row goes to memory through write-combining buffers,
# without reading its lines for ownership first; the sfence orders them before the head
NT_COPY = [SSE2,
           (COPY, "    for (int k = 0; k < w->stride; k += 2)\n"
                  "        _mm_stream_si128((__m128i *)(row + k), _mm_loadu_si128((const __m128i *)(src + k)));\n"
                  "    _mm_sfence();\n")]
FORMAT = "            for (int k = 0; k < w->ncols; k++) {\n"
# the row's lines prefetched for writing before the step, to overlap their transfer with it
PREFETCHW_THIS = ("    if (t->log != NULL && t->log_countdown == 1) {\n"
                  "        const char *row = (const char *)(t->log->ring + (size_t)(t->log->written % LOG_RING_ROWS)\n"
                  "                                         * (size_t)t->log->stride);\n"
                  "        for (int k = 0; k < t->log->stride * 8; k += 64)\n"
                  "            __asm__ volatile(\"prefetchw %0\" : : \"m\"(row[k]));\n"
                  "    }\n")
# each slot loaded on its own (8 bytes, as the step stored it: a 16-byte load of two slots
# still in the store buffer cannot be forwarded and waits for the stores to commit)
LOADS_8 = [SSE2,
           (COPY, "    for (int k = 0; k < w->stride; k += 2)\n"
                  "        _mm_store_pd(row + k, _mm_loadh_pd(_mm_load_sd(src + k), src + k + 1));\n")]
# rows staged in a small buffer the step keeps hot (a line stored every call costs
# nothing: one_line_hot), moved to the ring 8 rows at a time. A measurement: the rows
# of an unfinished group are not written at the close.
STAGED = [(INCLUDE, INCLUDE + "static _Alignas(64) double g_stage[8 * 64];\n"),
          ("    double *row = w->ring + (size_t)(n % LOG_RING_ROWS) * (size_t)w->stride;\n",
           "    double *row = g_stage + (size_t)(n % 8) * (size_t)w->stride;\n"),
          (PUBLISH, "    w->written = ++n;\n    if (n % 8 == 0) {\n"
                    "        memcpy(w->ring + (size_t)((n - 8) % LOG_RING_ROWS) * (size_t)w->stride, g_stage,\n"
                    "               sizeof(double) * 8 * (size_t)w->stride);\n"
                    "        atomic_store_explicit(&w->head, n, memory_order_release);\n    }\n")]
# the ring on a transparent huge page: one TLB entry for 2 MiB instead of 4 KiB pages
HUGE = [(INCLUDE, INCLUDE + "#include <sys/mman.h>\n"),
        ("    w->ring = aligned_alloc(64, ring_bytes);\n",
         "    ring_bytes = (ring_bytes + (2u << 20) - 1) / (2u << 20) * (2u << 20);\n"
         "    w->ring = aligned_alloc(2u << 20, ring_bytes);\n"
         "    if (w->ring != NULL) madvise(w->ring, ring_bytes, MADV_HUGEPAGE);\n")]
ONE_LINE_HOT = [(INCLUDE, INCLUDE + "static _Alignas(64) double g_scratch[8];\n"),
                (COPY, "    (void)row;\n    __builtin_memcpy(g_scratch, src, 64);\n"
                       "    __asm__ volatile(\"\" : : \"r\"(g_scratch) : \"memory\");\n")]
# the whole row copied into one scratch row that every call stores to (so always in the
# step core's L1): what moving the row's bytes costs without any memory the call has not
# just touched (a measurement: nothing is logged)
HOT_ROW = [(INCLUDE, INCLUDE + "static _Alignas(64) double g_scratch[64];\n"),
           (COPY, "    (void)row;\n    for (int k = 0; k < w->stride; k += 8)\n"
                  "        __builtin_memcpy(g_scratch + k, src + k, 64);\n"
                  "    __asm__ volatile(\"\" : : \"r\"(g_scratch) : \"memory\");\n")]
# 64-byte AVX-512 loads and stores (one store per cache line), chosen at run time
AVX512_COPY = [(INCLUDE, INCLUDE + "#include <immintrin.h>\n"
                "__attribute__((target(\"avx512f\"))) static void copy_lines_avx512(double *dst, const double *src, int n)\n"
                "{\n    for (int k = 0; k < n; k += 8)\n        _mm512_store_pd(dst + k, _mm512_loadu_pd(src + k));\n}\n"
                "static int g_avx512 = -1;\n"),
               (COPY, "    if (__builtin_expect(g_avx512 < 0, 0))\n        g_avx512 = __builtin_cpu_supports(\"avx512f\");\n"
                      "    if (g_avx512)\n        copy_lines_avx512(row, src, w->stride);\n    else\n" + COPY.replace("    ", "        ", 1)
                      .replace("\n        __builtin", "\n            __builtin"))]
# the slot range converted to float32 (8 per AVX-512 instruction; half the bytes, 4 lines
# instead of 7); the writer prints the float32 values (a measurement: the log loses digits)
F32_RANGE = [(INCLUDE, INCLUDE + "#include <immintrin.h>\n"
              "__attribute__((target(\"avx512f\"))) static void copy_f32(float *dst, const double *src, int n)\n"
              "{\n    for (int k = 0; k < n; k += 8)\n        _mm256_store_ps(dst + k, _mm512_cvtpd_ps(_mm512_loadu_pd(src + k)));\n}\n"),
             (COPY, "    copy_f32((float *)row, src, w->stride * 2);\n"),
             ("    w->stride = w->size >= 1 && w->size <= info->n_state ? (w->size + 7) / 8 * 8 : 0;",
              "    w->stride = w->size >= 1 && w->size <= info->n_state ? (w->size + 15) / 16 * 8 : 0;"),
             ("                p = put_number(p, row[w->cols[k]]);",
              "                p = put_number(p, (double)((const float *)row)[w->cols[k]]);")]
F32_COLUMNS = [(COPY, "    { float *f = (float *)row;\n"
                      "      for (int k = 0; k < w->ncols; k++) f[k] = (float)src[w->cols[k]]; }\n"),
               ("    w->stride = (w->size + 7) / 8 * 8;", "    w->stride = (w->ncols + 15) / 16 * 8;"),
               ("                p = put_number(p, row[w->cols[k]]);",
                "                p = put_number(p, (double)((const float *)row)[k]);")]


def variants(shim: str) -> dict[str, tuple[str, list[tuple[str, str]]]]:
    """name -> (description, [(old, new), ...]) applied to the shim's text."""
    return {
        "shipped": ("adaptive writer wait, the row's cache lines copied inline", []),
        "memcpy": ("memcpy of the logged slot range (the copy before this change)",
                   [(COPY, "    memcpy(row, src, sizeof(double) * (size_t)w->size);\n")]),
        "writer_every_ms": ("the writer wakes every millisecond (the wait before this change)",
                            [(WAIT, "        log_writer_wait(w, tail, 1000000L);\n")]),
        "no_copy": ("the row is not copied (the head is still published): the bookkeeping alone",
                    [(COPY, "    (void)row; (void)src;\n")]),
        "no_log_row": ("log_row never called (A/A: both turbines do the same work)", [(LOG_CALL, "        (void)0;\n")]),
        "one_line": ("only the row's first cache line copied: is the cost per line?",
                     [(COPY, "    __builtin_memcpy(row, src, 64);\n")]),
        "prefetchw_next": ("the next row's lines prefetched for writing after the copy",
                           [(PUBLISH, PUBLISH + PREFETCHW_NEXT)]),
        "deferred": ("the row copied at the start of the next call, before its step", DEFERRED),
        "float32_columns": ("the logged columns only, as float32 (3 cache lines instead of 7)", F32_COLUMNS),
        "non_temporal": ("the row written with non-temporal stores and an sfence before the head", NT_COPY),
        "writer_idle": ("the writer consumes rows without reading or formatting them (a measurement)",
                        [(FORMAT, "            for (int k = 0; k < 0; k++) {\n")]),
        "ring_256": ("a ring of 256 rows (112 KiB, stays in L2) instead of 4096",
                     [("#define LOG_RING_ROWS 4096 ", "#define LOG_RING_ROWS 256 ")]),
        "prefetchw_this": ("the row's lines prefetched for writing before the step",
                           [(STEP, PREFETCHW_THIS + STEP)]),
        "loads_8": ("each slot loaded on its own (8 bytes), pairs stored as 16 bytes", LOADS_8),
        "one_line_hot": ("the row's first line copied into one scratch line, the same every call and never read "
                         "(a measurement)", ONE_LINE_HOT),
        "staged_8": ("rows staged in a hot buffer, moved to the ring 8 at a time", STAGED),
        "huge_pages": ("the ring on a transparent huge page (madvise)", HUGE),
        "writer_wait_50ms": ("the writer always waits 50 ms (the ring holds 186 ms of this bench's rows)",
                             [(WAIT, "        log_writer_wait(w, tail, 50000000L);\n")]),
        "hot_row": ("the whole row copied into one scratch row, the same every call (a measurement)", HOT_ROW),
        "avx512_copy": ("64-byte AVX-512 loads and stores, one store per cache line", AVX512_COPY),
        "f32_range": ("the slot range as float32, 4 lines instead of 7 (a measurement: the log loses digits)",
                      F32_RANGE),
        "touch_next": ("the next row's lines written once (a store, not a hint) after the copy",
                       [(PUBLISH, PUBLISH + TOUCH_NEXT)]),
    }


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--calls", type=int, default=100_000)
    ap.add_argument("--pace-ns", type=int, default=20_000)
    ap.add_argument("--block", type=int, default=1, help="calls of one turbine before the other's (host `block`)")
    ap.add_argument("--before", metavar="REV", help="also the shim of this git revision (variant 'before')")
    ap.add_argument("--only", nargs="+", metavar="VARIANT", help="these variants only")
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    shim = shim_source_path().read_text()
    work = Path(tempfile.mkdtemp(prefix="bench_log_variants_"))
    libraries = {}
    table = variants(shim)
    if args.only:
        table = {name: table[name] for name in args.only}
    if args.before:
        before = subprocess.run(["git", "-C", str(ROOT), "show", f"{args.before}:csrc/discon_shim.c"],
                                capture_output=True, text=True, check=True).stdout
        table["before"] = (f"the shim of {args.before}", [(shim, before)])
    for name, (_, edits) in table.items():
        text = shim
        for old, new in edits:
            if text.count(old) != 1:  # a second match would be edited too, silently
                raise SystemExit(f"variant {name}: the shim contains {old!r} {text.count(old)} times, not once")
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
                                f"block {args.block}", f"time {args.calls} 0.0125 {args.pace_ns} 0 1",
                                "step -1"]) + "\n"
            run = run_host(host, library, script, work, env=dict(os.environ, DISCON_PY_STEP="compiled"),
                           name=f"{name}{r}", timeout=3600)
            if run.returncode != 0 or not run.timings:
                raise SystemExit(f"{name}: host failed: {run.stderr[-2000:]}")
            t0, t1 = timing(run, 0), timing(run, 1)
            extra[name].append({"mean": t1["mean"] - t0["mean"], "mean99": t1["mean99"] - t0["mean99"],
                                "p50": t1["p50"] - t0["p50"], "unlogged": t0["mean"]})
    lines = [
        "",
        "## DISCON library: what a log row costs, variants of the shim's log path (bench/bench_log_variants.py)",
        "",
        f"Command: `.venv/bin/python bench/bench_log_variants.py --repeats {args.repeats} --calls {args.calls}"
        f"{f' --block {args.block}' if args.block != 1 else ''}{f' --before {args.before}' if args.before else ''}"
        f"{' --only ' + ' '.join(args.only) if args.only else ''}{' --write' if args.write else ''}`",
        f"Machine: {os.cpu_count()} cores, {platform.system()} {platform.release()}, Python "
        f"{platform.python_version()}; load average {load_before} at the start, {load_average()} at the end; "
        f"{time.time() - started:.0f} s. {args.calls:,} calls per turbine, a turbine logging every step and one "
        f"without a log round robin, {args.pace_ns / 1000:g} us busy-wait; the variants alternate in each of "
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
