"""The command line's conventions: the commands the README and the docs show exist with the flags they
show, --version is the package's, every --help is plain text with the exit statuses, --seeds means
seed values in every command, and an error is one line naming the file, the key and the reason."""
from __future__ import annotations

import importlib.metadata
import re
import shlex
import tomllib
from pathlib import Path

import pytest
from conftest import require_rosco

import discon_py
from discon_py import cli
from discon_py.cli_values import parse_seeds, parse_speeds
from discon_py.openfast import command as openfast_command

ROOT = Path(__file__).resolve().parents[1]


def shown_commands(text: str) -> list[str]:
    """Every `discon-py ...` command line in the fenced sh blocks of a Markdown text (continuation
    lines joined), as the words after `discon-py` (or `-m discon_py.cli`)."""
    out = []
    for block in re.findall(r"```(?:sh|bash|console)\n(.*?)```", text, re.S):
        for line in block.replace("\\\n", " ").splitlines():
            line = re.sub(r"\$\([^)]*\)", "X", line)  # $(dirname $M) and the like
            m = re.search(r"(?:^|[\s/])(?:discon-py|-m discon_py\.cli)\s+(.*)$", line)
            if m and not line.lstrip().startswith("#"):
                out.append(m.group(1))
    return out


def parse(words: list[str]):
    if words and words[0] == "openfast":
        return openfast_command.build_parser().parse_args(words[1:])
    return cli.build_parser().parse_args(words)


def _check_commands(path: Path) -> list[str]:
    commands = shown_commands(path.read_text())
    for command in commands:
        words = shlex.split(command, comments=True)
        try:
            args = parse(words)
        except SystemExit as e:
            pytest.fail(f"{path.name}: `discon-py {command}` does not parse (exit {e.code})")
        # the values every command reads the same way are valid too
        parse_seeds(getattr(args, "seeds", None))
        parse_speeds(getattr(args, "speeds", None))
    return commands


def test_the_readme_commands_exist_with_the_flags_it_shows():
    commands = _check_commands(ROOT / "README.md")
    shown = {shlex.split(c, comments=True)[0] for c in commands}
    assert {"check", "tune", "sim", "study", "convert", "openfast", "validate", "build", "libpath", "docs"} <= shown


def test_the_docs_commands_exist_with_the_flags_they_show():
    pages = sorted((ROOT / "docs").rglob("*.md"))
    commands = [c for page in pages for c in _check_commands(page)]
    assert len(commands) >= 15


def test_a_command_the_parser_lacks_is_caught():
    assert shown_commands("```sh\n.venv/bin/discon-py study a.yaml \\\n  -o x --seeds 1 # c\n```\n") == \
        ["study a.yaml    -o x --seeds 1 # c"]
    with pytest.raises(SystemExit):
        parse(shlex.split("study a.yaml -o x --no-such-flag"))


def test_version_is_the_package_metadata_and_pyproject(capsys):
    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert discon_py.__version__ == importlib.metadata.version("discon_py") == declared
    with pytest.raises(SystemExit) as e:
        cli.main(["--version"])
    assert e.value.code == 0
    assert capsys.readouterr().out.strip() == f"discon-py {declared}"


def _subparsers():
    ap = cli.build_parser()
    sub = next(a for a in ap._actions if a.__class__.__name__ == "_SubParsersAction")
    return ap, {name: p for name, p in sub.choices.items() if name != "openfast"}


def test_every_help_is_plain_text_with_the_exit_statuses():
    ap, subs = _subparsers()
    helps = {"discon-py": ap.format_help(), "openfast": openfast_command.build_parser().format_help()}
    helps.update({name: p.format_help() for name, p in subs.items()})
    assert len(helps) >= 11
    for name, text in helps.items():
        assert "``" not in text and ":mod:" not in text and ":func:" not in text, name
        assert "exit status:" in text and "2  usage or input error" in text, name


def test_seeds_are_seed_values_in_every_command():
    study = parse(shlex.split("study p.yaml -o out --seeds 1001 1002"))
    validate = parse(shlex.split("validate p.yaml --model m.fst -o out --seeds 1001 1002"))
    assert parse_seeds(study.seeds) == parse_seeds(validate.seeds) == (1001, 1002)
    assert parse_seeds(parse(shlex.split("study p.yaml -o out --seeds 1001:1003")).seeds) == (1001, 1002, 1003)
    assert parse(shlex.split("study p.yaml -o out --n-seeds 3")).n_seeds == 3
    assert parse_speeds(parse(shlex.split("validate p.yaml --model m -o o --speeds 14 17,20")).speeds) == \
        (14.0, 17.0, 20.0)
    assert parse_speeds(parse(shlex.split("validate p.yaml --model m -o o")).speeds) == (14.0, 17.0, 20.0)


def test_an_error_is_one_line_naming_the_file_the_key_and_the_reason(tmp_path, capsys):
    missing = tmp_path / "missing.yaml"
    assert cli.main(["check", str(missing)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert re.fullmatch(rf"discon-py check: error: {re.escape(str(missing))}: <file>: expected a readable .*", err)
    assert cli.main(["study", "params/usflowt.yaml", "-o", str(tmp_path / "x"), "--seeds", "1", "--n-seeds", "2"]) == 2
    assert capsys.readouterr().err.startswith("discon-py study: error: give --seeds (seed values) or --n-seeds")


def test_an_output_that_cannot_be_written_is_a_failure_named_by_its_file(tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    assert cli.main(["tune", "params/usflowt.yaml", "-o", str(blocker / "tuned.yaml")]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"discon-py tune: error: {blocker}") and ": <file>: " in err


def test_convert_makes_the_output_folder(tmp_path, capsys):
    rosco = require_rosco()  # ROSCO 2.10.6's example files
    discon_in = (Path(rosco.__file__).resolve().parent.parent / "Examples" / "Test_Cases" / "IEA-15-240-RWT"
                 / "IEA-15-240-RWT-UMaineSemi" / "IEA-15-240-RWT-UMaineSemi_DISCON.IN")
    out = tmp_path / "new" / "folder" / "iea.yaml"
    assert cli.main(["convert", str(discon_in), "-o", str(out)]) == 0
    assert out.exists() and f"wrote {out}: IEA-15-240-RWT-UMaineSemi" in capsys.readouterr().out


def test_the_readme_python_example_runs(monkeypatch):
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    assert blocks
    monkeypatch.chdir(ROOT)
    for block in blocks:
        namespace: dict = {}
        exec(compile(block, "README.md", "exec"), namespace)  # noqa: S102 - the README's own example
        assert namespace["out"]["fault"] == 0 and namespace["out"]["pitch_command"] > 0.0


def test_study_says_what_a_bare_seeds_count_now_means(tmp_path, capsys):
    assert cli.main(["study", "params/usflowt.yaml", "-o", str(tmp_path / "x"), "--seeds", "6",
                     "--controllers", "nonsense"]) == 2
    err = capsys.readouterr().err
    assert "--seeds 6 is the one seed 6; for the seeds 1 to 6 write --n-seeds 6" in err
    assert "discon-py study: error: unknown controller 'nonsense'" in err
