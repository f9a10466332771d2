"""The DISCON library loaded into this (Python) process with the cffi harness.

Loaded by a process that already runs Python, the library attaches to the
running interpreter.  Only well-formed inputs here: hostile ones go through
the C host in a subprocess (test_library_hostile.py).
"""
from __future__ import annotations

import threading

import numpy as np
import pytest
from library_support import (
    INPUT_NAMES,
    controller_commands,
    full_features,
    input_sequence,
    load_params,
    watch_line,
    write_parameters,
)

from discon_py.discon.build import build_library
from discon_py.harness.library import Library, LibraryTurbine

DT = 0.02


@pytest.fixture(scope="module")
def library():
    return Library(build_library())


def run_turbine(turbine: LibraryTurbine, seq, names, n):
    rows, fails = [], []
    for j in range(n):
        out = turbine.step(**{k: float(seq[k][j]) for k in INPUT_NAMES})
        rows.append([out[name] for name in names])
        fails.append(out["fail"])
    return np.asarray(rows, dtype=np.float32), fails


def test_in_process_turbine_matches_the_controller(library, tmp_path):
    ps = full_features(load_params("usflowt"), cable_first_channel=2)
    path = write_parameters(ps, tmp_path / "p.yaml")
    seq = input_sequence(ps, 200, DT, seed=21)
    _, names = watch_line(ps)
    wt = LibraryTurbine(library, path, tmp_path / "H1")
    got, fails = run_turbine(wt, seq, names, 200)
    expected, _ = controller_commands(ps, seq, names)
    assert fails == [0] * 200
    assert np.array_equal(got, expected)
    assert wt.close() == (0, "")
    fail, msg = wt.call(1)
    assert fail == -1 and "before the turbine" in msg


def test_in_process_threads_step_their_own_turbines(library, tmp_path):
    variants = [full_features(load_params("usflowt"), ki=[-0.002 * (k + 1), -0.001, -0.0005]) for k in range(2)]
    paths = [write_parameters(ps, tmp_path / f"t{k}.yaml") for k, ps in enumerate(variants)]
    n = 300
    seqs = [input_sequence(ps, n, DT, seed=30 + k) for k, ps in enumerate(variants)]
    _, names = watch_line(variants[0])
    results = {}

    def work(k):
        wt = LibraryTurbine(library, paths[k], tmp_path / f"thread{k}")
        results[k] = run_turbine(wt, seqs[k], names, n)
        wt.close()

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(2):
        expected, _ = controller_commands(variants[k], seqs[k], names)
        got, fails = results[k]
        assert fails == [0] * n
        assert np.array_equal(got, expected), f"turbine {k}"
    assert not np.array_equal(results[0][0], results[1][0])


def test_checkpoint_and_restart_in_process(library, tmp_path):
    ps = full_features(load_params("usflowt"))
    path = write_parameters(ps, tmp_path / "c.yaml")
    n, k = 160, 80
    seq = input_sequence(ps, n, DT, seed=40)
    _, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    wt = LibraryTurbine(library, path, tmp_path / "CK")
    got, _ = run_turbine(wt, {key: v[:k] for key, v in seq.items()}, names, k)
    assert wt.checkpoint() == (0, "")
    assert (tmp_path / "CK.discon_py.chkp").exists()
    run_turbine(wt, {key: v[k:] for key, v in seq.items()}, names, 20)  # run ahead, then go back
    assert wt.restart() == (0, "")
    rest, fails = run_turbine(wt, {key: v[k:] for key, v in seq.items()}, names, n - k)
    assert fails == [0] * (n - k)
    assert np.array_equal(np.vstack([got, rest]), expected)
    wt.close()
