"""Python API: one turbine's controller, stepped with named signals.

>>> from discon_py.harness.controller import Controller
>>> c = Controller("params/usflowt.yaml")
>>> out = c.step(time=0.0, dt=0.01, generator_speed=50.25, blade_pitch=0.1)
>>> out["pitch_command"], out["torque_command"], out["fault"]

Inputs not given keep their previous value (initially 0).  ``step`` returns a
dict of every output signal (:data:`discon_py.law.signals.OUTPUTS`) plus
``fault`` (a :class:`~discon_py.law.faults.Fault`) and ``fault_input`` (the name
of the offending input, or ``None``).  Harnesses and the simulator that need
speed call :func:`discon_py.law.step.step` on :attr:`record` and :attr:`state`
directly, or :meth:`step_arrays`.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..law import step as law
from ..law.faults import Fault
from ..law.signals import INPUTS, N_INPUTS, N_OUTPUTS, OUTPUTS, O
from ..law.state import S, new_state
from ..params.parameter_file import ParameterSet, load

_INPUT_NAMES = {s.name: k for k, s in enumerate(INPUTS)}


class Controller:
    """The per-step law with its own parameter record and state."""

    def __init__(self, params: ParameterSet | str | os.PathLike | np.ndarray):
        if isinstance(params, (str, os.PathLike, Path)):
            params = load(params)
        if isinstance(params, ParameterSet):
            self.parameters: ParameterSet | None = params
            self.record = params.record()
        else:
            self.parameters = None
            self.record = np.ascontiguousarray(params, dtype=np.float64)
        self.state = new_state()
        self.inputs = np.zeros(N_INPUTS)
        # the law keeps its last outputs in the state: step into that very slice
        self.outputs = self.state[S.outputs:S.outputs + N_OUTPUTS]

    def reset(self) -> None:
        """Forget all state: the next step initialises again."""
        self.state[:] = new_state()
        self.inputs[:] = 0.0

    def step_arrays(self, inputs: np.ndarray, outputs: np.ndarray) -> int:
        """Step with raw input/output vectors (see :mod:`discon_py.law.signals`)."""
        return int(law.step(self.record, self.state, inputs, outputs))

    def step(self, **signals: float) -> dict:
        for name, v in signals.items():
            try:
                self.inputs[_INPUT_NAMES[name]] = v
            except KeyError:
                raise TypeError(f"unknown input signal {name!r}; known: {', '.join(_INPUT_NAMES)}") from None
        fault = law.step(self.record, self.state, self.inputs, self.outputs)
        out = {s.name: float(self.outputs[k]) for k, s in enumerate(OUTPUTS)}
        out["fault"] = Fault(int(fault))
        which = int(self.outputs[O.fault_input])
        out["fault_input"] = INPUTS[which].name if fault != 0 and 0 <= which < N_INPUTS else None
        return out
