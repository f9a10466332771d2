"""The campaign of issue 18, in CI: tests/c/fuzz_host.c drives the built library with a few
thousand mixed hostile calls (one forked child per campaign, guard pages after every
buffer, a fixed seed) and asserts the contract after each: no crash, aviFAIL in {-1, 0, 1},
avcMSG NUL-terminated within record 49 (and empty on aviFAIL 0), every command finite and
within the parameter file's limits."""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

from library_support import load_params, write_parameters

SEED = 18
CAMPAIGNS = 16
CALLS = 250


def compile_fuzz_host(directory: Path) -> Path:
    cc = os.environ.get("CC") or shutil.which("cc") or "cc"
    out = directory / "fuzz_host"
    source = Path(__file__).resolve().parent / "c" / "fuzz_host.c"
    subprocess.run([cc, "-O2", "-Wall", "-o", str(out), str(source), "-ldl", "-lm"], check=True,
                   capture_output=True, text=True)
    return out


def config(tmp_path: Path) -> Path:
    lines = [f"dir {tmp_path}"]
    base = load_params("usflowt")
    for name, ps in (("usflowt", base), ("narrow", base.replace(pitch_min=0.02, pitch_max=0.5)),
                     ("nrel", load_params("nrel5mw_oc3"))):
        path = write_parameters(ps, tmp_path / f"{name}.yaml")
        v = ps.values
        lines.append(f"good {path} {v['pitch_min']!r} {v['pitch_max']!r} {v['torque_min']!r} "
                     f"{v['torque_max_ratio'] * v['rated_generator_torque']!r} "
                     f"{v['rated_rotor_speed'] * v['gearbox_ratio']!r}")
    good = (tmp_path / "usflowt.yaml").read_text()
    bad = {"syntax.yaml": "turbine: [unclosed\n", "range.yaml": good.replace("pitch_max: 1.5708", "pitch_max: 10"),
           "empty.yaml": "", "binary.yaml": "\0\1\2" * 100, "big.yaml": "# x\n" * (300_000)}
    for name, text in bad.items():
        (tmp_path / name).write_text(text)
        lines.append(f"bad {tmp_path / name}")
    os.mkfifo(tmp_path / "fifo.yaml")
    (tmp_path / "folder.yaml").mkdir()
    lines += [f"bad {tmp_path / 'fifo.yaml'}", "bad /dev/zero", f"bad {tmp_path / 'folder.yaml'}",
              f"bad {tmp_path / 'missing.yaml'}"]
    os.mkfifo(tmp_path / "fifo.dll.chkp")
    (tmp_path / "zero.dll.chkp").symlink_to("/dev/zero")
    (tmp_path / "folder.dll.chkp").mkdir()
    (tmp_path / "empty.dll.chkp").write_bytes(b"")
    lines += [f"badck {tmp_path / n}" for n in ("fifo.dll.chkp", "zero.dll.chkp", "folder.dll.chkp",
                                                  "empty.dll.chkp")]
    path = tmp_path / "fuzz.cfg"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_a_seeded_hostile_campaign_keeps_the_contract(library, tmp_path):
    assert "pitch_max: 1.5708" in (write_parameters(load_params("usflowt"), tmp_path / "probe.yaml")).read_text()
    fuzz = compile_fuzz_host(tmp_path)
    proc = subprocess.run([str(fuzz), str(library), str(config(tmp_path)), str(SEED), str(CAMPAIGNS), str(CALLS)],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    report = proc.stdout + proc.stderr[-3000:]
    assert proc.returncode == 0 and "FUZZ OK" in proc.stdout, report
    lines = [line.split() for line in proc.stdout.splitlines() if line.startswith("campaign ")]
    assert len(lines) == CAMPAIGNS, report
    calls = sum(int(x[3]) for x in lines)
    fails, oks = sum(int(x[5]) for x in lines), sum(int(x[9]) for x in lines)
    assert calls == CAMPAIGNS * CALLS
    assert fails > calls // 10 and oks > calls // 4, report  # both hostile and healthy calls were made
