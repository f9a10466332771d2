"""The model's own ROSCO, flown on the built-in simulator over the training winds: the design's reference.

The issue a design answers is to beat the model's ROSCO, so the objective (:mod:`.objective`) measures a
candidate against ROSCO on the same training winds and the same identified plant: ROSCO's
``libdiscon.so`` with the model's DISCON.IN is stepped through the simulator's callback path, every
controller step, as a Bladed host would (every input signal in its avrSWAP record, the blade pitch also
in records 33 and 34, the number of blades in record 61; pitch from record 45, torque from 47).  ROSCO is a reference to compare against: none of its
numbers enters the design.

ROSCO keeps its state in Fortran SAVE variables and refuses a second initialisation in one process, so
each case runs in its own subprocess (this module run as a script) in a temporary folder.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ..rosco.discon_in import write_copy
from . import objective as obj

#: seconds a reference case may take before it is reported as failed
TIMEOUT = 600.0


def case(plant_path: str, discon_in: str, library: str, speed: float, seed: int,
         training: obj.TrainingCases) -> dict:
    """One training case flown with ROSCO, in a fresh subprocess; its :func:`.objective.case_figures`."""
    request = {"plant": str(Path(plant_path).resolve()), "discon_in": str(Path(discon_in).resolve()),
               "library": str(Path(library).resolve()), "speed": speed,
               "seed": seed, "training": training.to_dict()}
    with tempfile.TemporaryDirectory(prefix="discon_py-rosco-") as work:
        result = Path(work) / "result.json"
        request["result"] = str(result)
        # without ROSCO's debug files (LoggingLevel 2 writes some 40 MB per 100 s, most of a case's time)
        request["discon_in"] = str(write_copy(request["discon_in"], Path(work) / "DISCON.IN", {"LoggingLevel": "0"}))
        proc = subprocess.run([sys.executable, "-m", __name__, json.dumps(request)], cwd=work,
                              capture_output=True, text=True, timeout=TIMEOUT)
        if proc.returncode != 0 or not result.is_file():
            tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
            return {"wind_speed": speed, "seed": seed, "failed": 1.0,
                    "error": f"ROSCO on the built-in simulator failed (exit {proc.returncode}): {' | '.join(tail)}"}
        return json.loads(result.read_text())


def evaluate(plant_path, discon_in, library, training: obj.TrainingCases, workers: int = 2) -> list[dict]:
    """Every training case with ROSCO (``workers`` subprocesses at a time), in the cases' order."""
    with ThreadPoolExecutor(max(1, int(workers))) as pool:
        return list(pool.map(lambda c: case(plant_path, discon_in, library, c[0], c[1], training),
                             training.cases()))


def _run(request: dict) -> None:
    import numpy as np

    from ..harness.library import RECORDS, Library
    from ..law.signals import INPUTS, N_OUTPUTS, I, O
    from ..params.parameter_file import load
    from ..sim.simulator import simulate
    from ..sim.wind import for_turbine
    t = request["training"]
    training = obj.TrainingCases(tuple(t["speeds"]), tuple(t["seeds"]), t["duration"], t["discard"],
                                 t["turbulence_class"])
    plant = load(request["plant"])
    wind = for_turbine(plant, request["speed"], request["seed"], training.duration,
                       turbulence_class=training.turbulence_class)
    library = Library(request["library"])
    swap = np.zeros(RECORDS, dtype=np.float32)
    swap[128] = RECORDS
    swap[60] = 3  # record 61: the number of blades, as OpenFAST writes it (ROSCO loops over them)
    swap[27] = 1  # record 28: individual pitch available (ROSCO refuses IPC without it)
    records = np.array([s.record - 1 for s in INPUTS if s.record], dtype=np.intp)
    signals = np.array([k for k, s in enumerate(INPUTS) if s.record], dtype=np.intp)
    outname = os.path.join(os.getcwd(), "rosco.SrvD")
    outputs = np.zeros(N_OUTPUTS)
    started = [False]

    def step(inputs: np.ndarray) -> np.ndarray:
        swap[records] = inputs[signals]
        swap[32] = swap[33] = inputs[I.blade_pitch]  # records 33, 34: blades 2 and 3
        fail, message = library.call(swap, 1 if started[0] else 0, request["discon_in"], outname)
        started[0] = True
        if fail < 0:
            raise RuntimeError(f"ROSCO refused the call: {message.strip()}")
        outputs[O.pitch_command] = swap[44]   # record 45
        outputs[O.torque_command] = swap[46]  # record 47
        return outputs
    ts = simulate(plant, wind, training.duration, step_fn=step)
    rated = float(plant.values["rated_rotor_speed"]) * float(plant.values["gearbox_ratio"])
    figures = obj.case_figures(ts, rated, training.discard, float(plant.values["gearbox_ratio"]))
    Path(request["result"]).write_text(json.dumps({"wind_speed": request["speed"], "seed": request["seed"],
                                                   **figures}))


if __name__ == "__main__":
    _run(json.loads(sys.argv[1]))
