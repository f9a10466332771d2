"""The study's cases in OpenFAST: one (wind speed, seed) task flown in an OpenFAST model.

:func:`run_openfast_task` is the OpenFAST counterpart of the built-in
simulator's task (:func:`discon_py.study.runner.run_task` dispatches on the
task's ``simulator``): one TurbSim field per (wind speed, seed) (IEC NTM of
the study's turbulence class, cached by its inputs, so every controller of
the task and every later study flies the same wind), then per controller a
case folder ``<workdir>/<speed>ms_seed<seed>/<controller>/`` with a complete
copy of the controller's tuned parameters, the model's deck pointing
ServoDyn at the built library, ``TMax`` = the study's duration and initial
conditions from the tuning's operating point, OpenFAST run, its output read
and the study's own per-case metrics computed after the discarded transient
(:func:`discon_py.sim.metrics.case_metrics`).  Tasks are independent, so the
study's executors (process pool, Dask, MPI) run them as they run built-in
ones; a worker needs OpenFAST ($OPENFAST or PATH) and TurbSim.

The platform actuators are not flown here: a controller with the ballast or
the cable switched on is refused (:func:`check_controllers`), because the
model's ServoDyn would ignore their commands and the case would silently be
another controller's.
"""
from __future__ import annotations

import time
from pathlib import Path

from ..errors import StudyError

#: what a study in OpenFAST cannot fly yet, and why
PLATFORM_ACTUATORS = ("ballast_control", "cable_control")


def check_controllers(resolved: dict) -> None:
    """Refuse controllers that switch on a platform actuator (see the module docstring)."""
    bad = [name for name, ps in resolved.items() if any(bool(ps[k]) for k in PLATFORM_ACTUATORS)]
    if bad:
        raise StudyError(f"--simulator openfast flies no platform actuators yet (the model's ServoDyn would ignore "
                         f"the ballast and cable commands): leave out {', '.join(bad)}")


def run_openfast_task(task) -> tuple[list[dict], float]:
    """Fly the controllers of one (wind speed, seed) in the task's OpenFAST model; (rows, seconds)."""
    from ..openfast.case import WindSpec, resolve_wind, run_case
    from ..openfast.controllers import discon_py_controller
    from ..openfast.deck import Deck
    from ..openfast.discovery import find_openfast
    from ..tuning import variants

    start = time.perf_counter()
    openfast = find_openfast()
    model = Path(task.model)
    folder = Path(task.workdir) / f"{task.wind_speed:g}ms_seed{task.seed}"
    folder.mkdir(parents=True, exist_ok=True)
    wind = resolve_wind(WindSpec("turbulent", float(task.wind_speed), int(task.seed), task.turbulence_class),
                        Deck.read(model), task.duration, Path(task.workdir) / "turbsim")
    rows = []
    for (name, params), role in zip(task.controllers, task.roles):
        case_dir = folder / name
        case_dir.mkdir(parents=True, exist_ok=True)
        tuned = case_dir / "tuned.yaml"
        params.write(tuned, header=f"study controller {name}, tuned from {task.base.source}")
        setup = discon_py_controller(tuned, case_dir, log=True)  # the log gives the fault codes
        result = run_case(model, setup, wind, task.duration, case_dir, transient=task.discard, name=name,
                          progress=False, openfast=openfast)
        row = {"controller": name, "label": variants.label(name), "wind_speed": float(task.wind_speed),
               "seed": int(task.seed), "role": role, "ballast_mode": "none", "status": "ok"}
        row.update({k: v for k, v in result.metrics.items() if k != "speed_std_rpm"})
        rows.append(row)
    return rows, time.perf_counter() - start
