"""Issue 18: what an outside fuzz campaign found, each fixed and kept fixed.

* a crafted checkpoint (a valid checksum anyone can recompute) is an input
  file: its parameters must be the parameter file's, validated, and its state
  must be finite, within float32 range and within the law's bounds;
* an input file that is not a regular file (/dev/zero, a FIFO without a
  writer, a directory) or is too large is refused at once, naming it;
* the turbine registry frees a slot on the final call and on a failed start;
* a message quotes at most 200 characters of a root, and a call answering
  aviFAIL = 0 leaves avcMSG empty.

Every host run has a timeout: a regression that hangs fails instead.
"""
from __future__ import annotations

import os
import re
import struct
import threading
from pathlib import Path

import numpy as np
import pytest
from host_runner import run_host
from library_support import input_sequence, load_params, step_lines, watch_line, write_parameters

from discon_py.errors import MAX_INPUT_BYTES, MAX_TABLE_BYTES, ParameterError

DT = 0.02
TIMEOUT = 60.0
HEAD = struct.Struct("<8sIIIIqii")  # csrc/discon_py_internal.h: struct checkpoint_head


def script(*lines: str) -> str:
    return "\n".join(lines) + "\n"


def _fnv1a(data: bytes) -> int:
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def craft(source: Path, target: Path, params=None, state=None) -> Path:
    """A copy of a checkpoint with parameter slots ({slot: value}) or every state slot
    (a value) changed, and its checksum recomputed: a valid file."""
    data = bytearray(source.read_bytes())
    _, n_params, n_state, hash_len, file_len, _, _, _ = HEAD.unpack_from(data)
    first = HEAD.size + hash_len + file_len
    values = np.frombuffer(bytes(data[first:first + 8 * (n_params + n_state)]), dtype="<f8").copy()
    for slot, value in (params or {}).items():
        values[slot] = value
    if state is not None:
        values[n_params:] = state
    data[first:first + values.nbytes] = values.tobytes()
    data[-8:] = _fnv1a(bytes(data[:-8])).to_bytes(8, "little")
    target.write_bytes(bytes(data))
    return target


@pytest.fixture(scope="module")
def usflowt(tmp_path_factory):
    d = tmp_path_factory.mktemp("params")
    ps = load_params("usflowt")
    return ps, write_parameters(ps, d / "usflowt.yaml")


def test_crafted_checkpoints_are_refused_naming_the_key_or_slot(library, host, usflowt, tmp_path):
    """pitch_max = 10 in a checkpoint made the old library command 1.70 rad with
    aviFAIL 0; every state slot 1e300 made it answer 0 and then write +inf to
    records 45 and 47. Both are refused, naming the checkpoint and the key or slot,
    in a new process (OpenFAST's restart) and in place (the running turbine runs on)."""
    from discon_py.params.record import P
    ps, path = usflowt
    n, k = 60, 30
    seq = input_sequence(ps, n, DT, seed=3)
    watch, _ = watch_line(ps)
    lines = step_lines(seq)
    ck = tmp_path / "sim.dll.chkp"
    write = run_host(host, library, script("load", f"turbine 0 {path} {tmp_path}/CK", watch, *lines[:k],
                                           f"infile {ck}", "step -8"), tmp_path, name="write", timeout=TIMEOUT)
    assert write.returncode == 0 and write.calls[-1].fail == 0, write.stderr
    wide = craft(ck, tmp_path / "pitch_max.dll.chkp", params={int(P.pitch_max): 10.0})
    huge = craft(ck, tmp_path / "huge.dll.chkp", state=1e300)
    for crafted, named in ((wide, "actuators.pitch_max = 10.0"), (huge, "state slot initialised = 1e+300")):
        run = run_host(host, library, script(
            "load", f"turbine 0 {crafted} {tmp_path}/R_{crafted.stem}", watch, "step -9", f"infile {path}",
            *step_lines(seq, k, k + 5, start_status=1)), tmp_path, name=f"restart_{crafted.stem}", timeout=TIMEOUT)
        assert run.returncode == 0, run.stderr
        first = run.calls[0]
        assert first.fail == -1 and str(crafted) in first.message and named in first.message, first.message
        # the turbine did not start: its later calls answer the reason, and no command was written
        assert all(c.fail == -1 and c.message == first.message for c in run.calls[1:]), [c.message for c in run.calls]
        assert all(np.all(c.values[:2] == 0) for c in run.calls)
        # in place: refused, and the running turbine steps on as if nothing happened
        in_place = run_host(host, library, script(
            "load", f"turbine 0 {path} {tmp_path}/P_{crafted.stem}", watch, *lines[:k], f"infile {crafted}",
            "step -9", f"infile {path}", *lines[k:]), tmp_path, name=f"in_place_{crafted.stem}", timeout=TIMEOUT)
        reference = run_host(host, library, script("load", f"turbine 0 {path} {tmp_path}/REF", watch, *lines),
                             tmp_path, name="reference", timeout=TIMEOUT)
        refused = [c for c in in_place.calls if c.istatus == -9]
        assert refused[0].fail == -1 and named in refused[0].message, refused[0].message
        steps = [c for c in in_place.calls if c.istatus != -9]
        assert all(c.fail == 0 for c in steps)
        assert np.array_equal(np.array([c.values for c in steps]), np.array([c.values for c in reference.calls]))
    # the genuine checkpoint still restores
    good = run_host(host, library, script("load", f"turbine 0 {ck} {tmp_path}/GOOD", watch, "step -9",
                                          f"infile {path}", *step_lines(seq, k, n, start_status=1)),
                    tmp_path, name="good", timeout=TIMEOUT)
    assert [c.fail for c in good.calls] == [0] * (1 + n - k), [c.message for c in good.calls]


