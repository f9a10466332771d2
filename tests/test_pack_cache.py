"""The pack cache (discon_py.discon.pack_cache, csrc/pack_cache.c): a YAML file loaded before starts from its pack.

Every run is a fresh C host process (tests/c/host.c) loading the built library with dlopen, as ServoDyn
does, with ``DISCON_PY_PACK_CACHE`` naming a folder of the test (the suite turns the cache off elsewhere,
conftest.py).  The host's ``pyinit`` tells whether the library started Python: 1 after the Python path
(a miss), 0 when the turbine came from the cache.  A cached turbine must be the YAML path's: the same
commands bit for bit, the same messages, log and checkpoint behaviour; an edited parameter file or
table, a file that appears, a corrupt or stale entry each miss, and the start-up is as without a cache.
"""
from __future__ import annotations

import hashlib
import os
import shutil
import struct
from pathlib import Path

import numpy as np
import pytest
from host_runner import run_host
from library_support import (
    controller_commands,
    full_features,
    input_sequence,
    load_params,
    step_lines,
    watch_line,
    write_parameters,
)

from discon_py.discon import pack, pack_cache
from discon_py.discon.pack_cache import Kind, read_entry
from discon_py.params.parameter_file import load
from discon_py.params.record import P

DT = 0.02
ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "src" / "discon_py" / "data" / "Cp_Ct_Cq.IEA15MW.txt"
WAVES = ROOT / "src" / "discon_py" / "data" / "IEA-15-240-RWT-UMaineSemi.heading0.3"


def script(*lines: str) -> str:
    return "\n".join(lines) + "\n"


def commands(run, turbine: int = 0) -> np.ndarray:
    return np.array([c.values for c in run.of(turbine) if c.istatus in (0, 1)], dtype=np.float32)


def pyinit(run) -> list[int]:
    return [int(line.split()[1]) for line in run.text.splitlines() if line.startswith("P ")]


def entries(folder: Path) -> list[Path]:
    return sorted(folder.glob(f"*{pack_cache.SUFFIX}")) if folder.is_dir() else []


def environment(cache, **extra) -> dict:
    env = dict(os.environ, **extra)
    if cache is None:
        env.pop(pack_cache.CACHE_VARIABLE, None)
    else:
        env[pack_cache.CACHE_VARIABLE] = str(cache)
    return env


@pytest.fixture
def case(tmp_path):
    """USFLOWT with every feature on, the wind estimator that reads the rotor table, a log row every step,
    its own copy of the table beside it: (parameters, YAML path, table path, cache folder)."""
    folder = tmp_path / "case"
    folder.mkdir()
    table = folder / "table.txt"
    shutil.copyfile(TABLE, table)
    ps = full_features(load_params("usflowt"), performance_table=str(table), wind_estimator="immersion_invariance",
                       log_enabled=True, log_decimation=1)
    yaml_path = write_parameters(ps, folder / "turbine.yaml")
    return load(yaml_path), yaml_path, table, tmp_path / "cache"


def turbine_run(host, library, yaml_path, root, seq, watch, env, *extra, workdir):
    """One process: the turbine's first call and steps, pyinit, ``extra`` lines, the final call."""
    return run_host(host, library, script("load", f"turbine 0 {yaml_path} {root}", watch, *step_lines(seq),
                                          "pyinit", *extra, "step -1"), workdir, env=env, name=Path(root).name)


