"""A case's OpenFAST deck: the user's model copied into a case folder with the run's settings.

The model is read with openfast-io's ``InputReader_OpenFAST`` (every module
file the .fst names, including shared files in sibling folders such as
``../IEA-15-240-RWT/``; the reader makes file references absolute) and
written with its ``InputWriter_OpenFAST`` into the case folder, as
``<name>.fst`` and ``<name>_<Module>.dat`` (airfoil polars under
``Airfoils/``).  Read-only inputs that the writer does not copy (HydroDyn's
WAMIT files, a DISCON.IN) stay where they are, referenced by absolute path.
Nothing is ever written into the user's model.  A round trip of the IEA 15 MW
VolturnUS-S model gives bit-identical OpenFAST output on every channel the
two runs share (the writer drops per-node channels, which this module turns
off anyway).

Settings made (:meth:`Deck.configure`):

* ServoDyn: ``DLL_FileName`` = the controller's library, ``DLL_InFile`` = its
  input file, ``DLL_ProcName`` ``DISCON``, ``PCMode`` = ``VSContrl`` = 5;
* ``TMax``; ``OutFileFmt`` 2 (binary ``.outb``), ``DT_Out`` ``default`` (every
  step), ``TStart`` 0, ``SttsTime`` (progress lines) a fraction of ``TMax``;
* ``BldNd_BladesOut`` 0 in ElastoDyn and AeroDyn (about 750 per-node channels);
* MoorDyn's ``fx``/``fy``/``fz`` outputs removed (MoorDyn 2.3 rejects them);
* the output channels the metrics and the figure read (:data:`REQUIRED_CHANNELS`), and with waves
  SeaState's ``Wave1Elev`` and HydroDyn's first-order excitation (:data:`WAVE_EXCITATION_CHANNELS`,
  with a WAMIT model), the sea the built-in simulator replays;
* InflowWind: steady wind (``WindType`` 1 at ``RefHt``), a TurbSim ``.bts``
  (``WindType`` 3) or a uniform wind file (``WindType`` 2);
* ElastoDyn initial conditions (:class:`~.initial_conditions.InitialConditions`);
* a controller that yaws (:func:`commands_yaw`): ServoDyn ``YCMode`` 5 from ``TYCOn`` 0, ElastoDyn's
  ``YawDOF`` on and its ``NacYaw`` output;
* the platform actuators a discon_py parameter file switches on: ballast
  columns as ServoDyn substructure StCs, cables as MoorDyn line control
  (:mod:`.actuators`).
"""
from __future__ import annotations

import math
import os
from pathlib import Path

from . import actuators
from .controllers import ROSCO, ControllerSetup
from .initial_conditions import InitialConditions

#: HydroDyn's first-order wave excitation of the platform (body 1, global axes, about the reference point
#: at still-water level): the wave loads the built-in simulator replays (:func:`.validation.openfast_waves`)
WAVE_EXCITATION_CHANNELS: tuple[str, ...] = ("B1WvsF1xi", "B1WvsM1yi")
#: output channels every case needs: (module, channel)
REQUIRED_CHANNELS: tuple[tuple[str, str], ...] = (
    ("InflowWind", "Wind1VelX"),
    ("ElastoDyn", "GenSpeed"), ("ElastoDyn", "RotSpeed"), ("ElastoDyn", "BldPitch1"),
    ("ElastoDyn", "PtfmPitch"), ("ElastoDyn", "PtfmSurge"), ("ElastoDyn", "PtfmRVyt"),
    ("ElastoDyn", "TwrBsMyt"),
    ("ServoDyn", "GenTq"), ("ServoDyn", "GenPwr"),
    ("AeroDyn", "RtAeroFxh"), ("AeroDyn", "RtAeroMxh"),
)
#: MoorDyn output names that MoorDyn 2.3.8 reports as invalid (no object ID)
INVALID_MOORDYN_OUTPUTS = ("fx", "fy", "fz")


class DeckError(ValueError):
    """A model cannot be read or does not have what a case needs."""