def test_a_state_slot_outside_the_laws_bounds_is_refused(library, host, usflowt, tmp_path):
    """Finite and within float32 range is not enough: the last pitch command (the rate
    limit starts from it, a held call repeats it) must lie within the pitch limits."""
    from discon_py.law.state import S
    from discon_py.params.record import RECORD_SIZE
    ps, path = usflowt
    seq = input_sequence(ps, 20, DT, seed=4)
    watch, _ = watch_line(ps)
    ck = tmp_path / "b.dll.chkp"
    run_host(host, library, script("load", f"turbine 0 {path} {tmp_path}/B", watch, *step_lines(seq),
                                   f"infile {ck}", "step -8"), tmp_path, name="write", timeout=TIMEOUT)
    crafted = craft(ck, tmp_path / "pitch_state.dll.chkp", params={RECORD_SIZE + int(S.pitch_command): 3.0})
    run = run_host(host, library, script("load", f"turbine 0 {crafted} {tmp_path}/B2", "step -9"), tmp_path,
                   name="restart", timeout=TIMEOUT)
    assert run.calls[0].fail == -1 and "state slot pitch_command = 3.0" in run.calls[0].message \
        and str(crafted) in run.calls[0].message, run.calls[0].message


def test_no_command_beyond_float32_range_is_written(library):
    """The last line of defence at the record write: the law checks its commands in
    float64, where 1e300 is finite; stored as float32 it would be +inf. A call that
    holds a command of 1e300 (a NaN input) writes nothing and answers the fault."""
    import ctypes

    from discon_py.discon.record_map import discon_step
    from discon_py.law.faults import STEP_COMPLETED, Fault
    from discon_py.law.signals import IO_OUTPUTS, O
    from discon_py.law.state import STATE_SIZE, S
    ps = load_params("usflowt")
    record = np.ascontiguousarray(ps.record())
    state = np.zeros(STATE_SIZE)
    swap = np.zeros(3300, dtype=np.float32)
    swap[128], swap[2], swap[19], swap[20] = 3300, DT, 50.0, 50.0 / ps["gearbox_ratio"]
    f = ctypes.CFUNCTYPE(ctypes.c_int32, *[ctypes.c_void_p] * 1, ctypes.c_int32, *[ctypes.c_void_p] * 4)(
        discon_step.address)
    io = state[int(S.inputs):]
    ptr = lambda a, off=0: a.ctypes.data + 8 * off  # noqa: E731
    assert f(swap.ctypes.data, 3300, record.ctypes.data, state.ctypes.data, ptr(state, int(S.inputs)),
             ptr(state, int(S.inputs))) == STEP_COMPLETED
    swap[44] = swap[46] = -5.0  # the host's values, which must stay
    io[IO_OUTPUTS + int(O.torque_command)] = 1e300
    swap[19] = np.nan
    r = f(swap.ctypes.data, 3300, record.ctypes.data, state.ctypes.data, ptr(state, int(S.inputs)),
          ptr(state, int(S.inputs)))
    assert r == int(Fault.NONFINITE_COMMAND) + STEP_COMPLETED
    assert swap[44] == -5.0 and swap[46] == -5.0 and np.all(np.isfinite(swap[41:45]))


