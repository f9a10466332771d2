"""IEC turbulence for OpenFAST through TurbSim, cached by its inputs.

:class:`TurbulenceSpec` is one full-field wind: IEC Kaimal (``IECKAI``),
normal turbulence model (``NTM``), IEC 61400-1 ed. 3, turbulence class
``A``/``B``/``C`` (or an intensity in percent), power-law shear 0.14, a 15 x 15
grid centred on the hub height, time step 0.05 s.  ``AnalysisTime`` is the
usable time plus :data:`ANALYSIS_MARGIN` (20 s): with ``AnalysisTime`` equal
to the usable time TurbSim shortens the field at high mean speeds (414 s
instead of 420 s at 20 m/s), which changes the whole random field.

The input file is written with openfast-io's ``TurbsimWriter``.  The ``.bts``
is cached (:mod:`.result_cache`) in a folder (default
``~/.cache/discon_py/turbsim``, or ``$DISCON_PY_TURBSIM_CACHE``), in an entry
keyed on the input file's text and the TurbSim executable (its version string
and the hash of its binary), so the same inputs give the same file and never
run TurbSim twice, and another TurbSim never reuses a field it did not make;
a partly written file never enters the cache (the entry is made in a
temporary folder and renamed whole).
"""
from __future__ import annotations

import math
import os
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

from ..sim.wind import NORMAL_SHEAR_EXPONENT

ANALYSIS_MARGIN = 20.0  # s beyond the usable time
CACHE_VARIABLE = "DISCON_PY_TURBSIM_CACHE"


def default_cache_dir() -> Path:
    """``$DISCON_PY_TURBSIM_CACHE`` or ``~/.cache/discon_py/turbsim``."""
    value = os.environ.get(CACHE_VARIABLE, "").strip()
    return Path(value).expanduser() if value else Path.home() / ".cache" / "discon_py" / "turbsim"


@dataclass(frozen=True)
class TurbulenceSpec:
    """One TurbSim full field (SI units: m/s, m, s)."""

    mean_speed: float  # m/s at the hub height
    seed: int
    turbulence_class: str  # "A", "B", "C" or an intensity in percent
    hub_height: float  # m
    grid_size: float  # m, square grid width and height
    usable_time: float  # s
    grid_points: int = 15
    time_step: float = 0.05  # s
    shear_exponent: float = NORMAL_SHEAR_EXPONENT  # IEC 61400-3-1's normal wind profile offshore

    @classmethod
    def for_rotor(cls, mean_speed: float, seed: int, turbulence_class: str, hub_height: float,
                  rotor_diameter: float, duration: float) -> "TurbulenceSpec":
        """A grid 15 % wider than the rotor (rounded up to 10 m; 280 m for the IEA 15 MW)."""
        grid = 10.0 * math.ceil(1.15 * rotor_diameter / 10.0)
        grid = min(grid, 2.0 * hub_height - 10.0)  # TurbSim: hub height above half the grid
        return cls(float(mean_speed), int(seed), str(turbulence_class).upper(), float(hub_height), grid,
                   float(math.ceil(duration)))

    @property
    def analysis_time(self) -> float:
        return self.usable_time + ANALYSIS_MARGIN

    @property
    def stem(self) -> str:
        """A readable name for the case (the cache adds the input hash)."""
        return f"NTM_{self.mean_speed:g}mps_{self.turbulence_class}_seed{self.seed}_{self.usable_time:g}s"

    def writer_inputs(self) -> SimpleNamespace:
        """The attributes openfast-io's ``TurbsimWriter`` writes, in its names."""
        if not self.mean_speed > 0.0:
            raise ValueError(f"mean wind speed must be positive, found {self.mean_speed!r}")
        if not -2147483648 <= self.seed <= 2147483647:
            raise ValueError(f"TurbSim seeds are 32-bit integers, found {self.seed!r}")
        return SimpleNamespace(
            Echo=False, RandSeed1=self.seed, RandSeed2='"RANLUX"', WrBHHTP=False, WrFHHTP=False,
            WrADHH=False, WrADFF=True, WrBLFF=False, WrADTWR=False, WrFMTFF=False, WrACT=False,
            Clockwise=True, ScaleIEC=0,
            NumGrid_Z=self.grid_points, NumGrid_Y=self.grid_points, TimeStep=self.time_step,
            AnalysisTime=self.analysis_time, UsableTime=self.usable_time, HubHt=self.hub_height,
            GridHeight=self.grid_size, GridWidth=self.grid_size, VFlowAng=0.0, HFlowAng=0.0,
            TurbModel='"IECKAI"', UserFile='"unused"', IECstandard='"1-ED3"',
            IECturbc=f'"{self.turbulence_class}"', IEC_WindType='"NTM"', ETMc='"default"',
            WindProfileType='"PL"', ProfileFile='"unused"', RefHt=self.hub_height, URef=self.mean_speed,
            ZJetMax='"default"', PLExp=self.shear_exponent, Z0='"default"',
            Latitude='"default"', RICH_NO=0.05, UStar='"default"', ZI='"default"', PC_UW='"default"',
            PC_UV='"default"', PC_VW='"default"',
            SCMod1='"default"', SCMod2='"default"', SCMod3='"default"', InCDec1='"default"',
            InCDec2='"default"', InCDec3='"default"', CohExp='"default"',
            CTEventPath='"unused"', CTEventFile='"random"', Randomize=True, DistScl=1.0, CTLy=0.5,
            CTLz=0.5, CTStartTime=30.0)


