"""CMA-ES over the design variables (:mod:`.space`) on the built-in simulator, deterministic.

Why CMA-ES (the ``cma`` package, N. Hansen's reference implementation): the figure of merit is a
simulation over turbulent cases, so it has no gradient and is rugged at the scale of one gust; there are
six to eight bounded, differently scaled variables; and the population of one generation runs in
parallel.  CMA-ES is the standard derivative-free method for that regime; it is given the variables
scaled to [0, 1] of their bounds, a fixed seed and a fixed budget, so the same command gives the same
file.  (scipy's Nelder-Mead is serial and stalls on such surfaces; Bayesian optimisers (optuna) cost more
per point than a simulation here.)

The compensation mode (through blade pitch, through generator torque with the saturation rule, or dual,
eq:m_tau) is a discrete choice made after the search: the best point is flown with each other mode
(:data:`.space.COMPENSATION_ALTERNATIVES`) and the mode of the lowest J is kept (the point itself is
searched with the base's mode, pitch).

Each candidate is tuned and flown on every training case in a worker process; the reference for J is the
model's ROSCO on the same cases (:mod:`.rosco_reference`) when given, otherwise the start point (then with
no margin: the start's own figures are the bounds).
"""
from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import objective as obj
from . import space

#: CMA-ES: the initial step in units of each variable's range
SIGMA0 = 0.25
#: the seed of CMA-ES's sampler
SEED = 20261225

_worker: dict[str, Any] = {}  # the worker process's parameter set and winds (set once by _start_worker)


def _start_worker(ruled_path: str, base_dir: str, training: obj.TrainingCases) -> None:
    from ..params import parameter_file
    from ..sim.wind import for_turbine
    ruled = parameter_file.load(ruled_path)
    _worker["ruled"] = ruled
    _worker["training"] = training
    _worker["winds"] = {(v, s): for_turbine(ruled, v, s, training.duration, turbulence_class=training.turbulence_class)
                        for v, s in training.cases()}


def _evaluate_in_worker(task: tuple[dict[str, float], dict[str, Any]]) -> list[dict[str, float]]:
    """The per-case figures of the controller at ``point`` on the ruled base with ``overrides`` applied."""
    from ..errors import ParameterError, TuningError
    from ..sim.simulator import simulate
    point, overrides = task
    ruled, training = _worker["ruled"], _worker["training"]
    try:
        ps = space.controller(ruled.replace(**overrides) if overrides else ruled, point)
    except (TuningError, ParameterError) as e:
        return [{"wind_speed": v, "seed": s, "failed": 1.0, "error": str(e)} for v, s in training.cases()]
    rated = float(ps.values["rated_rotor_speed"]) * float(ps.values["gearbox_ratio"])
    out = []
    for v, s in training.cases():
        ts = simulate(ps, _worker["winds"][(v, s)], training.duration)
        figures = obj.case_figures(ts, rated, training.discard, float(ps.values["gearbox_ratio"]))
        out.append({"wind_speed": v, "seed": s, **figures})
    return out


@dataclass
class Result:
    variables: tuple[space.Variable, ...]
    best_point: dict[str, float]
    best_merit: float
    best: obj.Evaluation
    reference: obj.Evaluation
    start: obj.Evaluation
    reference_name: str = "start"
    objective: obj.Objective | None = None
    compensation: str = "pitch"
    alternatives: list[dict[str, Any]] = field(default_factory=list)
    trace: list[dict[str, Any]] = field(default_factory=list)
    evaluations: int = 0


def optimise(ruled, ruled_path: str, training: obj.TrainingCases, objective: obj.Objective,
             evaluations: int = 200, workers: int | None = None,
             progress: Callable[[int, int, float], None] | None = None,
             reference_cases: list[dict] | None = None, choose_compensation: bool = True) -> Result:
    """Run CMA-ES from the variables' starts for ``evaluations`` candidates (whole generations), measured
    against ``reference_cases`` (ROSCO's per-case figures on the training cases) or the start; with
    ``choose_compensation`` the best point is then flown with the other compensation modes (module docstring)."""
    import cma
    names = space.variables(ruled)
    start = np.array([var.unit(var.start) for var in names])
    workers = max(1, int(workers or os.cpu_count() or 1))
    trace: list[dict[str, Any]] = []
    with ProcessPoolExecutor(workers, initializer=_start_worker,
                             initargs=(ruled_path, str(ruled.base_dir), training)) as pool:
        def evaluate_points(points, overrides=None):
            return [obj.aggregate(cases, training.speeds, objective)
                    for cases in pool.map(_evaluate_in_worker, [(p, overrides or {}) for p in points])]

        def evaluate(units_list):
            points = [space.point_of(names, u) for u in units_list]
            return points, evaluate_points(points)
        _, (first,) = evaluate([start])
        if first.failed:
            bad = [c for c in first.cases if c.get("failed")]
            raise RuntimeError(f"the start design fails on the built-in simulator at {bad[0]['wind_speed']:g} m/s, "
                               f"seed {bad[0]['seed']}: {bad[0].get('error', 'a fault or a non-finite state')}")
        reference, reference_name = first, "start"
        if reference_cases is not None:
            reference = obj.aggregate(reference_cases, training.speeds, objective)
            reference_name = "rosco"
            if reference.failed:
                bad = [c for c in reference_cases if c.get("failed")]
                raise RuntimeError(f"the reference (ROSCO) fails on the built-in simulator at "
                                   f"{bad[0]['wind_speed']:g} m/s, seed {bad[0]['seed']}: {bad[0].get('error', '')}")
        else:  # a bound held inside the start's own figures would only shift J: no margin against the start
            objective = dataclasses.replace(objective, margin=0.0)
        best_merit, best_point, best = obj.merit(first, reference, objective), space.point_of(names, start), first
        es = cma.CMAEvolutionStrategy(start.tolist(), SIGMA0, {"bounds": [0.0, 1.0], "seed": SEED, "verbose": -9,
                                                               "maxfevals": evaluations})
        done = 1
        while not es.stop() and done < evaluations:
            units = es.ask()
            points, evs = evaluate(units)
            merits = [obj.merit(e, reference, objective) for e in evs]
            es.tell(units, merits)
            done += len(units)
            k = int(np.argmin(merits))
            if merits[k] < best_merit:
                best_merit, best_point, best = merits[k], points[k], evs[k]
            trace.append({"generation": len(trace) + 1, "evaluations": done, "best_merit": float(min(merits)),
                          "median_merit": float(np.median(merits)), "sigma": float(es.sigma),
                          "best_so_far": float(best_merit)})
            if progress is not None:
                progress(done, evaluations, best_merit)
        compensation, alternatives = ruled.values["compensation"], []
        for mode in space.COMPENSATION_ALTERNATIVES if choose_compensation else ():
            if mode == compensation:
                continue
            (alt,) = evaluate_points([best_point], {"compensation": mode})
            j = obj.merit(alt, reference, objective)
            alternatives.append({"compensation": mode, "merit": j, "figures": alt.figures(), "bins": alt.bins})
            if j < best_merit:
                best_merit, best, compensation = j, alt, mode
    return Result(names, best_point, best_merit, best, reference, first, reference_name, objective, compensation,
                  alternatives, trace, done)
