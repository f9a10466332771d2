"""The result cache of OpenFAST and TurbSim runs (discon_py.openfast.result_cache, docs/explanation/reliability.md):
the key changes when any single input changes, a stale entry is never reused, an entry is written whole
or not at all.  The OpenFAST tests (tests/test_openfast.py, the validate test) fly it with OpenFAST."""
from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from types import SimpleNamespace

import pytest

from discon_py.openfast import result_cache as rc
from discon_py.openfast.controllers import ControllerSetup

ROOT = Path(__file__).resolve().parents[1]


def _exe(path: Path, banner: str) -> Path:
    path.write_text(f"#!/bin/sh\necho ' {banner}'\necho ' - Precision: double'\n")
    path.chmod(0o755)
    return path


def _model(folder: Path) -> SimpleNamespace:
    """A small model folder: a deck (fst_vt as openfast-io gives it) naming module, blade, WAMIT and wind
    files, a ROSCO-style controller with its Cp table, and an OpenFAST-like executable."""
    folder.mkdir(parents=True)
    (folder / "model.fst").write_text("fst\n")
    (folder / "ed.dat").write_text("ElastoDyn file\n")
    (folder / "blade.dat").write_text("blade 1.0\n")
    for ext in ("1", "3", "hst"):
        (folder / f"wamit.{ext}").write_text(f"wamit {ext}\n")
    (folder / "wind.bts").write_bytes(b"\x00\x01wind")
    (folder / "libcontroller.so").write_bytes(b"\x7fELF library")
    (folder / "cp.txt").write_text("Cp table\n")
    (folder / "DISCON.IN").write_text('"cp.txt"   PerfFileName\n1.0  VS_Rgn2K\n')
    # openfast-io makes file settings absolute, placeholders and folders too: they must not carry the location
    fst_vt = {"Fst": {"TMax": 20.0, "DT": 0.0125, "EDFile": '"ed.dat"', "InflowFile_path": str(folder)},
              "ElastoDyn": {"BldFile1": "blade.dat", "BlPitch1": 9.7, "RotSpeed": 7.56, "PtfmPitch": 2.6,
                            "FurlFile": str(folder / "unused")},
              "HydroDyn": {"PotFile": str(folder / "wamit")},
              "InflowWind": {"WindType": 3, "FileName_BTS": str(folder / "wind.bts"),
                             "FileName_Uni": str(folder.parent / "shared" / "none")},
              "ServoDyn": {"DLL_FileName": str(folder / "libcontroller.so"), "DLL_InFile": str(folder / "DISCON.IN")},
              "outlist": {"ElastoDyn": {"GenSpeed": True}}}
    deck = SimpleNamespace(fst_vt=fst_vt, source=folder / "model.fst")
    controller = ControllerSetup("rosco", folder / "libcontroller.so", folder / "DISCON.IN", 0.79, folder / "DISCON.IN")
    exe = _exe(folder / "openfast", "OpenFAST-v5.0.0")
    return SimpleNamespace(folder=folder, deck=deck, controller=controller, exe=exe)


def _key(m) -> str:
    return rc.key_of(rc.openfast_inputs(m.deck, "case", m.controller, m.exe))


def _touch_byte(path: Path) -> None:
    data = bytearray(path.read_bytes())
    data[0] ^= 1
    st = path.stat()
    path.write_bytes(bytes(data))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))  # same time stamp: only the bytes tell


