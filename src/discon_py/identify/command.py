"""``discon-py identify MODEL.fst -o FILE [--merge EXISTING.yaml] [--rosco DISCON.IN] [--table CP_CT_CQ]``."""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path


def controller_parameters(deck, rosco: str | None, table: str | None, merge: str | None):
    """The parameter set whose ratings and rotor table set the operating offset: the file merged into, or the
    model's own ROSCO DISCON.IN (ServoDyn's DLL_InFile, or ``rosco``) converted, with ``table`` for its rotor
    table when given."""
    from ..params.parameter_file import load
    from ..rosco import convert
    if merge is not None:
        ps = load(merge)
        return ps.replace(performance_table=str(Path(table).resolve())) if table else ps
    discon_in = Path(rosco) if rosco else deck.model_discon_in
    ps = convert.read(discon_in, check_table=table is None)
    return ps.replace(performance_table=str(Path(table).resolve())) if table else ps


def rosco_input(deck, rosco: str | None) -> Path | None:
    """The DISCON.IN that flies the steady-wind runs with ROSCO's library, or None (with a note on stderr)
    when ROSCO is not installed or the model names no DISCON.IN."""
    from ..openfast import rosco_files
    path = Path(rosco) if rosco else deck.model_discon_in
    try:
        rosco_files.library()
    except rosco_files.RoscoNotFound as e:
        print(f"discon-py identify: note: {e}; the rotor's tilt moment and the pitch offset are not identified",
              file=sys.stderr)
        return None
    if not path.is_file():
        print(f"discon-py identify: note: no ROSCO input at {path}; the rotor's tilt moment and the pitch offset "
              "are not identified", file=sys.stderr)
        return None
    return path


def cli_identify(args: argparse.Namespace) -> int:
    from ..errors import ParameterError, error_message
    from ..openfast.deck import Deck, DeckError
    from ..openfast.discovery import find_openfast
    from ..openfast.run import OpenFASTError
    from .experiments import IdentificationError
    from .plant_file import identify, write
    started = time.perf_counter()
    try:
        deck = Deck.read(args.model)
        controller = controller_parameters(deck, args.rosco, args.table, args.merge)
        exe = find_openfast()
        cache = Path(args.cache) if args.cache else _default_cache()
        def report(name: str, reused: bool) -> None:
            print(f"  {'reused' if reused else 'ran'} {name} ({time.perf_counter() - started:.0f} s)",
                  file=sys.stderr, flush=True)
        ident = identify(args.model, controller, cache, exe, None if args.no_progress else report,
                         rosco_input(deck, args.rosco),
                         workers=max(1, int(args.jobs or os.cpu_count() or 1)))
        version = _openfast_version(exe)
        path = write(ident, controller, args.output, args.merge, version, args.data_dir)
    except (ParameterError, DeckError, IdentificationError, OpenFASTError, OSError) as e:
        print(error_message("identify", e), file=sys.stderr)
        return 2
    reused = sum(r.get("reused", False) for r in ident.runs)
    print(f"wrote {path}: {len(ident.values)} identified values from {len(ident.runs)} OpenFAST runs "
          f"({reused} reused from the cache) in {time.perf_counter() - started:.0f} s")
    return 0


def _default_cache() -> Path:
    """The shared result cache's folder for identification runs ($DISCON_PY_RESULT_CACHE/identify, by default
    ~/.cache/discon_py/results/identify; a temporary folder when the cache is off)."""
    import tempfile
    from ..openfast import result_cache
    root = result_cache.default_root()
    return root / "identify" if root is not None else Path(tempfile.mkdtemp(prefix="discon_py-identify-"))


def _openfast_version(exe: Path) -> str:
    import subprocess
    try:
        out = subprocess.run([str(exe), "-v"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return str(exe)
    for line in out.splitlines():
        if "OpenFAST-v" in line or "Version" in line:
            return line.strip()
    return str(exe)
