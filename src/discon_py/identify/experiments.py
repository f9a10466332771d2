"""The short OpenFAST experiments that identify a floating model's dynamics.

Every experiment is the user's deck with a few settings changed (aero, inflow and servo off, some ElastoDyn
degrees of freedom held, an initial offset, a line length; or the model's own controller in steady wind),
written by openfast-io and run by OpenFAST.  Its result is kept in the shared result cache
(:mod:`discon_py.openfast.result_cache`) under a key of everything that changes it: the whole deck as
openfast-io holds it with the bytes of every file it names, the experiment's name, the controller (for the
steady-wind runs: ROSCO's library and its DISCON.IN with the files it names) and the OpenFAST executable, so
a stale entry is never read.  A run that fails raises :class:`IdentificationError` naming the experiment and
OpenFAST's first error, and leaves nothing in the cache.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

#: ElastoDyn's six platform degrees of freedom
PLATFORM_DOFS = ("PtfmSgDOF", "PtfmSwDOF", "PtfmHvDOF", "PtfmRDOF", "PtfmPDOF", "PtfmYDOF")
#: the structure's flexibility the built-in plant does not have (blades, the tower's second modes)
RIGID_STRUCTURE = ("FlapDOF1", "FlapDOF2", "EdgeDOF", "TwFADOF2", "TwSSDOF1", "TwSSDOF2")
#: the drivetrain and everything but the platform held: the mooring's quasi-static loads
HELD_ALL = PLATFORM_DOFS + ("TwFADOF1", "GenDOF", "DrTrDOF") + RIGID_STRUCTURE


class IdentificationError(RuntimeError):
    """An identification run failed, or a fit's residual is too large; names the run or fit."""


@dataclass
class Runner:
    """Runs experiments on one model, with the result cache folder ``cache`` and the OpenFAST ``exe``."""

    deck: object  # discon_py.openfast.deck.Deck: the user's model, never written to
    cache: Path
    exe: Path
    on_run: Callable[[str, bool], None] | None = None  # (experiment, reused)

    def run(self, name: str, change: Callable[[dict], None], channels: dict[str, tuple[str, ...]],
            tmax: float, controller=None) -> tuple[object, dict]:
        """The output (openfast.output reader) of experiment ``name``: the deck with ``change`` applied, the
        ``channels`` {module: names} written, ``tmax`` seconds, ``controller`` (a ControllerSetup, for a run
        that flies one); and a record of the run for provenance."""
        from ..openfast import result_cache
        from ..openfast.deck import Deck
        from ..openfast.output import read_output
        from ..openfast.run import OpenFASTError, run_openfast
        vt = copy.deepcopy(self.deck.fst_vt)
        vt["Fst"].update(TMax=float(tmax), OutFileFmt=2, DT_Out="default", TStart=0.0,
                         SttsTime=max(1.0, float(tmax) / 10.0))
        for module in ("ElastoDyn", "AeroDyn"):
            if "BldNd_BladesOut" in vt.get(module, {}):
                vt[module]["BldNd_BladesOut"] = 0
        moordyn = vt["outlist"].get("MoorDyn", {})
        for bad in ("fx", "fy", "fz"):  # MoorDyn 2.3 rejects them
            moordyn.pop(bad, None)
        change(vt)
        for module, names in channels.items():
            outlist = vt["outlist"].setdefault(module, {})
            for n in names:
                outlist[n] = True
        deck = Deck(vt, self.deck.source)
        inputs = {"what": f"discon-py identify: {name}", "deck": result_cache.deck_inputs(deck, name),
                  "controller": result_cache.controller_inputs(controller) if controller is not None else None,
                  "openfast": result_cache.executable_fingerprint(self.exe)}
        made = []

        def produce(folder: Path) -> None:
            made.append(True)
            fst = deck.write(folder, name)
            try:
                run_openfast(fst, self.exe, progress=False, tmax=tmax)
            except OpenFASTError as e:
                raise IdentificationError(f"identification run {name!r} of {self.deck.source} failed: "
                                          f"{e}") from None

        folder = result_cache.cached_run(inputs, produce, result_cache.ResultCache(self.cache))
        if self.on_run:
            self.on_run(name, not made)
        return read_output(folder / f"{name}.outb"), {"run": name, "key": result_cache.key_of(inputs),
                                                       "tmax": float(tmax), "reused": not made}


def channel(out, name: str) -> np.ndarray:
    """An output channel in SI by its name as requested (MoorDyn writes its names in capitals)."""
    return out.si(name if name in out else name.upper())


# ------------------------------------------------------------------ the experiments
def _quiet(vt: dict) -> None:
    """Still air, still water, no controller: the structure and the mooring alone."""
    vt["Fst"].update(CompAero=0, CompInflow=0, CompServo=0)
    if "SeaState" in vt:
        vt["SeaState"]["WaveMod"] = 0
        vt["SeaState"]["CurrMod"] = 0
    ed = vt["ElastoDyn"]
    ed["RotSpeed"] = 0.0
    for k in ("PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw", "TTDspFA", "TTDspSS"):
        if k in ed:
            ed[k] = 0.0


def fairlead_points(fst_vt: dict) -> list[int]:
    """MoorDyn's points attached to the vessel (the fairleads)."""
    md = fst_vt["MoorDyn"]
    return [int(p) for p, a in zip(md["Point_ID"], md["Attachment"]) if str(a).lower() in ("vessel", "body1")]


