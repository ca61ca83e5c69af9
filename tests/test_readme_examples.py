"""The README's examples run in order, copy-pasted: every command writes its own results
folder (a later one would refuse an earlier one's), and every file they name ships."""
import re
import shlex

from paths import REPO

DEFAULT_OUT = {"simulate": "out/simulate", "plan": "out/plan", "report": "out/report", "servo": "out/servo", "study": "out/study"}
FOLDER_COMMANDS = set(DEFAULT_OUT) | {"execute", "export"}


def _commands():
    text = (REPO / "README.md").read_text()
    for block in re.findall(r"```sh\n(.*?)```", text, flags=re.S):
        for cmd in block.replace("\\\n", " ").splitlines():
            cmd = cmd.split("  #")[0].strip()
            if cmd.startswith("wingalign "):
                yield shlex.split(cmd)[1:]


def _out(args):
    for i, a in enumerate(args):
        if a in ("--out", "-o") and i + 1 < len(args):
            return args[i + 1]
    return DEFAULT_OUT.get(args[0])


def test_each_readme_command_writes_its_own_folder():
    seen = {}
    for args in _commands():
        if args[0] not in FOLDER_COMMANDS or "CELL" in args or "--help" in args:
            continue
        out = _out(args)
        if out is None:
            continue
        assert out not in seen, f"{' '.join(args)} writes {out}, as {' '.join(seen[out])} does before it"
        seen[out] = args
    assert len(seen) >= 10


def test_every_file_the_readme_examples_name_ships():
    named = set()
    for args in _commands():
        named |= {a for a in args if re.match(r"(examples|cells|tests/data|src/wingalign/data)/", a)}
    assert "examples/calibration-measurements.csv" in named
    missing = sorted(n for n in named if not (REPO / n).exists())
    assert not missing, missing


def test_make_run_writes_the_readmes_picture():
    """`make run` simulates the packaged paper cell (no cell argument, no limits) into the
    folder the README names for its picture (docs/paper-torque.png, the paper's Fig. 5)."""
    recipe, inside = [], False
    for line in (REPO / "Makefile").read_text().splitlines():
        if line.startswith("run:"):
            inside = True
            continue
        if inside and not line.startswith("\t"):
            break
        if inside:
            recipe.append(shlex.split(line.strip())[1:])
    paper = [a for a in recipe if a[:1] == ["simulate"] and not any(x.endswith(".toml") for x in a)]
    assert len(paper) == 1, recipe
    folder = _out(paper[0])
    readme = (REPO / "README.md").read_text()
    intro = readme[:readme.index("![Motor torques of the paper's case](docs/paper-torque.png)")]
    assert f"`{folder}/`, whose `torque.png` is the picture" in " ".join(intro.split())
    assert folder not in {_out(a) for a in _commands()}  # no README command refuses the folder make run wrote


def test_the_quick_readme_examples_run_in_order_copy_pasted(tmp_path, monkeypatch):
    """measure, fk and calibrate as the README writes them, in its order, from a fresh
    folder holding the repository's files: each exits as the README says and writes what it names (the
    slow commands, simulate to study, are the integrator's `make` targets' business)."""
    from typer.testing import CliRunner

    from wingalign.cli import app

    for d in ("examples", "cells", "tests", "src"):
        (tmp_path / d).symlink_to(REPO / d)
    monkeypatch.chdir(tmp_path)
    ran = []
    for args in _commands():
        if args[0] not in ("measure", "fk", "calibrate") or "CELL" in args:
            continue
        r = CliRunner().invoke(app, args)
        # fk's example holds a faulty row: the README says it is flagged and the command exits 1
        assert r.exit_code == (1 if args[0] == "fk" else 0), (args, r.output)
        assert "Traceback" not in r.output and "internal error" not in r.output
        out = _out(args)
        assert out is None or (tmp_path / out).exists(), (args, out)
        ran.append(args[0])
    assert ran.count("calibrate") == 3 and ran.count("measure") >= 6 and "fk" in ran


#: the exit code each README command run below gives, by its results folder (or its first
#: words): 1 where the README says it is a no-go (the paper's cell checks nothing, the tight
#: cell's limits break, a fault stops the servo run), 2 where it refuses (the session ended)
EXITS = {"out/simulate": 1, "out/optimal": 1, "check cells/paper-2009-tight.toml": 1, "out/servo-stall": 1,
         "out/servo-estop": 1, "out/report-paper": 1, "out/mesh": 1, "align --db out/wingalign.db --resume 1": 2}
#: not run here: servers (controller, serve), a controller to talk to (execute), the quick ones
#: above, placeholders (CELL, /mnt/tracker, HOST), the long Monte Carlo runs (study, servo
#: --monte-carlo: their own tests run them small), users (a password prompt)
NOT_RUN = {"measure", "fk", "calibrate", "controller", "serve", "execute", "study", "users"}


def _expected(args) -> int:
    line = " ".join(args)
    out = _out(args)
    for key, code in EXITS.items():
        if key == out or line.startswith(key):
            return code
    return 0


def test_the_other_readme_examples_run_in_order_copy_pasted(tmp_path, monkeypatch):
    """plan, check, report, simulate, servo, align, sessions and export as the README
    writes them, in its order, in one fresh folder (so a later command meets the folders
    and the records of the earlier ones, as a reader's does): each exits as the README
    says, prints no traceback and writes the folder it names."""
    from typer.testing import CliRunner

    from wingalign.cli import app

    for d in ("examples", "cells", "tests", "src"):
        (tmp_path / d).symlink_to(REPO / d)
    monkeypatch.chdir(tmp_path)
    ran = []
    for args in _commands():
        line = " ".join(args)
        if args[0] in NOT_RUN or "CELL" in args or "--monte-carlo" in args or "/mnt/" in line or "HOST" in line:
            continue
        r = CliRunner().invoke(app, args)
        assert r.exit_code == _expected(args), (line, r.exit_code, r.output[-2000:])
        assert "Traceback" not in r.output and "internal error" not in r.output, (line, r.output[-2000:])
        out = _out(args)
        if out is not None and r.exit_code != 2:
            assert (tmp_path / out).is_dir(), (line, out)
        ran.append(args[0])
    for cmd, n in (("plan", 3), ("check", 4), ("report", 3), ("simulate", 3), ("servo", 3), ("align", 2), ("sessions", 5),
                   ("export", 2)):
        assert ran.count(cmd) == n, (cmd, ran)