def commands_yaw(controller: ControllerSetup) -> bool:
    """Whether the controller sends a yaw rate: a discon_py file's ``controller.yaw.mode``, or a ROSCO
    DISCON.IN's ``Y_ControlMode`` 1 (for either library)."""
    if controller.parameters is not None:
        return controller.parameters["yaw_mode"] != "none"
    if controller.kind != ROSCO:  # a discon_py setup without its parameters (a hand-made one): no yaw
        return False
    from ..rosco.discon_in import parse
    return parse(Path(controller.input_file)).integer("Y_ControlMode", 0) == 1


def _openfast_io():
    try:
        from openfast_io.FAST_reader import InputReader_OpenFAST
        from openfast_io.FAST_writer import InputWriter_OpenFAST
    except ImportError as e:
        raise DeckError("reading OpenFAST models needs openfast-io: pip install 'discon_py[openfast]' "
                        f"({e})") from None
    return InputReader_OpenFAST, InputWriter_OpenFAST


class Deck:
    """An OpenFAST model in memory (openfast-io's ``fst_vt`` dictionary) and where it came from."""

    def __init__(self, fst_vt: dict, source: Path):
        self.fst_vt = fst_vt
        self.source = source

    @classmethod
    def read(cls, fst: str | os.PathLike) -> "Deck":
        """Read the .fst and every module file it names."""
        reader_cls, _ = _openfast_io()
        fst = Path(fst).resolve()
        if not fst.is_file():
            raise DeckError(f"OpenFAST model {fst} does not exist")
        reader = reader_cls()
        reader.FAST_InputFile = fst.name
        reader.FAST_directory = str(fst.parent)
        try:
            reader.execute()
        except (OSError, ValueError, IndexError, KeyError) as e:
            raise DeckError(f"openfast-io could not read the model {fst}: {type(e).__name__}: {e}") from None
        return cls(reader.fst_vt, fst)

    # ------------------------------------------------------------ settings
    @property
    def hub_height(self) -> float:
        """Hub height above the still-water level (m): InflowWind's reference height."""
        return float(self.fst_vt["InflowWind"]["RefHt"])

    @property
    def rotor_diameter(self) -> float:
        """2 x ElastoDyn's TipRad (m)."""
        return 2.0 * float(self.fst_vt["ElastoDyn"]["TipRad"])

    @property
    def model_discon_in(self) -> Path:
        """The DISCON.IN the model's ServoDyn names (absolute)."""
        return Path(self.fst_vt["ServoDyn"]["DLL_InFile"]).resolve()

    def configure(self, controller: ControllerSetup, tmax: float, initial: InitialConditions,
                  cable_segments: int | None = None, line_outputs: bool | None = None) -> dict:
        """Controller, run length, outputs, initial conditions and platform actuators (see the
        module docstring); returns what :func:`.actuators.configure` set up.  ``line_outputs``
        (default: when the discon_py library logs) writes MoorDyn's controlled-line files."""
        vt = self.fst_vt
        if int(vt["Fst"]["CompServo"]) != 1:
            raise DeckError(f"{self.source}: CompServo is {vt['Fst']['CompServo']}; a controller needs ServoDyn (1)")
        if int(vt["Fst"]["CompElast"]) != 1:
            raise DeckError(f"{self.source}: CompElast is {vt['Fst']['CompElast']}; only ElastoDyn (1) is supported")
        if not (tmax > 0.0 and math.isfinite(tmax)):
            raise DeckError(f"TMax must be a positive number of seconds, found {tmax!r}")
        sd = vt["ServoDyn"]
        sd["DLL_FileName"] = str(controller.library)
        sd["DLL_InFile"] = str(controller.input_file)
        sd["DLL_ProcName"] = "DISCON"
        sd["PCMode"] = 5
        sd["VSContrl"] = 5
        if commands_yaw(controller):  # the library's yaw rate (record 48) turns a free nacelle from the start
            sd["YCMode"] = 5
            sd["TYCOn"] = 0.0
            vt["ElastoDyn"]["YawDOF"] = True
            vt["outlist"]["ElastoDyn"]["NacYaw"] = True
        fst = vt["Fst"]
        fst["TMax"] = float(tmax)
        fst["OutFileFmt"] = 2
        fst["DT_Out"] = "default"
        fst["TStart"] = 0.0
        fst["SttsTime"] = max(1.0, min(10.0, float(tmax) / 50.0))
        for module in ("ElastoDyn", "AeroDyn"):
            if "BldNd_BladesOut" in vt[module]:
                vt[module]["BldNd_BladesOut"] = 0
        moordyn = vt["outlist"].get("MoorDyn", {})
        for name in INVALID_MOORDYN_OUTPUTS:
            if name in moordyn:
                moordyn[name] = False
        for module, channel in REQUIRED_CHANNELS:
            if module == "AeroDyn" and int(fst["CompAero"]) != 2:
                continue
            vt["outlist"][module][channel] = True
        sea = vt.get("SeaState", {})
        if int(fst.get("CompSeaSt", 0)) == 1 and int(sea.get("NWaveElev", 0) or 0) >= 1:
            vt["outlist"]["SeaState"]["Wave1Elev"] = True  # the waves the built-in simulator can replay
            hydro = vt.get("HydroDyn", {})
            if int(fst.get("CompHydro", 0)) == 1 and int(hydro.get("PotMod", 0) or 0) == 1 \
                    and int(hydro.get("ExctnMod", 0) or 0) != 0:
                for channel in WAVE_EXCITATION_CHANNELS:  # and the first-order excitation it applied
                    vt["outlist"]["HydroDyn"][channel] = True
        self.set_initial_conditions(initial)
        ps = controller.parameters
        if line_outputs is None:
            line_outputs = ps is not None and bool(ps["log_enabled"])
        try:
            return actuators.configure(vt, ps, cable_segments, line_outputs)
        except actuators.ActuatorSetupError as e:
            raise DeckError(f"{self.source}: {e}") from None

    def set_initial_conditions(self, ic: InitialConditions) -> None:
        """ElastoDyn's BlPitch(1..3) [deg], RotSpeed [rpm], PtfmPitch [deg], PtfmSurge [m]."""
        ed = self.fst_vt["ElastoDyn"]
        if ic.blade_pitch is not None:
            for k in (1, 2, 3):
                if f"BlPitch{k}" in ed:
                    ed[f"BlPitch{k}"] = math.degrees(ic.blade_pitch)
        if ic.rotor_speed is not None:
            ed["RotSpeed"] = ic.rotor_speed * 60.0 / (2.0 * math.pi)
        if ic.platform_pitch is not None:
            ed["PtfmPitch"] = math.degrees(ic.platform_pitch)
        if ic.platform_surge is not None:
            ed["PtfmSurge"] = float(ic.platform_surge)

    def set_steady_wind(self, speed: float) -> None:
        """Steady wind of ``speed`` (m/s) at the hub height, the model's shear exponent."""
        iw = self.fst_vt["InflowWind"]
        iw["WindType"] = 1
        iw["HWindSpeed"] = float(speed)

    def set_wind_file(self, path: str | os.PathLike) -> None:
        """A TurbSim full-field ``.bts`` (WindType 3) or a uniform wind file (WindType 2)."""
        path = Path(path).resolve()
        if not path.is_file():
            raise DeckError(f"wind file {path} does not exist")
        iw = self.fst_vt["InflowWind"]
        if path.suffix.lower() == ".bts":
            iw["WindType"] = 3
            iw["FileName_BTS"] = str(path)
        else:
            iw["WindType"] = 2
            iw["FileName_Uni"] = str(path)
            iw["RefHt_Uni"] = self.hub_height
            iw["RefLength"] = self.rotor_diameter

    # --------------------------------------------------------------- write
    def write(self, case_dir: str | os.PathLike, name: str) -> Path:
        """Write the deck as ``case_dir/<name>.fst`` (+ module files); returns the .fst path."""
        _, writer_cls = _openfast_io()
        case_dir = Path(case_dir).resolve()
        case_dir.mkdir(parents=True, exist_ok=True)
        if case_dir == self.source.parent:
            raise DeckError(f"the case folder {case_dir} is the model's own folder; choose another")
        writer = writer_cls()
        writer.fst_vt = self.fst_vt
        writer.FAST_runDirectory = str(case_dir)
        writer.FAST_namingOut = name
        writer.execute()
        return case_dir / f"{name}.fst"