def write_input(spec: TurbulenceSpec, path: str | os.PathLike) -> Path:
    """Write the TurbSim input file for ``spec`` with openfast-io's writer."""
    try:
        from openfast_io.turbsim_util import TurbsimWriter
    except ImportError as e:
        raise ImportError("writing TurbSim inputs needs openfast-io: pip install 'discon_py[openfast]'") from e
    path = Path(path)
    TurbsimWriter(spec.writer_inputs()).execute(str(path))
    return path


def generate(spec: TurbulenceSpec, cache_dir: str | os.PathLike | None = None,
             executable: str | os.PathLike | None = None) -> Path:
    """The ``.bts`` of ``spec``: from the cache, or made by TurbSim and put in the cache
    (:func:`.result_cache.cached_run`, keyed on the input file and the executable)."""
    from . import result_cache
    from .discovery import find_turbsim
    from .run import OpenFASTError, run_executable

    cache = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    exe = Path(executable) if executable is not None else find_turbsim()
    cache.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="turbsim-input-", dir=cache) as tmp:
        inp = write_input(spec, Path(tmp) / f"{spec.stem}.inp")
        inputs = result_cache.turbsim_inputs(inp, exe)

        def produce(folder: Path) -> None:
            work = folder / f"{spec.stem}.inp"
            shutil.copy2(inp, work)
            try:
                run_executable([str(exe), work.name], folder, folder / f"{spec.stem}.log", "TurbSim",
                               success_text=None)
            except OpenFASTError as e:  # the entry is discarded: keep its log beside the cache
                kept = cache / f"{spec.stem}.failed.log"
                shutil.copy2(e.log, kept)
                raise OpenFASTError(e.label, e.first_error, kept, e.returncode) from None
            if not work.with_suffix(".bts").is_file():
                raise FileNotFoundError(f"TurbSim finished but wrote no {work.with_suffix('.bts').name} "
                                        f"(log: {folder / (spec.stem + '.log')}, removed with the failed entry)")

        entry = result_cache.cached_run(inputs, produce, result_cache.ResultCache(cache))
    return entry / f"{spec.stem}.bts"


def hub_wind(bts: str | os.PathLike):
    """(time [s], longitudinal wind at the grid point nearest the hub [m/s]) of a ``.bts``,
    read with openfast-io's ``TurbSimFile``."""
    from openfast_io.turbsim_file import TurbSimFile
    ts = TurbSimFile(str(bts))
    iy, iz = ts.closestPoint(0.0, float(ts["zRef"]) if "zRef" in ts else float(ts["z"][len(ts["z"]) // 2]))
    return ts["t"], ts["u"][0, :, iy, iz]