MUTATIONS = {
    "deck file byte (a module file)": lambda m: _touch_byte(m.folder / "ed.dat"),
    "referenced file byte (a blade file)": lambda m: _touch_byte(m.folder / "blade.dat"),
    "referenced file byte (a WAMIT file of a prefix)": lambda m: _touch_byte(m.folder / "wamit.3"),
    "TMax": lambda m: m.deck.fst_vt["Fst"].__setitem__("TMax", 20.0000001),
    "an .fst setting": lambda m: m.deck.fst_vt["Fst"].__setitem__("DT", 0.01),
    "initial condition": lambda m: m.deck.fst_vt["ElastoDyn"].__setitem__("PtfmPitch", 2.7),
    "an output channel": lambda m: m.deck.fst_vt["outlist"]["ElastoDyn"].__setitem__("GenSpeed", False),
    "wind file byte": lambda m: _touch_byte(m.folder / "wind.bts"),
    "wind file": lambda m: (shutil.copy(m.folder / "wind.bts", m.folder / "other.bts"),
                            _touch_byte(m.folder / "other.bts"),
                            m.deck.fst_vt["InflowWind"].__setitem__("FileName_BTS", str(m.folder / "other.bts"))),
    "controller library build": lambda m: _touch_byte(m.folder / "libcontroller.so"),
    "controller input file byte": lambda m: _touch_byte(m.folder / "DISCON.IN"),
    "a file the controller input names": lambda m: _touch_byte(m.folder / "cp.txt"),
    "executable binary": lambda m: (m.exe.write_text(m.exe.read_text() + "# rebuilt\n")),
    "a setting naming no file (another placeholder)": lambda m: m.deck.fst_vt["ElastoDyn"].__setitem__(
        "FurlFile", str(m.folder / "Furl.dat")),
    "executable version string": lambda m: _exe(m.exe, "OpenFAST-v5.0.1"),
}


@pytest.mark.parametrize("what", list(MUTATIONS))
def test_the_key_changes_when_any_single_input_changes(tmp_path, what):
    m = _model(tmp_path / "model")
    base = _key(m)
    assert _key(m) == base  # the same inputs: the same key
    MUTATIONS[what](m)
    assert _key(m) != base, what


def test_the_key_is_the_same_wherever_the_model_and_case_are(tmp_path):
    a = _model(tmp_path / "a")
    b = SimpleNamespace(**vars(_model(tmp_path / "elsewhere" / "b")))
    assert _key(a) == _key(b)  # files enter by their bytes, never by their path
    b.deck.fst_vt["ElastoDyn"]["RotSpeed"] = 7.0
    assert _key(a) != _key(b)
    assert rc.key_of(rc.openfast_inputs(a.deck, "case", a.controller, a.exe)) != \
        rc.key_of(rc.openfast_inputs(a.deck, "other_root", a.controller, a.exe))  # outputs are named after it


def test_settings_naming_no_file_enter_relative_to_the_deck(tmp_path):
    m = _model(tmp_path / "model")
    settings = rc.deck_inputs(m.deck, "case")["settings"]
    assert settings["ElastoDyn"]["FurlFile"] == {"path": "unused"}
    assert settings["InflowWind"]["FileName_Uni"] == {"path": os.path.join("..", "shared", "none")}
    assert settings["Fst"]["InflowFile_path"] == {"path": "."}
    assert str(tmp_path) not in json.dumps(rc.canonical(rc.openfast_inputs(m.deck, "case", m.controller, m.exe)))


def _rosco_tree(root: Path) -> Path:
    """A copy of the installed ROSCO's VolturnUS-S model (its folder and the shared IEA-15-240-RWT one, without
    the linearisation outputs) and library, laid out as its wheel (``rosco_files`` finds them under ``root``)."""
    from discon_py.openfast import rosco_files
    examples = rosco_files.umaine_semi_model().parents[1]
    target = root / "Examples" / "Test_Cases" / examples.name
    for folder in ("IEA-15-240-RWT", "IEA-15-240-RWT-UMaineSemi"):
        shutil.copytree(examples / folder, target / folder, ignore=shutil.ignore_patterns("linearizations"))
    (root / "rosco" / "lib").mkdir(parents=True)
    shutil.copy2(rosco_files.library(), root / "rosco" / "lib" / "libdiscon.so")
    return root