def _not_regular(tmp_path: Path) -> dict[str, tuple[Path, str]]:
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    big = tmp_path / "big.yaml"
    big.write_bytes(b"# padding\n" * (MAX_INPUT_BYTES // 10 + 1))
    folder = tmp_path / "folder.yaml"
    folder.mkdir()
    return {"zero": (Path("/dev/zero"), "a character device"), "fifo": (fifo, "a FIFO"),
            "folder": (folder, "a directory"), "big": (big, f"at most {MAX_INPUT_BYTES} bytes")}


def test_input_files_that_are_not_regular_or_too_large_are_refused_at_once(library, host, usflowt, tmp_path):
    """accINFILE = /dev/zero or a FIFO without a writer made the old iStatus 0 never
    return; a directory or an oversized file are refused as well; so are a rotor
    table and a checkpoint of those kinds."""
    ps, path = usflowt
    cases = _not_regular(tmp_path)
    table_fifo = tmp_path / "table.fifo"
    os.mkfifo(table_fifo)
    text, n = re.subn(r"performance_table: [^,}\n]+", f"performance_table: {table_fifo}", path.read_text())
    assert n == 1
    with_fifo_table = tmp_path / "table_fifo.yaml"
    with_fifo_table.write_text(text)
    cases["table"] = (with_fifo_table, "a FIFO")
    ck_fifo = tmp_path / "ck.dll.chkp"
    os.mkfifo(ck_fifo)
    body = ["load"]
    for k, (name, (infile, _)) in enumerate(cases.items()):
        body += [f"turbine {k} {infile} {tmp_path}/{name}", "step 0 2=0 3=0.02 20=50"]
    ck_zero = tmp_path / "zero.dll.chkp"
    ck_zero.symlink_to("/dev/zero")
    body += [f"turbine 9 {ck_fifo} {tmp_path}/ckfifo", "step -9", f"turbine 10 {ck_zero} {tmp_path}/ckzero",
             "step -9"]
    run = run_host(host, library, script(*body), tmp_path, timeout=TIMEOUT)
    assert run.returncode == 0, run.stderr
    for call, (name, (infile, reason)) in zip(run.calls, cases.items()):
        assert call.fail == -1 and reason in call.message, (name, call.message)
        assert str(table_fifo if name == "table" else infile) in call.message, (name, call.message)
    assert run.calls[-2].fail == -1 and str(ck_fifo) in run.calls[-2].message and "a FIFO" in run.calls[-2].message
    assert run.calls[-1].fail == -1 and "a character device" in run.calls[-1].message


def _within(seconds: float, fn):
    """fn() in a thread; its result or exception, or a failure if it takes longer."""
    out = {}

    def target():
        try:
            out["value"] = fn()
        except BaseException as e:  # noqa: BLE001
            out["error"] = e
    thread = threading.Thread(target=target, daemon=True)
    thread.start()
    thread.join(seconds)
    assert not thread.is_alive(), f"still reading after {seconds} s"
    return out


def test_the_python_readers_refuse_what_is_not_a_regular_file(tmp_path):
    from discon_py.aero.performance_table import read_performance_table
    from discon_py.params.parameter_file import load
    cases = _not_regular(tmp_path)
    big_table = tmp_path / "big_table.txt"
    big_table.write_bytes(b"# padding\n" * (MAX_TABLE_BYTES // 10 + 1))
    for reader in (load, read_performance_table):
        if reader is read_performance_table:
            cases["big"] = (big_table, f"at most {MAX_TABLE_BYTES} bytes")
        for name, (path, reason) in cases.items():
            out = _within(10, lambda: reader(path))  # noqa: B023
            e = out.get("error")
            assert isinstance(e, ParameterError) and str(path) in str(e) and reason in str(e), (name, out)


def test_a_companion_file_that_is_a_fifo_is_refused(tmp_path):
    from conftest import require_rosco
    rosco = require_rosco()
    from rosco_reference import write_discon_in

    from discon_py.rosco import convert
    source = Path(rosco.__file__).resolve().parent.parent / "Examples" / "Test_Cases" / "NREL-5MW" / "DISCON.IN"
    discon = write_discon_in(source, tmp_path / "DISCON.IN", {"VS_ControlMode": "1", "WE_Mode": "0",
                                                              "PS_Mode": "0", "PA_Mode": "0"})
    os.mkfifo(convert.default_companion_path(discon))
    e = _within(10, lambda: convert.read(discon)).get("error")
    assert isinstance(e, ParameterError) and "a FIFO" in str(e) and ".discon_py.yaml" in str(e), e


def test_ten_thousand_roots_opened_and_closed_in_turn(library, host, usflowt, tmp_path):
    """The old registry kept every root it saw: from the 4097th on, every new one was
    refused. Closed turbines and failed starts now free their slot; memory stays flat."""
    ps, path = usflowt
    missing = tmp_path / "missing.yaml"
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {tmp_path}/warm", "set 3 0.02", "set 20 50", "set 21 0.5",
        f"cycle 500 {tmp_path}/a", "rss",
        f"cycle 9500 {tmp_path}/b", "rss",
        f"turbine 1 {missing} {tmp_path}/m", f"cycle 5000 {tmp_path}/f",   # failed starts free their slot too
        "use 0", f"cycle 10 {tmp_path}/c", "rss"), tmp_path, timeout=240)
    assert run.returncode == 0, run.stderr
    cycles = [line.split() for line in run.text.splitlines() if line.startswith("C ")]
    assert cycles[0] == ["C", "500", "1000", "0"] and cycles[1] == ["C", "9500", "19000", "0"], run.text[-2000:]
    assert cycles[2] == ["C", "5000", "0", "10000"]                      # each start fails, and its -1 answers why
    assert cycles[3] == ["C", "10", "20", "0"]
    before, after, last = run.rss_kb
    # 9500 turbines opened and closed after a warm-up of 500: the resident set may move by a
    # few allocator arenas (4 MB), not by the ~22 MB the old registry kept for 9500 roots
    # (a struct turbine is about 2.3 kB, its failure buffer 2 kB of it)
    assert after - before < 4096, run.rss_kb
    assert last - before < 4096, run.rss_kb


def test_more_than_4096_open_turbines_is_a_clear_error(library, host, usflowt, tmp_path):
    """The bound that remains: 4096 turbines open at once; the 4097th is refused, saying
    so, and once one closes, a new root is accepted."""
    ps, path = usflowt
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {tmp_path}/x", "set 3 0.02", "set 20 50", "set 21 0.5",
        f"cycle 4096 {tmp_path}/o open", f"turbine 1 {path} {tmp_path}/extra", "step 0 3=0.02 20=50",  # 4097th
        "use 0", "step -1",                                                         # one closes (o4095)
        "use 1", "step 0 3=0.02 20=50", "step -1"), tmp_path, timeout=240)
    assert run.returncode == 0, run.stderr
    cycles = [line for line in run.text.splitlines() if line.startswith(("C ", "F "))]
    assert cycles == ["C 4096 4096 0"], cycles
    refused, closed, accepted, _ = run.calls
    assert refused.fail == -1 and "4096 turbines are open in this process" in refused.message, refused.message
    assert closed.fail == 0 and accepted.fail == 0, (closed.message, accepted.message)