def test_a_second_process_starts_from_the_cache_as_the_yaml_path_bit_for_bit(library, host, case, tmp_path):
    ps, yaml_path, _, cache = case
    seq = input_sequence(ps, 200, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    later_error = "step 1 3=0"  # a bad time step after the run: its avcMSG
    env = environment(cache)
    first = turbine_run(host, library, yaml_path, tmp_path / "Y", seq, watch, env, later_error, workdir=tmp_path)
    assert first.returncode == 0, first.stderr
    assert pyinit(first) == [1]
    assert len(entries(cache)) == 1, "the first call through Python writes the entry"
    second = turbine_run(host, library, yaml_path, tmp_path / "C", seq, watch, env, later_error, workdir=tmp_path)
    assert second.returncode == 0, second.stderr
    assert pyinit(second) == [0], "the second process starts from the cache: Python never started"
    np.testing.assert_array_equal(commands(first)[:200], expected)
    assert commands(second).view(np.uint32).tolist() == commands(first).view(np.uint32).tolist()
    # the same answers and messages, the later error's included (its root is the turbine's own)
    assert [(c.istatus, c.fail) for c in second.calls] == [(c.istatus, c.fail) for c in first.calls]
    assert [c.message.replace(str(tmp_path / "C"), "R") for c in second.calls] == \
           [c.message.replace(str(tmp_path / "Y"), "R") for c in first.calls]
    assert "record 3 (dt, s) = 0" in second.calls[-2].message and second.calls[-2].fail == -1
    # the same log, row for row
    assert (tmp_path / "C.discon_py.tsv").read_bytes() == (tmp_path / "Y.discon_py.tsv").read_bytes()
    assert len((tmp_path / "C.discon_py.tsv").read_text().splitlines()) == 2 + 201


def test_the_entry_records_the_files_the_load_read_and_the_package(library, host, case, tmp_path):
    ps, yaml_path, table, cache = case
    waves = tmp_path / "case" / "waves.3"
    shutil.copyfile(WAVES, waves)
    write_parameters(ps.replace(wave_excitation_file=str(waves)), yaml_path)
    seq = input_sequence(ps, 2, DT)
    watch, _ = watch_line(ps)
    run = turbine_run(host, library, yaml_path, tmp_path / "Y", seq, watch, environment(cache), workdir=tmp_path)
    assert run.returncode == 0 and all(c.fail == 0 for c in run.calls), run.stderr
    [path] = entries(cache)
    content = yaml_path.read_bytes()
    location = str(yaml_path).encode()
    assert path.name == pack_cache.entry_name(content, location)
    e = read_entry(path)
    assert (e["magic"], e["version"], e["pack_version"]) == (pack_cache.MAGIC, pack_cache.VERSION,
                                                             pack.FORMAT_VERSION)
    assert e["location"] == str(yaml_path) and e["content"] == hashlib.sha256(content).digest()
    assert e["source"] == str(yaml_path) and e["python"] == os.environ.get("DISCON_PY_PYTHON", "")
    deps = {p: (kind, value) for kind, p, value in e["dependencies"]}
    assert deps[str(yaml_path)] == (Kind.CONTENT, hashlib.sha256(content).digest())
    assert deps[str(table)] == (Kind.CONTENT, hashlib.sha256(table.read_bytes()).digest())
    assert deps[str(yaml_path) + ".discon_py.yaml"] == (Kind.ABSENT, None)  # the companion file looked for
    assert deps[str(waves)] == (Kind.REGULAR, None)  # checked to be a file, not read
    entry_py = ROOT / "src" / "discon_py" / "discon" / "entry.py"
    st = os.stat(entry_py)
    assert deps[str(entry_py)] == (Kind.IDENTITY, (st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns,
                                                   st.st_ctime_ns, st.st_mode))
    assert deps[str(entry_py.parent)][0] == Kind.IDENTITY
    assert not any("__pycache__" in p for p in deps)
    packed = tmp_path / "turbine.dpk"  # the pack inside is the one `discon-py pack` writes for the same file
    pack.write_pack(yaml_path, packed)
    assert e["pack"] == packed.read_bytes()


def _edit_yaml(ps, yaml_path, table):
    edited = ps.replace(kp=[-0.03, -0.01, -0.005])
    write_parameters(edited, yaml_path)


def _edit_table(ps, yaml_path, table):
    lines = table.read_text().splitlines(keepends=True)
    at = next(i for i, line in enumerate(lines) if line.startswith("# Power coefficient")) + 1
    while not lines[at].strip():
        at += 1
    lines[at] = "   ".join(f"{float(x) * 0.98:.6f}" for x in lines[at].split()) + "\n"  # a row of Cp, 2 % lower
    table.write_text("".join(lines))


def _companion_appears(ps, yaml_path, table):
    yaml_path.with_name(yaml_path.name + ".discon_py.yaml").write_text("# a file the load looked for\n")


EDITS = {"the YAML file": _edit_yaml, "its rotor table": _edit_table, "a file it looked for appears":
         _companion_appears}


@pytest.mark.parametrize("edit", sorted(EDITS))
def test_an_edited_file_is_a_miss_and_the_results_are_the_new_files(library, host, case, tmp_path, edit):
    ps, yaml_path, table, cache = case
    seq = input_sequence(ps, 100, DT)
    watch, names = watch_line(ps)
    env = environment(cache)
    old_record = ps.record()
    warm = turbine_run(host, library, yaml_path, tmp_path / "W", seq, watch, env, workdir=tmp_path)
    assert pyinit(warm) == [1] and len(entries(cache)) == 1
    EDITS[edit](ps, yaml_path, table)
    now = load(yaml_path)
    if edit != "a file it looked for appears":
        assert now.record().tobytes() != old_record.tobytes(), "the edit changes the controller"
    expected, _ = controller_commands(now, seq, names)
    miss = turbine_run(host, library, yaml_path, tmp_path / "M", seq, watch, env, workdir=tmp_path)
    assert miss.returncode == 0, miss.stderr
    assert pyinit(miss) == [1], "an edited file must not start from the old entry"
    assert all(c.fail == 0 for c in miss.calls), [c.message for c in miss.calls if c.fail]
    np.testing.assert_array_equal(commands(miss), expected)
    again = turbine_run(host, library, yaml_path, tmp_path / "A", seq, watch, env, workdir=tmp_path)
    assert pyinit(again) == [0], "the miss wrote the entry of the files as they are now"
    np.testing.assert_array_equal(commands(again), expected)


def _rechecksum(body: bytes) -> bytes:
    return body + hashlib.sha256(body).digest()


def _stale_pack_build(data: bytes) -> bytes:
    """The pack inside with another build hash (its own checksum and the entry's made right)."""
    e = read_entry_bytes(data)
    p, inner = e["offset_of_pack"], bytearray(e["pack"])
    fields = list(pack.HEAD.unpack_from(inner))
    fields[10] = b"feedface"
    inner[:pack.HEAD.size] = pack.HEAD.pack(*fields)
    inner[-8:] = struct.pack("<Q", pack.fnv1a(bytes(inner[:-8])))
    return _rechecksum(data[:p] + bytes(inner))


def _package_source_touched(data: bytes) -> bytes:
    """A package source's recorded modification time one second off (an edit since the entry)."""
    e = read_entry_bytes(data)
    p = pack_cache.HEAD.size + len(e["location"].encode()) + len(e["source"].encode()) + len(e["python"].encode())
    body = bytearray(data[:-32])
    for kind, path, _ in e["dependencies"]:
        if kind == Kind.IDENTITY and path.endswith("law/step.py"):
            fields = list(struct.unpack_from("<QQqqqq", body, p + 8))
            fields[3] += 10**9
            struct.pack_into("<QQqqqq", body, p + 8, *fields)
            return _rechecksum(bytes(body))
        p += pack_cache.DEPENDENCY.size + len(os.fsencode(path))
    raise AssertionError("no law/step.py among the entry's dependencies")


def _other_version(data: bytes) -> bytes:
    fields = list(pack_cache.HEAD.unpack_from(data))
    fields[1] = pack_cache.VERSION + 1
    return _rechecksum(pack_cache.HEAD.pack(*fields) + data[pack_cache.HEAD.size:-32])


def _other_record(data: bytes) -> bytes:
    """A record slot changed inside an otherwise well-formed entry (its checksums made right): refused by the
    pack's own range checks, so the Python path runs."""
    e = read_entry_bytes(data)
    p, inner = e["offset_of_pack"], bytearray(e["pack"])
    n_params = pack.HEAD.unpack_from(inner)[2]
    struct.pack_into("<d", inner, len(inner) - 8 - 8 * n_params + 8 * int(P.rated_rotor_speed), 50.0)
    inner[-8:] = struct.pack("<Q", pack.fnv1a(bytes(inner[:-8])))
    return _rechecksum(data[:p] + bytes(inner))


def read_entry_bytes(data: bytes) -> dict:
    import tempfile
    with tempfile.NamedTemporaryFile(suffix=pack_cache.SUFFIX) as f:
        f.write(data)
        f.flush()
        return read_entry(f.name)


CORRUPTIONS = {
    "a flipped byte in the pack": lambda d: d[:-500] + bytes([d[-500] ^ 1]) + d[-499:],
    "a flipped byte in the checksum": lambda d: d[:-1] + bytes([d[-1] ^ 1]),
    "truncated": lambda d: d[:len(d) // 2],
    "empty": lambda d: b"",
    "another cache format version": _other_version,
    "a pack for another build": _stale_pack_build,
    "a package source edited since": _package_source_touched,
    "a record slot out of its range": _other_record,
}


@pytest.mark.parametrize("corruption", sorted(CORRUPTIONS))
def test_a_corrupt_or_stale_entry_is_a_miss_never_an_error(library, host, case, tmp_path, corruption):
    ps, yaml_path, _, cache = case
    seq = input_sequence(ps, 50, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    env = environment(cache)
    turbine_run(host, library, yaml_path, tmp_path / "W", seq, watch, env, workdir=tmp_path)
    [path] = entries(cache)
    good = path.read_bytes()
    path.write_bytes(CORRUPTIONS[corruption](good))
    run = turbine_run(host, library, yaml_path, tmp_path / "B", seq, watch, env, workdir=tmp_path)
    assert run.returncode == 0, run.stderr
    assert all(c.fail == 0 for c in run.calls), [c.message for c in run.calls if c.fail]
    assert pyinit(run) == [1], "a bad entry is not used: the Python path ran"
    np.testing.assert_array_equal(commands(run), expected)
    assert path.read_bytes() == good, "the miss wrote the entry again, as it was"


def test_a_cache_that_cannot_be_written_leaves_the_start_up_as_it_was(library, host, case, tmp_path):
    """The cache's folder cannot be made (its parent is a file; as root, permissions would not stop a write):
    both turbines start through Python, one line on stderr says the entry was not written."""
    ps, yaml_path, _, _ = case
    blocker = tmp_path / "not_a_folder"
    blocker.write_text("")
    seq = input_sequence(ps, 30, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    run = run_host(host, library, script(
        "load", f"turbine 0 {yaml_path} {tmp_path}/U0", watch, *step_lines(seq),
        f"turbine 1 {yaml_path} {tmp_path}/U1", watch, *step_lines(seq), "pyinit"), tmp_path,
        env=environment(blocker / "packs"))
    assert run.returncode == 0, run.stderr
    assert all(c.fail == 0 for c in run.calls), [c.message for c in run.calls if c.fail]
    np.testing.assert_array_equal(commands(run, 0), expected)
    np.testing.assert_array_equal(commands(run, 1), expected)
    said = [line for line in run.stderr.splitlines() if "pack cache entry" in line]
    assert len(said) == 1 and "was not written" in said[0] and str(blocker) in said[0], run.stderr


def test_an_entry_in_a_read_only_folder_is_used(library, host, case, tmp_path):
    ps, yaml_path, _, cache = case
    seq = input_sequence(ps, 30, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    env = environment(cache)
    turbine_run(host, library, yaml_path, tmp_path / "W", seq, watch, env, workdir=tmp_path)
    [path] = entries(cache)
    path.chmod(0o444)
    cache.chmod(0o555)
    try:
        run = turbine_run(host, library, yaml_path, tmp_path / "R", seq, watch, env, workdir=tmp_path)
    finally:
        cache.chmod(0o755)
    assert pyinit(run) == [0]
    np.testing.assert_array_equal(commands(run), expected)


@pytest.mark.parametrize("off", ["off", "0", " OFF ", "false"])
def test_the_switch_turns_the_cache_off(library, host, case, tmp_path, off):
    """With the variable unset the default folder (~/.cache/discon_py/packs, HOME of the test) is used;
    with it off, neither looked up nor written."""
    ps, yaml_path, _, _ = case
    home = tmp_path / "home"
    home.mkdir()
    seq = input_sequence(ps, 20, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    default = home / ".cache" / "discon_py" / "packs"
    warm = turbine_run(host, library, yaml_path, tmp_path / "W", seq, watch, environment(None, HOME=str(home)),
                       workdir=tmp_path)
    assert pyinit(warm) == [1] and len(entries(default)) == 1
    hit = turbine_run(host, library, yaml_path, tmp_path / "H", seq, watch, environment(None, HOME=str(home)),
                      workdir=tmp_path)
    assert pyinit(hit) == [0]
    switched = turbine_run(host, library, yaml_path, tmp_path / "S", seq, watch, environment(off, HOME=str(home)),
                           workdir=tmp_path)
    assert pyinit(switched) == [1], "the cache is off: the Python path runs"
    np.testing.assert_array_equal(commands(switched), expected)
    entries(default)[0].unlink()
    turbine_run(host, library, yaml_path, tmp_path / "N", seq, watch, environment(off, HOME=str(home)),
                workdir=tmp_path)
    assert entries(default) == [], "nothing written with the cache off"


def test_a_step_choice_is_left_to_the_python_path(library, host, case, tmp_path):
    """DISCON_PY_STEP (other than "compiled") is a miss: the Python path honours or refuses it."""
    ps, yaml_path, _, cache = case
    seq = input_sequence(ps, 5, DT)
    watch, _ = watch_line(ps)
    turbine_run(host, library, yaml_path, tmp_path / "W", seq, watch, environment(cache), workdir=tmp_path)
    bad = turbine_run(host, library, yaml_path, tmp_path / "B", seq, watch,
                      environment(cache, DISCON_PY_STEP="bogus"), workdir=tmp_path)
    assert bad.calls[0].fail == -1 and "DISCON_PY_STEP = 'bogus'" in bad.calls[0].message, bad.calls[0].message
    compiled = turbine_run(host, library, yaml_path, tmp_path / "C", seq, watch,
                           environment(cache, DISCON_PY_STEP="compiled"), workdir=tmp_path)
    assert pyinit(compiled) == [0] and all(c.fail == 0 for c in compiled.calls)


def _checkpoint_with_parameter(path: Path, slot: int, value: float) -> None:
    """Rewrite a checkpoint (csrc/checkpoint.c) with one record slot changed, its checksum made right."""
    data = bytearray(path.read_bytes())
    head = struct.Struct("<8sIIIIqii")
    _, n_params, n_state, n_layout, n_file, _, _, _ = head.unpack_from(data)
    first = head.size + n_layout + n_file
    struct.pack_into("<d", data, first + 8 * slot, value)
    data[-8:] = struct.pack("<Q", pack.fnv1a(bytes(data[:-8])))
    path.write_bytes(bytes(data))


def test_a_cached_turbine_restarts_as_the_yaml_path(library, host, case, tmp_path):
    """A checkpoint (iStatus -8) of the YAML path's turbine restores (-9) into a cached turbine with the same
    commands after it; a refused restart says what the YAML path says, and the turbine runs on."""
    ps, yaml_path, _, cache = case
    seq = input_sequence(ps, 60, DT)
    watch, _ = watch_line(ps)
    root = tmp_path / "K"
    env = environment(cache)
    written = run_host(host, library, script(
        "load", f"turbine 0 {yaml_path} {root}", watch, *step_lines(seq, 0, 30), "step -8",
        *step_lines(seq, 30, 60, start_status=1), "step -1"), tmp_path, env=env, name="written")
    assert all(c.fail == 0 for c in written.calls), [c.message for c in written.calls if c.fail]
    after_checkpoint = commands(written)[30:60]
    restore = script("load", f"turbine 0 {yaml_path} {root}", watch, *step_lines(seq, 0, 5), "pyinit", "step -9",
                     *step_lines(seq, 30, 60, start_status=1), "pyinit", "step -1")
    cached = run_host(host, library, restore, tmp_path, env=env, name="cached")
    assert cached.returncode == 0, cached.stderr
    assert all(c.fail == 0 for c in cached.calls), [c.message for c in cached.calls if c.fail]
    assert pyinit(cached) == [0, 1], "from the cache; Python starts for the restart's checks"
    restored = np.array([c.values for c in cached.calls if c.istatus == 1], dtype=np.float32)[-30:]
    assert restored.view(np.uint32).tolist() == after_checkpoint.view(np.uint32).tolist()

    _checkpoint_with_parameter(root.with_name(root.name + ".discon_py.chkp"), int(P.rated_rotor_speed), 1.0)
    refused = script("load", f"turbine 0 {yaml_path} {root}", watch, *step_lines(seq, 0, 5), "pyinit", "step -9",
                     *step_lines(seq, 5, 8, start_status=1), "step -1")
    from_cache = run_host(host, library, refused, tmp_path, env=env, name="from_cache")
    yaml_path_run = run_host(host, library, refused, tmp_path, env=environment("off"), name="yaml_path")
    assert pyinit(from_cache) == [0] and pyinit(yaml_path_run) == [1]
    answers = [[(c.istatus, c.fail, c.message) for c in run.calls] for run in (from_cache, yaml_path_run)]
    assert answers[0] == answers[1]
    [minus9] = [a for a in answers[0] if a[0] == -9]
    assert minus9[1] == -1 and "refused: the checkpoint's parameter turbine.rated_rotor_speed = 1.0" in minus9[2] \
        and f"a restart takes the parameters of {yaml_path}" in minus9[2], minus9
    assert [a[1] for a in answers[0] if a[0] == 1] == [0] * 7, "a refused restart leaves the turbine running"


def test_the_pack_only_library_does_not_use_the_cache(library, pack_library, host, case, tmp_path):
    ps, yaml_path, _, cache = case
    seq = input_sequence(ps, 3, DT)
    watch, _ = watch_line(ps)
    env = environment(cache)
    turbine_run(host, library, yaml_path, tmp_path / "W", seq, watch, env, workdir=tmp_path)
    assert len(entries(cache)) == 1
    run = turbine_run(host, pack_library, yaml_path, tmp_path / "P", seq, watch, env, workdir=tmp_path)
    assert run.calls[0].fail == -1 and "not a pack, and this is discon_py's pack-only library" in \
        run.calls[0].message, run.calls[0].message


def test_a_root_the_yaml_path_refuses_is_refused_alike(library, host, case, tmp_path):
    """avcOUTNAME /dev/null.SrvD: its root names a device, which the Python path refuses; a warm cache
    changes nothing (the same answer and message)."""
    ps, yaml_path, _, cache = case
    seq = input_sequence(ps, 3, DT)
    watch, _ = watch_line(ps)
    env = environment(cache)
    turbine_run(host, library, yaml_path, tmp_path / "W", seq, watch, env, workdir=tmp_path)
    assert len(entries(cache)) == 1
    runs = [turbine_run(host, library, yaml_path, "/dev/null", seq, watch, environment(c), workdir=tmp_path)
            for c in (cache, "off")]
    answers = [[(c.fail, c.message) for c in run.calls] for run in runs]
    assert answers[0] == answers[1]
    assert answers[0][0][0] == -1 and "avcOUTNAME's root '/dev/null' is a character device" in answers[0][0][1]


def test_a_rosco_discon_in_is_cached_too(library, host, tmp_path):
    """A ROSCO DISCON.IN (its rotor table beside it, no companion file): the second process starts from the
    cache, bit for bit; the companion file appearing is a miss."""
    from conftest import rosco_root
    from discon_py.rosco import convert
    source = rosco_root() / "Examples" / "Test_Cases" / "NREL-5MW"
    folder = tmp_path / "nrel"
    shutil.copytree(source, folder)
    discon_in = folder / "DISCON.IN"
    ps = convert.read(discon_in)
    seq = input_sequence(ps, 100, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    cache = tmp_path / "cache"
    env = environment(cache)
    first = turbine_run(host, library, discon_in, tmp_path / "D1", seq, watch, env, workdir=tmp_path)
    second = turbine_run(host, library, discon_in, tmp_path / "D2", seq, watch, env, workdir=tmp_path)
    assert (pyinit(first), pyinit(second)) == ([1], [0])
    assert all(c.fail == 0 for c in first.calls + second.calls)
    np.testing.assert_array_equal(commands(first), expected)
    assert commands(second).view(np.uint32).tolist() == commands(first).view(np.uint32).tolist()
    [entry] = entries(cache)
    kinds = {p: kind for kind, p, _ in read_entry(entry)["dependencies"]}
    assert kinds[str(discon_in)] == Kind.CONTENT and kinds[str(discon_in) + ".discon_py.yaml"] == Kind.ABSENT
    assert any(kind == Kind.CONTENT and p != str(discon_in) and p.startswith(str(folder)) for p, kind in kinds.items())
    (folder / "DISCON.IN.discon_py.yaml").write_text("{}\n")
    third = turbine_run(host, library, discon_in, tmp_path / "D3", seq, watch, env, workdir=tmp_path)
    assert pyinit(third) == [1], "the companion file appeared: the load may differ, a miss"


def test_a_relative_accinfile_is_keyed_on_its_absolute_spelling(library, host, case, tmp_path):
    """accINFILE relative to the host's working folder: the same spelling from the same folder hits; the
    same file spelt otherwise ("./case/...") has an entry of its own (a miss, then a hit)."""
    ps, yaml_path, _, cache = case
    seq = input_sequence(ps, 20, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    env = environment(cache)
    relative = yaml_path.relative_to(tmp_path)
    runs = [turbine_run(host, library, spelling, tmp_path / f"R{k}", seq, watch, env, workdir=tmp_path)
            for k, spelling in enumerate((relative, relative, f"./{relative}", f"./{relative}"))]
    assert [pyinit(run) for run in runs] == [[1], [0], [1], [0]]
    for run in runs:
        np.testing.assert_array_equal(commands(run), expected)
    assert sorted(read_entry(e)["location"] for e in entries(cache)) == \
           sorted([f"{tmp_path}/{relative}", f"{tmp_path}/./{relative}"])