def test_a_rosco_case_has_one_key_wherever_the_model_library_and_wind_are(tmp_path):
    """discon_py issue 30: a dlc ROSCO case of the VolturnUS-S model, computed from two copies of ROSCO's model
    and library (two checkouts' venvs) and of the wind at other absolute paths, has one key; a byte of a model
    file, of the wind, of the DISCON.IN or of its Cp table, or TMax, changes it."""
    from conftest import require_openfast_io, require_rosco
    require_rosco(), require_openfast_io()
    from discon_py.openfast import rosco_files
    from discon_py.openfast.case import WindSpec, apply_wind
    from discon_py.openfast.controllers import rosco_controller
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.initial_conditions import from_model
    exe = _exe(tmp_path / "openfast", "OpenFAST-v5.0.0")

    def case(root: Path, wind: Path):
        fst = rosco_files.umaine_semi_model(root)
        deck = Deck.read(fst)
        controller = rosco_controller(deck.model_discon_in, rosco_files.library(root))
        deck.configure(controller, 400.0, from_model(fst, 4.0))
        apply_wind(deck, WindSpec("turbulent", 4.0, 2001, "B", path=wind))
        return SimpleNamespace(deck=deck, controller=controller, fst=fst, wind=wind,
                               key=lambda: rc.key_of(rc.openfast_inputs(deck, "rosco", controller, exe)))

    (tmp_path / "winds").mkdir()
    (tmp_path / "winds" / "w.bts").write_bytes(bytes(range(256)) * 64)
    (tmp_path / "other" / "turbsim").mkdir(parents=True)
    shutil.copy2(tmp_path / "winds" / "w.bts", tmp_path / "other" / "turbsim" / "w.bts")
    a = case(_rosco_tree(tmp_path / "c33" / ".venv"), tmp_path / "winds" / "w.bts")
    b = case(_rosco_tree(tmp_path / "campaign" / "deeper" / ".venv"), tmp_path / "other" / "turbsim" / "w.bts")
    assert a.controller.library != b.controller.library and a.fst != b.fst
    text = json.dumps(rc.canonical(rc.openfast_inputs(b.deck, "rosco", b.controller, exe)))
    assert str(tmp_path) not in text  # no location in the key
    assert a.key() == b.key()

    shared = b.fst.parents[1] / "IEA-15-240-RWT"
    changes = {
        "a byte of a model file": b.fst.with_name("IEA-15-240-RWT-UMaineSemi_ElastoDyn.dat"),
        "a byte of a shared model file (a blade)": shared / "IEA-15-240-RWT_ElastoDyn_blade.dat",
        "a byte of the wind": b.wind,
        "a byte of the DISCON.IN": b.controller.input_file,
        "a byte of its Cp table": shared / "Cp_Ct_Cq.IEA15MW.txt",
        "a byte of ROSCO's library": b.controller.library,
    }
    for what, path in changes.items():
        original = path.read_bytes()
        _touch_byte(path)
        assert b.key() != a.key(), what
        path.write_bytes(original)
        assert b.key() == a.key(), what
    b.deck.fst_vt["Fst"]["TMax"] = 400.5
    assert b.key() != a.key(), "TMax"


def test_the_discon_py_controller_enters_as_the_library_reads_it(tmp_path, monkeypatch):
    from discon_py.params.parameter_file import load
    m = _model(tmp_path / "model")
    ps = load(ROOT / "params" / "iea15mw_volturnus.yaml")
    lib = m.folder / "libcontroller.so"

    def key(parameters):
        setup = ControllerSetup("discon_py", lib, m.folder / "discon_py.yaml", 0.79, m.folder, parameters)
        return rc.key_of(rc.controller_inputs(setup))

    base = key(ps)
    assert key(ps.replace(pitch_max=float(ps["pitch_max"]) * 0.9)) != base  # a law parameter
    assert key(ps.replace(log_enabled=True)) != base  # the library then writes its log
    assert key(ps.replace(tower_modal_mass=0.0)) == base  # the built-in simulator's alone
    monkeypatch.setattr(rc, "library_sources_digest", lambda: "another discon_py")
    assert key(ps) != base  # the Python the library runs


