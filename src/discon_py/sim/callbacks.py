"""Controller callbacks for the simulator's callback path: ``step_fn(inputs) -> outputs``
over the compiled law, the Python :class:`~discon_py.harness.controller.Controller`,
or the built DISCON library (:class:`~discon_py.harness.library.LibraryTurbine`).
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Callable

import numpy as np

from ..law import step as law
from ..law.signals import INPUTS, N_OUTPUTS, OUTPUTS, O
from ..law.state import new_state
from ..params.parameter_file import ParameterSet


def law_step_fn(params: ParameterSet | np.ndarray) -> Callable[[np.ndarray], np.ndarray]:
    """A ``step_fn`` calling the compiled law from Python once per step (fresh state)."""
    record = params.record() if isinstance(params, ParameterSet) else np.asarray(params, dtype=np.float64)
    state = new_state()
    outputs = np.zeros(N_OUTPUTS)

    def step_fn(inputs):
        law.step(record, state, inputs, outputs)
        return outputs

    step_fn.state = state
    return step_fn


def controller_step_fn(controller) -> Callable[[np.ndarray], np.ndarray]:
    """A ``step_fn`` over :meth:`discon_py.harness.controller.Controller.step` (named signals, dict out).

    The slow, pure-Python-per-step reference path (one dict in, one dict out)."""
    names = [s.name for s in INPUTS]
    out_names = [s.name for s in OUTPUTS]
    outputs = np.zeros(N_OUTPUTS)

    def step_fn(inputs):
        result = controller.step(**{n: float(inputs[k]) for k, n in enumerate(names)})
        for k, n in enumerate(out_names):
            value = result[n]
            outputs[k] = float(value) if value is not None else -1.0
        outputs[O.fault] = int(result["fault"])
        return outputs

    return step_fn


def library_step_fn(turbine, params: ParameterSet) -> Callable[[np.ndarray], np.ndarray]:
    """A ``step_fn`` over a :class:`discon_py.harness.library.LibraryTurbine` (the built DISCON library).

    The named inputs go to their avrSWAP records (float32); the commands come
    back from the records the library writes: pitch, torque, the per-cable
    DeltaL and the ballast column forces F_i, turned back into the ballast
    moment ``M_b = -sum_i F_i x_i`` (x_i = r cos a_i the column's downwind arm,
    the inverse of :mod:`discon_py.law.blocks.ballast`'s least-norm allocation).  The
    fault column receives aviFAIL.  The library reports no compensation terms
    (those columns stay 0)."""
    names = [s.name for s in INPUTS]
    v = params.values
    n_cables = int(v["cable_count"])
    n_columns = int(v["ballast_columns"])
    arms = [v["ballast_column_radius"] * math.cos(v["ballast_first_azimuth"] + 2.0 * math.pi * i / n_columns)
            for i in range(n_columns)]
    outputs = np.zeros(N_OUTPUTS)

    def step_fn(inputs):
        out = turbine.step(**{n: float(inputs[k]) for k, n in enumerate(names)})
        outputs[O.pitch_command] = out["pitch_command"]
        outputs[O.torque_command] = out["torque_command"]
        for i in range(n_cables):
            outputs[O.cable_delta_length_1 + i] = out.get(f"cable_delta_length_{i + 1}", 0.0)
        outputs[O.ballast_moment] = -sum(out.get(f"ballast_force_{i + 1}", 0.0) * arms[i] for i in range(n_columns))
        outputs[O.fault] = out["fail"]
        return outputs

    return step_fn


def open_library_turbine(params: ParameterSet, workdir: str | os.PathLike, library=None):
    """Write ``params`` to ``workdir/params.yaml`` and open a LibraryTurbine on the built library for it."""
    from ..harness.library import Library, LibraryTurbine
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    path = workdir / "params.yaml"
    params.write(path, header="written by discon_py.sim.simulator for the DISCON library in the loop")
    return LibraryTurbine(library if library is not None else Library(), path, workdir / "sim")