def test_long_roots_are_quoted_short_and_avcmsg_is_cleared_on_success(library, host, usflowt, tmp_path):
    ps, path = usflowt
    root = str(tmp_path / ("r" * 50_000))
    seq = input_sequence(ps, 3, DT)
    run = run_host(host, library, script(
        "load", "check on",
        f"turbine 0 {path} {root}", "step 1 2=0 3=0.02",                  # before initialisation
        "step -1",                                                        # not running
        *step_lines(seq),                                                 # runs, aviFAIL 0
        f"turbine 1 {path} {root}", "step 0 2=0 3=0.02 20=50",            # a second array claims the root
        "use 0", "step 1 2=0.06 3=0.02 20=nan",                           # a fault: the prefix quotes the root
        "step 1 2=0.08 3=0.02 20=50"),                                    # aviFAIL 0 after a failure
        tmp_path, timeout=TIMEOUT)
    assert run.returncode == 0, run.stderr
    failed = [c for c in run.calls if c.fail != 0]
    assert len(failed) >= 4
    for c in failed[:4]:
        assert len(c.message) < 1000 and "r..." in c.message and "r" * 201 not in c.message, c.message[:300]
    assert run.calls[-1].fail == 0
    assert not run.violations, run.violations  # avcMSG empty after every call answering 0