def _fake_discon_py_build(folder: Path, step_changes: dict | None = None) -> Path:
    """A discon_py library and its build stamp in ``folder`` as :func:`discon_py.discon.build._build` writes
    them for this environment: the library's bytes hold where it was built, the stamp records the digest of
    the shipped sources built by ``sys.executable``."""
    import sys

    import cffi

    from discon_py.discon import build
    folder.mkdir(parents=True, exist_ok=True)
    lib = folder / "libdiscon_py.so"
    lib.write_bytes(b"\x7fELF" + repr(build.search_paths(sys.executable)).encode() + sys.executable.encode())
    step = {"sources": "b4eb", "object_sha256": "27b7", "machine": "x86_64", "numba": "0.68.1",
            "path": str(folder / "discon_py_step.o"), **(step_changes or {})}
    digest = build.build_digest(build.c_sources(), sys.executable, step, cffi.__version__)
    stamp = lib.with_name(lib.name + ".build.json")
    stamp.write_text(json.dumps({"digest": digest, "python": sys.executable, "cffi": cffi.__version__,
                                 "compiled_step": step, "compiled_step_missing": ""}))
    os.utime(stamp, ns=(lib.stat().st_atime_ns, lib.stat().st_mtime_ns + 1000))
    return lib


def test_the_discon_py_library_enters_by_what_it_is_built_from_not_where(tmp_path, monkeypatch):
    """Two checkouts' discon_py libraries of the same sources differ in their bytes only by the checkout's
    locations (the Python they start, where it finds discon_py): one key, and one whatever the bytes of its
    compiled step; a step compiled by another Numba, other C sources, a library replaced since its build or
    built by another Python: another key."""
    import sys

    from discon_py.discon import build
    from discon_py.params.parameter_file import load
    ps = load(ROOT / "params" / "iea15mw_volturnus.yaml")

    def inputs(lib: Path) -> dict:
        return rc.controller_inputs(ControllerSetup("discon_py", lib, lib.parent / "discon_py.yaml", 0.79, lib, ps))

    def checkout(root: Path):
        python = str(root / ".venv" / "bin" / "python")
        monkeypatch.setattr(sys, "executable", python)
        monkeypatch.setattr(build, "search_paths", lambda p: [str(root / "src"), str(root / ".venv" / "site")]
                            if p == python else [])

    checkout(tmp_path / "c33")
    a_lib = _fake_discon_py_build(tmp_path / "c33" / "src" / "discon_py" / "lib")
    a = inputs(a_lib)
    assert "built_from" in a["library"] and "build_stamp" not in a
    assert str(tmp_path) not in json.dumps(rc.canonical(a))
    checkout(tmp_path / "elsewhere" / "campaign")
    b_lib = _fake_discon_py_build(tmp_path / "elsewhere" / "campaign" / "src" / "discon_py" / "lib")
    assert a_lib.read_bytes() != b_lib.read_bytes()
    assert rc.key_of(inputs(b_lib)) == rc.key_of(a)

    # the step's object of other bytes for the same sources (Numba names functions by a counter of the
    # compilations before, which a cleared cache changes): the same key; a step by another Numba: another
    _fake_discon_py_build(b_lib.parent, {"object_sha256": "other bytes", "sources": "another package hash"})
    assert rc.key_of(inputs(b_lib)) == rc.key_of(a)
    _fake_discon_py_build(b_lib.parent, {"numba": "0.69.0"})
    assert rc.key_of(inputs(b_lib)) != rc.key_of(a)
    _fake_discon_py_build(b_lib.parent)
    assert rc.key_of(inputs(b_lib)) == rc.key_of(a)
    os.utime(b_lib, ns=(b_lib.stat().st_atime_ns, b_lib.stat().st_mtime_ns + 10**9))  # replaced since its build
    assert "build_stamp" in inputs(b_lib) and rc.key_of(inputs(b_lib)) != rc.key_of(a)
    _fake_discon_py_build(b_lib.parent)
    shipped = build.c_sources()
    monkeypatch.setattr(build, "c_sources", lambda: {**shipped, "discon_shim.c": shipped["discon_shim.c"] + "\n"})
    assert "build_stamp" in inputs(b_lib)  # a stale library: its bytes tell
    monkeypatch.setattr(build, "c_sources", lambda: shipped)
    assert rc.key_of(inputs(b_lib)) == rc.key_of(a)
    monkeypatch.setattr(sys, "executable", str(tmp_path / "another" / "python"))  # built by another Python
    assert "build_stamp" in inputs(b_lib) and rc.key_of(inputs(b_lib)) != rc.key_of(a)


