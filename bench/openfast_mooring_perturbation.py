"""Cable moment per metre of line length from a quasi-static MoorDyn perturbation in OpenFAST.

The platform is held (ElastoDyn's six platform DOFs off) at a mean offset, aero and
servo off; MoorDyn's own initial equilibrium then gives the fairlead forces.  Each
line's unstretched length is changed by -1 m and +1 m in turn; the pitch moment of
the fairlead point forces about the platform reference point,
M_y = sum z_i F_x,i - (x_i - surge) F_z,i, differenced centrally, is the moment per
metre of lengthening of that line.  The least-squares fit of the law's c cos(a_i)
(a_i = the fairlead azimuths) is printed as actuators.cable_moment_per_length.

    OPENFAST=.../openfast .venv/bin/python bench/openfast_mooring_perturbation.py --surge 15 --pitch 2.6 -o DIR

(the defaults: the IEA 15 MW VolturnUS-S 14 m/s mean offset; 6 short OpenFAST runs,
about 2 minutes).
"""
from __future__ import annotations

import argparse
import json
import math
import subprocess
from pathlib import Path

from discon_py.openfast import rosco_files
from discon_py.openfast.deck import Deck
from discon_py.openfast.discovery import find_openfast
from discon_py.openfast.output import read_output

#: ElastoDyn DOFs switched off to hold the platform where it is put
PLATFORM_DOFS = ("PtfmSgDOF", "PtfmSwDOF", "PtfmHvDOF", "PtfmRDOF", "PtfmPDOF", "PtfmYDOF")


def fairlead_loads(model: Path, surge: float, pitch_deg: float, case: Path, exe, held=PLATFORM_DOFS,
                   tmax: float = 2.0, line: int = 0, dl: float = 0.0) -> dict[int, tuple[float, float, float, float]]:
    """{vessel point: (F_x, F_z, x, z)} of MoorDyn's fairlead forces on the platform, held (the DOFs
    ``held`` off, aero, inflow and servo off) at ``surge`` [m] and ``pitch_deg``, at the end of a
    ``tmax`` run; ``line`` > 0 has its unstretched length changed by ``dl`` [m]."""
    d = Deck.read(model)
    vt = d.fst_vt
    vt["Fst"].update(CompAero=0, CompInflow=0, CompServo=0, TMax=tmax, OutFileFmt=1)
    ed = vt["ElastoDyn"]
    for k in held:
        ed[k] = False
    ed["PtfmSurge"], ed["PtfmPitch"] = surge, pitch_deg
    md = vt["MoorDyn"]
    if line:
        md["UnstrLen"][line - 1] += dl
    points = [int(p) for p, a in zip(md["Point_ID"], md["Attachment"]) if a.lower() == "vessel"]
    out = vt["outlist"]["MoorDyn"]
    for k in list(out):
        out[k] = False
    names = [f"Con{p}{q}" for p in points for q in ("fx", "fz", "px", "pz")]
    for n in names:
        out[n] = True
    fst = d.write(case, "p")
    subprocess.run([str(exe), str(fst)], cwd=case, check=True, capture_output=True)
    o = read_output(fst.with_suffix(".out"))
    return {p: tuple(float(o[f"CON{p}{q}".upper()][-1]) for q in ("fx", "fz", "px", "pz")) for p in points}


def fairlead_moment(model: Path, surge: float, pitch_deg: float, line: int, dl: float, case: Path, exe) -> float:
    """M_y of the fairlead forces about the platform reference point (at the surge offset)."""
    loads = fairlead_loads(model, surge, pitch_deg, case, exe, line=line, dl=dl)
    return sum(pz * fx - (px - surge) * fz for fx, fz, px, pz in loads.values())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None, help="OpenFAST model (default: ROSCO's IEA-15-240-RWT-UMaineSemi)")
    ap.add_argument("--surge", type=float, default=15.0)
    ap.add_argument("--pitch", type=float, default=2.6, help="deg")
    ap.add_argument("-o", "--output", required=True)
    args = ap.parse_args()
    model = Path(args.model) if args.model else rosco_files.umaine_semi_model()
    exe = find_openfast()
    out = Path(args.output)
    md = Deck.read(model).fst_vt["MoorDyn"]
    xy = {int(p): (x, y) for p, x, y in zip(md["Point_ID"], md["X"], md["Y"])}
    result = {}
    for line, b in zip(md["Line_ID"], md["AttachB"]):
        mp = fairlead_moment(model, args.surge, args.pitch, line, 1.0, out / f"L{line}+1", exe)
        mm = fairlead_moment(model, args.surge, args.pitch, line, -1.0, out / f"L{line}-1", exe)
        az = math.atan2(xy[int(b)][1], xy[int(b)][0])
        result[int(line)] = {"azimuth_deg": math.degrees(az), "moment_per_metre": (mp - mm) / 2.0}
        print(f"line {line}: fairlead azimuth {math.degrees(az):7.1f} deg, {(mp - mm) / 2.0:+.3e} N m per metre "
              "of lengthening", flush=True)
    cos = [math.cos(math.radians(r["azimuth_deg"])) for r in result.values()]
    c = sum(r["moment_per_metre"] * ci for r, ci in zip(result.values(), cos)) / sum(ci * ci for ci in cos)
    print(f"least-squares c in g_i = c cos(a_i): actuators.cable_moment_per_length = {c:.3e} N m/m")
    (out / "mooring_perturbation.json").write_text(json.dumps({"surge": args.surge, "pitch_deg": args.pitch,
                                                               "lines": result, "c": c}, indent=2) + "\n")


if __name__ == "__main__":
    main()