def test_a_parameter_file_is_parsed_again_only_when_a_file_it_read_changed(usflowt, tmp_path):
    """The reuse that lets a host open thousands of turbines: the same validated set while
    the file, its rotor table and its (absent) companion are unchanged; a new one otherwise."""
    from discon_py.discon import entry
    ps, _ = usflowt
    path = write_parameters(ps, tmp_path / "p.yaml")
    first = entry.load_parameters(path)
    assert entry.load_parameters(path) is first
    path.write_text(path.read_text().replace("pitch_max: 1.5708", "pitch_max: 1.5"))
    second = entry.load_parameters(path)
    assert second is not first and second["pitch_max"] == 1.5
    companion = Path(str(path) + ".discon_py.yaml")
    companion.write_text("")
    assert entry.load_parameters(path) is not second          # a companion appeared: loaded again
    os.remove(path)
    with pytest.raises(ParameterError, match="No such file"):
        entry.load_parameters(path)


# --------------------------------------------------------------------- issue 30: errors that name their cause
def _semi_discon_in(tmp_path: Path, changes: dict | None = None, name: str = "DISCON.IN") -> Path:
    from conftest import require_rosco
    from rosco_reference import write_discon_in
    rosco = require_rosco()
    source = (Path(rosco.__file__).resolve().parent.parent / "Examples" / "Test_Cases" / "IEA-15-240-RWT"
              / "IEA-15-240-RWT-UMaineSemi" / "IEA-15-240-RWT-UMaineSemi_DISCON.IN")
    return write_discon_in(source, tmp_path / name, {"VS_ControlMode": "1", "WE_Mode": "0", "PS_Mode": "0",
                                                     "PA_Mode": "0", **(changes or {})})


def _with_table(discon: Path, table: Path, out: Path) -> Path:
    text, n = re.subn(r'^"[^"]*"(\s+!\s*PerfFileName)', f'"{table}"\\1', discon.read_text(), flags=re.M)
    assert n == 1
    out.write_text(text)
    return out


def _refusal(path: Path) -> ParameterError:
    from discon_py.discon.entry import load_parameters
    out = _within(20, lambda: load_parameters(path))
    e = out.get("error")
    assert isinstance(e, ParameterError), out
    return e