def test_library_sources_digest_is_the_closure_of_the_entry():
    from discon_py.discon.library_sources import library_sources_digest
    assert rc.library_sources_digest() == rc.library_sources_digest() == library_sources_digest()
    assert len(rc.library_sources_digest()) == 64


# --------------------------------------------------------------------------------- the store
def _produce(counter: list, text: str):
    def produce(folder: Path) -> None:
        counter.append(text)
        (folder / "result.txt").write_text(text)
        (folder / "sub").mkdir()
        (folder / "sub" / "more.bin").write_bytes(b"x" * 100)
    return produce


def test_an_entry_is_reused_only_for_the_same_inputs(tmp_path):
    cache = rc.ResultCache(tmp_path / "cache")
    made: list = []
    first = rc.cached_run({"tmax": 20.0, "seed": 1}, _produce(made, "a"), cache)
    again = rc.cached_run({"seed": 1, "tmax": 20.0}, _produce(made, "never"), cache)  # key order is irrelevant
    assert again == first and made == ["a"] and (first / "result.txt").read_text() == "a"
    other = rc.cached_run({"tmax": 20.5, "seed": 1}, _produce(made, "b"), cache)  # a stale entry is not reused
    assert other != first and made == ["a", "b"] and (other / "result.txt").read_text() == "b"
    assert (first / "result.txt").read_text() == "a"  # and the older one is left as it was
    manifest = json.loads((first / rc.MANIFEST).read_text())
    assert manifest["key"] == first.name and manifest["files"] == {"result.txt": 1, "sub/more.bin": 100}
    assert manifest["inputs"] == {"seed": 1, "tmax": 20.0}


def test_an_incomplete_or_damaged_entry_is_not_reused(tmp_path):
    cache = rc.ResultCache(tmp_path / "cache")
    made: list = []
    entry = rc.cached_run({"x": 1}, _produce(made, "a"), cache)
    (entry / "sub" / "more.bin").write_bytes(b"x" * 10)  # truncated
    assert cache.get(entry.name) is None
    assert rc.cached_run({"x": 1}, _produce(made, "a2"), cache) == entry and made == ["a", "a2"]
    assert (entry / "sub" / "more.bin").stat().st_size == 100
    (entry / rc.MANIFEST).unlink()  # a folder without its manifest (not made by put)
    assert cache.get(entry.name) is None
    assert (rc.cached_run({"x": 1}, _produce(made, "a3"), cache) / "result.txt").read_text() == "a3"


def test_a_put_is_atomic(tmp_path):
    cache = rc.ResultCache(tmp_path / "cache")
    key = rc.key_of({"x": 2})
    seen = {}

    def produce(folder: Path) -> None:
        (folder / "half.txt").write_text("half written")
        seen["entry_visible_while_writing"] = cache.entry(key).exists() or cache.get(key) is not None
        raise RuntimeError("OpenFAST failed half way")

    with pytest.raises(RuntimeError, match="half way"):
        rc.cached_run({"x": 2}, produce, cache)
    assert seen == {"entry_visible_while_writing": False}
    assert cache.get(key) is None and list(cache.root.iterdir()) == []  # nothing half-written is left
    made: list = []
    entry = rc.cached_run({"x": 2}, _produce(made, "whole"), cache)
    assert entry == cache.entry(key) and made == ["whole"]
    assert [p.name for p in cache.root.iterdir()] == [key]  # no temporary folder left beside it


