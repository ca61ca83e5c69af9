"""The package's imports go one way (docs/layers.md).

Reads the source of every module under src/wingalign with :mod:`ast` (imports inside
functions included, nothing is imported) and fails on

* an import cycle between modules, or between subpackages;
* an import against the layer order (a module may import its own subpackage, any
  subpackage of a lower layer, and its peers of the same layer, never a higher one);
* a math module (model, core, metrology, check, servo) importing plotting, terminal,
  web-server or database libraries, directly or through the modules it imports at load.

The negative controls at the end feed the same checks small made-up graphs, so that a
check that could never fail is noticed.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PKG = "wingalign"

#: subpackage -> layer; a module may import layers <= its own (peers of one layer too,
#: as long as no cycle forms). Keep in step with docs/layers.md.
LAYERS = {
    "model": 0,
    "core": 1,
    "metrology": 2,
    "check": 2,
    "servo": 2,
    "report": 3,
    "io": 4,
    "virtual": 5,
    "execute": 5,
    "session": 5,
    "station": 5,
    "study": 5,
    "cli": 6,
}
#: single modules that sit at another layer than their subpackage:
#: _version and io.jsonplain (plain JSON values, no files) are leaves every layer may use;
#: servo.api is the servo's public names, its writers (io.servo_output) included, and
#: the servo package's __init__ resolves those names from it on first use;
#: the package's own __init__ (load_cell, simulate, Run) is the API above everything but cli;
#: __main__ (python -m wingalign) is the command line.
MODULE_LAYERS = {
    "wingalign._version": 0,
    "wingalign.io.jsonplain": 0,
    "wingalign.servo.api": LAYERS["io"],
    "wingalign.servo": LAYERS["io"],
    "wingalign": LAYERS["cli"] - 0.5,
    "wingalign.__main__": LAYERS["cli"],  # python -m wingalign: the command line
}
MATH = ("model", "core", "metrology", "check", "servo")
#: third-party packages the math modules must never import
FORBIDDEN_IN_MATH = ("matplotlib", "plotly", "rich", "typer", "fastapi", "uvicorn", "starlette", "asyncua", "sqlalchemy", "alembic", "jinja2")


# ---------------------------------------------------------------------------
# reading the imports
# ---------------------------------------------------------------------------


def module_files(src: Path = SRC) -> dict[str, Path]:
    """{dotted module name: file} of every module of the package."""
    out = {}
    for path in sorted((src / PKG).rglob("*.py")):
        parts = list(path.relative_to(src).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _resolve(name: str, modules) -> str | None:
    """The package module ``name`` refers to (the longest known prefix), or None."""
    while name:
        if name in modules:
            return name
        name = name.rpartition(".")[0]
    return None


def _is_toplevel(node, parents) -> bool:
    """True if the import runs when its module loads (not inside a function)."""
    p = parents.get(node)
    while p is not None:
        if isinstance(p, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            return False
        p = parents.get(p)
    return True


def _is_import_module_call(node) -> bool:
    """``importlib.import_module("literal")`` or ``import_module("literal")``."""
    if not (isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str)):
        return False
    f = node.func
    return (isinstance(f, ast.Attribute) and f.attr == "import_module") or (isinstance(f, ast.Name) and f.id == "import_module")


def read_imports(modules: dict[str, Path]):
    """({module: {(imported package module, at load)}}, {module: {(third-party top name, at load)}})."""
    internal, external = {}, {}
    for mod, path in modules.items():
        tree = ast.parse(path.read_text(), filename=str(path))
        parents = {c: p for p in ast.walk(tree) for c in ast.iter_child_nodes(p)}
        is_pkg = path.name == "__init__.py"
        here = mod if is_pkg else mod.rpartition(".")[0]
        ins, outs = set(), set()
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif _is_import_module_call(node):
                names = [node.args[0].value]  # importlib.import_module("wingalign.x"): an import by name
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = here
                    for _ in range(node.level - 1):
                        base = base.rpartition(".")[0]
                    base = f"{base}.{node.module}" if node.module else base
                else:
                    base = node.module or ""
                names = [f"{base}.{a.name}" for a in node.names] if base.split(".")[0] == PKG else [base]
            else:
                continue
            load = _is_toplevel(node, parents)
            for name in names:
                if name.split(".")[0] == PKG:
                    target = _resolve(name, modules)
                    if target is not None and target != mod:
                        ins.add((target, load))
                else:
                    outs.add((name.split(".")[0], load))
        internal[mod], external[mod] = ins, outs
    return internal, external


def subpackage(mod: str) -> str:
    parts = mod.split(".")
    return parts[1] if len(parts) > 1 else PKG


def layer(mod: str) -> float:
    if mod in MODULE_LAYERS:
        return MODULE_LAYERS[mod]
    return LAYERS[subpackage(mod)]


# ---------------------------------------------------------------------------
# the checks (pure functions of a graph, so the negative controls can call them)
# ---------------------------------------------------------------------------


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one node (Tarjan), each sorted."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def upward_imports(internal) -> list[str]:
    """'a -> b' for every import of a higher layer."""
    bad = []
    for mod, targets in sorted(internal.items()):
        for target, _ in sorted(targets):
            if subpackage(target) == subpackage(mod) and mod not in MODULE_LAYERS and target not in MODULE_LAYERS:
                continue
            if layer(target) > layer(mod):
                bad.append(f"{mod} (layer {layer(mod)}) -> {target} (layer {layer(target)})")
    return bad


def forbidden_in_math(internal, external) -> list[str]:
    """'module: library (via path)' for every math module that imports a forbidden library,
    directly (anywhere in the module) or through the package modules it imports at load."""
    bad = []
    for mod in sorted(internal):
        if subpackage(mod) not in MATH or mod in MODULE_LAYERS:
            continue
        seen, todo = {mod: [mod]}, [mod]
        while todo:
            m = todo.pop()
            direct = m == mod
            for lib, load in external.get(m, ()):
                if lib in FORBIDDEN_IN_MATH and (direct or load):
                    bad.append(f"{mod}: imports {lib} (via {' -> '.join(seen[m])})")
            for target, load in internal.get(m, ()):
                if load and target not in seen:
                    seen[target] = seen[m] + [target]
                    todo.append(target)
    return bad


# ---------------------------------------------------------------------------
# the package
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def package():
    modules = module_files()
    assert len(modules) > 30 and f"{PKG}.core.simulate" in modules, sorted(modules)
    return read_imports(modules)


def test_every_subpackage_has_a_layer():
    subs = {p.name for p in (SRC / PKG).iterdir() if p.is_dir() and (p / "__init__.py").exists()}
    assert subs <= set(LAYERS), f"subpackages without a layer in LAYERS (and docs/layers.md): {sorted(subs - set(LAYERS))}"


def test_no_import_cycle_between_modules(package):
    internal, _ = package
    graph = {m: {t for t, _ in ts} for m, ts in internal.items()}
    assert cycles(graph) == []


def test_no_import_cycle_between_subpackages(package):
    internal, _ = package

    def node(mod):  # the single modules of MODULE_LAYERS stand apart from their subpackage
        return mod if mod in MODULE_LAYERS else subpackage(mod)

    graph = {}
    for m, ts in internal.items():
        graph.setdefault(node(m), set()).update(node(t) for t, _ in ts if node(t) != node(m))
    assert cycles(graph) == []


def test_imports_follow_the_layers(package):
    internal, _ = package
    assert upward_imports(internal) == []


def test_math_never_imports_plotting_terminal_or_servers(package):
    internal, external = package
    assert forbidden_in_math(internal, external) == []


def test_core_never_imports_check(package):
    internal, _ = package
    assert [(m, t) for m, ts in internal.items() for t, _ in ts if subpackage(m) == "core" and subpackage(t) != "core" and subpackage(t) != "model"] == []


#: the cli modules every command may import; commands never import one another
CLI_SHARED = ("wingalign.cli.common", "wingalign.cli.runs")


def cli_cross_imports(internal) -> list[str]:
    """'a -> b' for a cli command module importing another command module."""
    return [f"{m} -> {t}" for m, ts in sorted(internal.items()) for t, _ in sorted(ts)
            if m.startswith("wingalign.cli.") and t.startswith("wingalign.cli.") and t not in CLI_SHARED and m not in CLI_SHARED]


def test_cli_commands_do_not_import_one_another(package):
    internal, _ = package
    assert cli_cross_imports(internal) == []


# ---------------------------------------------------------------------------
# negative controls: the checks see what they are meant to see
# ---------------------------------------------------------------------------


def _write(tmp_path, files: dict[str, str]) -> dict[str, Path]:
    for rel, text in files.items():
        p = tmp_path / PKG / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    for d in {p.parent for p in (tmp_path / PKG).rglob("*.py")} | {tmp_path / PKG}:
        (d / "__init__.py").touch()
    return module_files(tmp_path)


def test_control_cycle_through_a_function_level_import(tmp_path):
    mods = _write(tmp_path, {
        "core/a.py": "from wingalign.core import b\n",
        "core/b.py": "def f():\n    from wingalign.core.a import g\n",
    })
    internal, _ = read_imports(mods)
    assert cycles({m: {t for t, _ in ts} for m, ts in internal.items()}) == [["wingalign.core.a", "wingalign.core.b"]]


def test_control_upward_import_and_relative_import(tmp_path):
    mods = _write(tmp_path, {
        "core/sim.py": "def f():\n    from wingalign.check.optimal import solve\n",
        "model/cell.py": "from ..report import page\n",
        "check/optimal.py": "from wingalign.core import sim\nfrom wingalign.io.jsonplain import to_plain\n",
        "report/page.py": "", "io/jsonplain.py": "",
    })
    internal, _ = read_imports(mods)
    bad = upward_imports(internal)
    assert len(bad) == 2 and bad[0].startswith("wingalign.core.sim") and bad[1].startswith("wingalign.model.cell"), bad


def test_control_cli_cross_import(tmp_path):
    mods = _write(tmp_path, {
        "cli/common.py": "", "cli/runs.py": "from wingalign.cli.common import app\n",
        "cli/simulate.py": "from wingalign.cli.runs import run_and_write\n",
        "cli/report.py": "def f():\n    from wingalign.cli.simulate import simulate_cmd\n",
    })
    internal, _ = read_imports(mods)
    assert cli_cross_imports(internal) == ["wingalign.cli.report -> wingalign.cli.simulate"]


def test_control_import_by_name(tmp_path):
    mods = _write(tmp_path, {
        "core/a.py": "import importlib\ndef f():\n    return importlib.import_module('wingalign.report.page')\n",
        "report/page.py": "",
    })
    internal, _ = read_imports(mods)
    assert upward_imports(internal) == ["wingalign.core.a (layer 1) -> wingalign.report.page (layer 3)"]


def test_control_math_importing_plotting_directly_or_at_load(tmp_path):
    mods = _write(tmp_path, {
        "core/plot.py": "def f():\n    import matplotlib.pyplot as plt\n",
        "check/x.py": "from wingalign.report import y\n",
        "report/y.py": "from rich.console import Console\n",
        "metrology/z.py": "def f():\n    from wingalign.report import y\n",  # lazy: not at load
    })
    internal, external = read_imports(mods)
    bad = forbidden_in_math(internal, external)
    assert [b.split(":")[0] for b in bad] == ["wingalign.check.x", "wingalign.core.plot"], bad