def test_a_performance_table_at_fault_is_refused_naming_perffilename_and_the_fault(tmp_path):
    """A DISCON.IN whose PerfFileName is empty, truncated, NaN-laden or not a table was refused as
    'turbine.rated_wind_speed: ... missing key'."""
    discon = _semi_discon_in(tmp_path)
    good = re.search(r'^"([^"]*)"\s+!\s*PerfFileName', discon.read_text(), flags=re.M).group(1)
    text = Path(good).read_text()
    lines = text.splitlines()
    cp_at = next(i for i, line in enumerate(lines) if "Power coefficient" in line)
    nan_laden = "\n".join(lines[:cp_at + 2] + [" ".join(["nan"] * len(lines[cp_at + 2].split()))]
                          + lines[cp_at + 3:]) + "\n"
    cases = {"empty": ("", "'pitch' section with data"),
             "truncated": (text[: len(text) // 3], "section with data"),
             "nan": (nan_laden, "finite numbers"),
             "not a table": ("this is\nnot a table at all\n", "a '# ... vector' header before data")}
    for name, (content, fault) in cases.items():
        table = tmp_path / f"{name.replace(' ', '_')}.txt"
        table.write_text(content)
        e = _refusal(_with_table(discon, table, tmp_path / f"{name.replace(' ', '_')}.IN"))
        msg = str(e)
        assert e.key == "PerfFileName" and str(table) in msg and fault in msg, (name, msg)
        assert "rated_wind_speed" not in msg and "missing key" not in msg, (name, msg)


def test_python_exceptions_become_messages_naming_file_key_and_reason(tmp_path):
    """UnicodeDecodeError, RecursionError (deeply nested YAML), "Exceeds the limit (4300 digits)" and
    OSError (a name too long) reached avcMSG as raw Python exceptions."""
    from discon_py.params import parameter_file
    yaml_text = (ROOT_PARAMS / "usflowt.yaml").read_text().replace(
        "../src/discon_py/data/", f"{ROOT_PARAMS.parent}/src/discon_py/data/")
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(yaml_text.encode()[:300] + b"\xff\xfe" + yaml_text.encode()[300:])
    deep = tmp_path / "deep.yaml"
    deep.write_text("turbine: " + "[" * 50_000 + "]" * 50_000 + "\n")
    digits = tmp_path / "digits.yaml"
    digits.write_text(re.sub(r"(\n  rotor_radius: )[^\n]+", r"\g<1>" + "9" * 5000, yaml_text, count=1))
    cases = {binary: ("line ", "not utf-8"), deep: ("<file>", "nested too deeply"),
             digits: ("turbine.rotor_radius", "an integer of 5000 digits")}
    for path, (key, reason) in cases.items():
        e = _refusal(path)
        assert str(path) in str(e) and e.key.startswith(key) and reason in str(e), str(e)[:400]
        for raw in ("UnicodeDecodeError", "RecursionError", "Exceeds the limit", "Traceback"):
            assert raw not in str(e), str(e)[:400]
        with pytest.raises(ParameterError):
            parameter_file.load(path)
    # names too long for the file system: the DISCON.IN's own (its companion's is longer) and PerfFileName's
    long_in = _semi_discon_in(tmp_path, name="D" * 240 + ".IN")
    from discon_py.discon.entry import load_parameters
    assert load_parameters(long_in)["rated_power"] == 15e6  # no companion can have that name: none is read
    long_table = _with_table(long_in, tmp_path / ("p" * 300 + ".txt"), tmp_path / "long_table.IN")
    e = _refusal(long_table)
    assert e.key == "PerfFileName" and "a name of" in str(e) and "File name too long" in str(e), str(e)
    assert "OSError" not in str(e)


ROOT_PARAMS = Path(__file__).resolve().parents[1] / "params"


@pytest.mark.parametrize("key, value, expected", [
    ("PC_MaxPit", "1e-320", "PC_MaxPit: expected a finite number in [0.0873, 1.6] (as discon_py actuators.pitch_max"),
    ("VS_Rgn2K", "-5", "VS_Rgn2K: expected a positive region-2 gain"),
    ("Fl_Kp", "1e38", "Fl_Kp: expected a list of finite numbers in [-10000, 10000]"),
    ("Fl_Kp", "-1e38", "Fl_Kp: expected a list of finite numbers in [-10000, 10000]"),
])
def test_physically_absurd_values_are_refused_naming_the_range(tmp_path, key, value, expected):
    e = _refusal(_semi_discon_in(tmp_path, {key: value}))
    assert expected in str(e), str(e)


@pytest.mark.parametrize("key, value, range_text", [
    ("actuators.pitch_max", 1e-320, "[0.0873, 1.6]"),
    ("controller.schedule.kp", [1e38], "[-10000, 10000]"),
    ("controller.torque.k_omega2", 1e38, "(0, 1e+12]"),
])
def test_yaml_values_beyond_their_physical_range_are_refused(usflowt, tmp_path, key, value, range_text):
    ps, _ = usflowt
    if isinstance(value, list):
        value = value * len(ps["schedule_pitch"])
    from discon_py.params.declarations import BY_KEY
    with pytest.raises(ParameterError, match=re.escape(range_text)) as e:
        ps.replace(**{BY_KEY[key].name: value})
    assert key in str(e.value)


def test_every_shipped_file_and_rosco_example_still_loads():
    """The physical ranges leave every shipped parameter file and every ROSCO example DISCON.IN that
    discon_py reads loading (three examples are refused as before, for what discon_py does not support)."""
    from conftest import require_rosco
    from discon_py.discon.controller_input import load_controller_input
    rosco = require_rosco()
    shipped = sorted(ROOT_PARAMS.glob("*.yaml")) + sorted(ROOT_PARAMS.glob("*/*.yaml"))
    examples = sorted((Path(rosco.__file__).resolve().parent.parent / "Examples").rglob("*DISCON*.IN"))
    refused = {}
    for path in shipped + examples:
        try:
            load_controller_input(path)
        except ParameterError as e:
            refused[path.name] = str(e)
    assert not [p for p in shipped if p.name in refused], refused
    assert len(examples) >= 10 and sorted(refused) == ["DISCON.IN", "DISCON_v2.2.0.IN", "minimal_DISCON_err.IN"], refused
    assert "expected a ROSCO DISCON.IN or a discon_py" in refused["DISCON.IN"]  # the DTU controller's input
    assert "PerfFileName" in refused["DISCON_v2.2.0.IN"] and "StC_Mode" in refused["minimal_DISCON_err.IN"]


def test_time_going_back_is_refused_and_a_restart_may_repeat_times(library, host, usflowt, tmp_path):
    """Record 2 decreasing mid-run answers aviFAIL -1 naming record 2 (the last valid commands held); the
    same time again is accepted; after a checkpoint and a restart the times after the checkpoint's run
    again."""
    ps, path = usflowt
    root = tmp_path / "back"
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {root}",
        "step 0 2=0 3=0.02 20=50 21=0.5 4=0.1",
        "step 1 2=0.02 3=0.02 20=50 21=0.5 4=0.1",
        "step 1 2=0.04 3=0.02 20=50 21=0.5 4=0.1",
        "step -8",                                                # checkpoint at t = 0.04
        "step 1 2=0.06 3=0.02 20=50 21=0.5 4=0.1",
        "step 1 2=0.06 3=0.02 20=50 21=0.5 4=0.1",                # the same time again: accepted
        "step 1 2=0.02 3=0.02 20=50 21=0.5 4=0.1",                # back in time: refused
        "step -9",                                                # restart from t = 0.04
        "step 1 2=0.06 3=0.02 20=50 21=0.5 4=0.1"),               # the host re-issues 0.06: accepted
        tmp_path, timeout=TIMEOUT)
    assert run.returncode == 0, run.stderr
    fails = [c.fail for c in run.calls]
    assert fails == [0, 0, 0, 0, 0, 0, -1, 0, 0], [(c.fail, c.message) for c in run.calls]
    back = run.calls[6].message
    assert "record 2" in back and "time went back" in back, back