def test_the_cache_can_be_turned_off(tmp_path, monkeypatch):
    monkeypatch.setenv(rc.CACHE_VARIABLE, "off")
    assert rc.default_cache() is None
    made: list = []
    a = rc.cached_run({"x": 3}, _produce(made, "a"))
    b = rc.cached_run({"x": 3}, _produce(made, "b"))
    assert a != b and made == ["a", "b"]
    shutil.rmtree(a), shutil.rmtree(b)
    monkeypatch.setenv(rc.CACHE_VARIABLE, str(tmp_path / "c"))
    assert rc.default_cache("openfast").root == tmp_path / "c" / "openfast"


# --------------------------------------------------------------------------------- TurbSim through it
def _fake_turbsim(path: Path, counter: Path, banner: str = "TurbSim-v5.0.0") -> Path:
    path.write_text(f"""#!/bin/sh
echo ' {banner}'
if [ "$1" != "-v" ]; then
  echo run >> {counter}
  printf 'field' > "${{1%.inp}}.bts"
fi
""")
    path.chmod(0o755)
    return path


def test_turbsim_fields_are_cached_by_input_and_executable(tmp_path):
    from conftest import require_openfast_io
    require_openfast_io()  # it writes TurbSim inputs
    from discon_py.openfast import turbsim
    counter = tmp_path / "runs.txt"
    exe = _fake_turbsim(tmp_path / "turbsim", counter)
    spec = turbsim.TurbulenceSpec.for_rotor(14.0, 7, "B", 150.0, 241.94, 30.0)
    bts = turbsim.generate(spec, tmp_path / "cache", exe)
    assert bts.read_bytes() == b"field" and bts.name == f"{spec.stem}.bts"
    assert turbsim.generate(spec, tmp_path / "cache", exe) == bts
    assert counter.read_text().count("run") == 1  # the same input and TurbSim: one run
    seed = turbsim.TurbulenceSpec.for_rotor(14.0, 8, "B", 150.0, 241.94, 30.0)
    assert turbsim.generate(seed, tmp_path / "cache", exe) != bts
    _fake_turbsim(exe, counter, "TurbSim-v5.0.1")  # another TurbSim: its own field
    assert turbsim.generate(spec, tmp_path / "cache", exe) != bts
    assert counter.read_text().count("run") == 3


def test_a_real_models_key_holds_every_file_it_names():
    """The IEA 15 MW VolturnUS-S deck as read (run_case keys it before writing the case): its module,
    blade, tower, airfoil and WAMIT files all enter by their bytes."""
    from conftest import require_openfast_io, require_rosco
    require_rosco(), require_openfast_io()
    from discon_py.openfast import rosco_files
    from discon_py.openfast.deck import Deck
    deck = Deck.read(rosco_files.umaine_semi_model())
    inputs = rc.deck_inputs(deck, "case")
    assert len(inputs["files"]) >= 60  # 7 module files, blade/tower files, 50 polars, the WAMIT prefix's files
    text = json.dumps(inputs["settings"])
    for name in ("IEA-15-240-RWT-UMaineSemi_ElastoDyn.dat", "IEA-15-240-RWT_ElastoDyn_blade.dat",
                 "IEA-15-240-RWT_AeroDyn15_Polar_49.dat", "IEA-15-240-RWT-UMaineSemi.3"):
        assert f'["{name}", "' in text, name
    assert inputs["settings"]["ServoDyn"]["DLL_FileName"] == "<controller>"