def held_mooring_loads(runner: Runner, surge: float, pitch: float, line: int = 0, lengthening: float = 0.0,
                       tmax: float = 1.0) -> tuple[dict[int, tuple[float, float, float, float]], dict]:
    """{fairlead point: (F_x, F_z, x, z)} of MoorDyn's forces on the platform held at ``surge`` [m] and
    ``pitch`` [rad] (everything held, still air and water) at the end of a ``tmax`` run; ``line`` > 0 has its
    unstretched length changed by ``lengthening`` [m].  And the run's record."""
    points = fairlead_points(runner.deck.fst_vt)
    names = tuple(f"Con{p}{q}" for p in points for q in ("fx", "fz", "px", "pz"))

    def change(vt):
        _quiet(vt)
        ed = vt["ElastoDyn"]
        for k in HELD_ALL:
            if k in ed:
                ed[k] = False
        ed["PtfmSurge"], ed["PtfmPitch"] = float(surge), math.degrees(pitch)
        if line:
            vt["MoorDyn"]["UnstrLen"][line - 1] += float(lengthening)
        for k in list(vt["outlist"].get("MoorDyn", {})):
            vt["outlist"]["MoorDyn"][k] = False

    tag = f"held_s{surge:+.3f}_p{math.degrees(pitch):+.3f}" + (f"_L{line}{lengthening:+.3f}" if line else "")
    out, record = runner.run(tag.replace("+", "p").replace("-", "m").replace(".", "_"), change,
                             {"MoorDyn": names}, tmax)
    loads = {p: tuple(float(channel(out, f"Con{p}{q}")[-1]) for q in ("fx", "fz", "px", "pz")) for p in points}
    return loads, record


def free_decay(runner: Runner, kind: str, offset: float, tmax: float) -> tuple[np.ndarray, np.ndarray, dict]:
    """(time, motion, record) of a free decay in still air and water from ``offset``: ``kind`` "pitch"
    (PtfmPitch [rad], from ``offset`` rad), "surge" (PtfmSurge [m]) or "tower" (TTDspFA [m], the platform
    held, the fixed-base tower mode); the rotor parked, the blades and the tower's other modes rigid."""
    name = {"pitch": "PtfmPitch", "surge": "PtfmSurge", "tower": "TTDspFA"}[kind]

    def change(vt):
        _quiet(vt)
        ed = vt["ElastoDyn"]
        for k in RIGID_STRUCTURE + ("GenDOF", "DrTrDOF"):
            if k in ed:
                ed[k] = False
        if kind == "tower":
            for k in PLATFORM_DOFS:
                ed[k] = False
            ed["TTDspFA"] = float(offset)
        elif kind == "pitch":
            ed["PtfmPitch"] = math.degrees(offset)
        else:
            ed["PtfmSurge"] = float(offset)

    out, record = runner.run(f"decay_{kind}", change, {"ElastoDyn": ("PtfmPitch", "PtfmSurge", "TTDspFA")}, tmax)
    t = np.asarray(out.si("Time"), float)
    y = np.asarray(channel(out, name), float)
    return t, y, dict(record, channel=name, offset=float(offset))


#: what a steady-wind run records: {module: channels}
STEADY_CHANNELS = {"ElastoDyn": ("LSSTipMys", "RotSpeed", "BldPitch1", "PtfmPitch", "PtfmSurge"),
                   "AeroDyn": ("RtFldFxh", "RtVAvgxh")}


def steady_wind(runner: Runner, controller, speed: float, exponent: float, tmax: float, transient: float,
                initial) -> tuple[dict[str, float], dict]:
    """The means after ``transient`` of a run of ``tmax`` s in steady wind of ``speed`` at the hub with the
    power-law shear ``exponent``, still water, the model's own controller ``controller`` (a
    :class:`~discon_py.openfast.controllers.ControllerSetup`) from the conditions ``initial``: the shaft-tip
    tilt moment LSSTipMys, the rotor's thrust and disc-averaged wind, rotor speed, blade pitch, platform
    pitch and surge (SI)."""
    from ..openfast.deck import Deck

    def change(vt):
        deck = Deck(vt, runner.deck.source)
        deck.configure(controller, tmax, initial)
        deck.set_steady_wind(speed)
        vt["InflowWind"]["PLExp"] = float(exponent)
        if "SeaState" in vt:
            vt["SeaState"]["WaveMod"] = 0
            vt["SeaState"]["CurrMod"] = 0

    tag = f"steady_{speed:.3f}ms_shear{exponent:.3f}".replace(".", "_")
    out, record = runner.run(tag, change, STEADY_CHANNELS, tmax, controller)
    keep = np.asarray(out.si("Time")) >= transient - 1e-9
    if not np.any(keep):
        raise IdentificationError(f"identification run {tag!r}: no output after {transient:g} s")
    means = {name: float(np.mean(channel(out, name)[keep])) for names in STEADY_CHANNELS.values() for name in names}
    return means, dict(record, wind_speed=float(speed), shear_exponent=float(exponent))


def run_all(calls: list[Callable[[], object]], workers: int) -> list:
    """The results of ``calls`` (independent experiments), ``workers`` of them running at once (each an
    OpenFAST process); the first failure is raised once all have ended."""
    from concurrent.futures import ThreadPoolExecutor
    if workers <= 1 or len(calls) <= 1:
        return [c() for c in calls]
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(c) for c in calls]
        return [f.result() for f in futures]