@pytest.mark.parametrize("value", ["0", "-5", "nan"])
def test_record_49_without_a_usable_size_says_so_on_stderr(library, host, usflowt, tmp_path, value):
    ps, path = usflowt
    run = run_host(host, library, script("load", f"turbine 0 {path} {tmp_path / 'r49'}", f"step 0 2=0 3=0.02 49={value}"),
                   tmp_path, timeout=TIMEOUT)
    assert run.returncode == 0, run.stderr
    assert run.calls[0].fail == -1 and run.calls[0].message == ""  # no avcMSG of usable size
    assert f"discon_py: record 49 (size of avcMSG) = {value if value != 'nan' else 'nan'}" in run.stderr, run.stderr
    assert "answering aviFAIL = -1 with no message" in run.stderr


def test_a_root_naming_a_device_or_fifo_is_refused_and_nothing_is_written_beside_it(library, host, usflowt,
                                                                                    tmp_path):
    """avcOUTNAME /dev/null made the library write /dev/null.discon_py.chkp."""
    ps, path = usflowt
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    logged = write_parameters(ps.replace(log_enabled=True), tmp_path / "logged.yaml")
    before = set(os.listdir("/dev"))
    run = run_host(host, library, script(
        "load", f"turbine 0 {logged} /dev/null", "step 0 2=0 3=0.02 20=50", "step -8",
        f"turbine 1 {logged} {fifo}", "step 0 2=0 3=0.02 20=50",
        f"turbine 2 {logged} {tmp_path / 'fine'}", "step 0 2=0 3=0.02 20=50 21=0.5 4=0.1", "step -8"),
        tmp_path, timeout=TIMEOUT)
    assert run.returncode == 0, run.stderr
    dev, checkpoint, pipe, fine, fine_checkpoint = run.calls
    assert dev.fail == -1 and "avcOUTNAME's root '/dev/null' is a character device" in dev.message, dev.message
    assert checkpoint.fail == -1
    assert pipe.fail == -1 and "is a FIFO" in pipe.message and str(fifo) in pipe.message, pipe.message
    assert fine.fail == 0 and fine_checkpoint.fail == 0, (fine.message, fine_checkpoint.message)
    assert set(os.listdir("/dev")) == before and not os.path.exists("/dev/null.discon_py.chkp")
    assert not any(p.name.startswith("pipe.") for p in tmp_path.iterdir())
    assert (tmp_path / "fine.discon_py.chkp").is_file()
