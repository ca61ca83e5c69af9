"""core.compiled: kernels compiled on first use, and their ahead-of-time builds.

The builds are checked against numba's JIT of the same code (bit for bit, on the servo
loop with a fault and on the inverse pipeline on both paths); the JIT itself is checked
against the numpy oracles elsewhere (test_kernel.py, test_servo_kernel.py). A build must
follow its source (an edit makes a new one), fall back to the JIT where it cannot be made
or loaded, and a command run from builds must start no numba.
"""
from __future__ import annotations

import importlib
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import wingalign
from wingalign.core import compiled

TINY = '''
from wingalign.core.compiled import njit

@njit(cache=True)
def _twice(v):
    return {factor} * v

@njit(cache=True, ahead=True)
def scale(x, out):
    for i in range(x.shape[0]):
        out[i] = _twice(x[i])
'''


@pytest.fixture
def tiny(tmp_path, monkeypatch):
    """A one-kernel module in tmp_path (builds and numba's cache there too); returns (import, edit)."""
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv(compiled.AOT_ENV, raising=False)
    monkeypatch.syspath_prepend(str(tmp_path))
    src = tmp_path / "wa_tiny_kernel.py"

    def write(factor):
        src.write_text(TINY.format(factor=factor))
        compiled._source_digest.cache_clear()
        sys.modules.pop("wa_tiny_kernel", None)
        importlib.invalidate_caches()
        return importlib.import_module("wa_tiny_kernel")

    yield write
    sys.modules.pop("wa_tiny_kernel", None)
    compiled._loaded.clear()


def _builds(tmp_path):
    d = tmp_path / "cache" / "wingalign-aot"
    return sorted(p.name for p in d.glob("wa_*")) if d.exists() else []


def test_import_of_a_kernel_module_starts_no_numba():
    code = "import sys, wingalign.core.kernel, wingalign.servo.kernel, wingalign.servo.api; print('numba' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_a_kernel_compiles_on_first_use_and_is_numbas_own_then():
    from wingalign.servo import kernel as K

    fn = K.contact_forces  # a LazyKernel, or numba's dispatcher already where another test ran the servo here
    lazy = compiled._lazy_of.get(fn, fn)
    assert isinstance(lazy, compiled.LazyKernel)
    assert fn.signatures is not None  # an attribute of numba's dispatcher: compiles the module's kernels
    import numba

    assert isinstance(K.contact_forces, numba.core.registry.CPUDispatcher)
    assert lazy.jit() is K.contact_forces and lazy.signatures == K.contact_forces.signatures


def test_a_build_is_made_once_loaded_and_gives_the_kernels_result(tiny, tmp_path):
    mod = tiny(2.0)
    x = np.arange(5.0)
    out = np.zeros(5)
    fn = compiled.ahead(mod.scale, (x, out))
    assert fn is not None and type(fn).__name__ == "builtin_function_or_method"  # the extension module's function
    assert _builds(tmp_path) and _builds(tmp_path)[0].startswith("wa_")
    compiled.call(mod.scale, x, out)
    assert np.array_equal(out, 2.0 * x)
    assert compiled.ahead(mod.scale, (x, out)) is fn  # loaded once per process


def test_an_edited_kernel_gets_a_new_build_never_the_stale_one(tiny, tmp_path):
    x, out = np.arange(4.0), np.zeros(4)
    compiled.call(tiny(2.0).scale, x, out)
    assert np.array_equal(out, 2.0 * x)
    first = _builds(tmp_path)
    compiled._loaded.clear()  # as a new process
    compiled.call(tiny(3.0).scale, x, out)
    assert np.array_equal(out, 3.0 * x)
    assert len(_builds(tmp_path)) == 2 * len(first)


def test_other_argument_types_get_their_own_build_or_the_jit(tiny, tmp_path):
    mod = tiny(2.0)
    x, out = np.arange(6.0), np.zeros(6)
    compiled.call(mod.scale, x, out)
    strided = np.arange(12.0)[::2]
    assert compiled._arg_code(strided) == "d1Aw"
    compiled.call(mod.scale, strided, out)  # a layout of its own: a build of its own
    assert np.array_equal(out, 2.0 * strided)
    assert compiled._arg_code(np.arange(3, dtype=np.int32)) is None
    assert compiled._arg_code(np.arange(3.0).astype(">f8")) is None
    assert compiled._arg_code([1.0]) is None
    assert compiled.ahead(mod.scale, (np.arange(3, dtype=np.int32), out)) is None  # the JIT takes it
    compiled.call(mod.scale, np.arange(3, dtype=np.int32), out)
    assert np.array_equal(out[:3], [0.0, 2.0, 4.0])
    ro = np.arange(3.0)
    ro.flags.writeable = False
    assert compiled._arg_code(ro) == "d1Cr"


def test_no_compiler_means_the_jit_and_one_note(tiny, tmp_path, monkeypatch):
    import logging

    said = []
    handler = logging.Handler()
    handler.emit = lambda record: said.append(record.getMessage())
    logging.getLogger(compiled.__name__).addHandler(handler)  # whatever the "wingalign" logger's set-up (a CLI test may stop propagation)
    try:
        _no_compiler(tiny, tmp_path, monkeypatch, said)
    finally:
        logging.getLogger(compiled.__name__).removeHandler(handler)


def _no_compiler(tiny, tmp_path, monkeypatch, said):
    mod = tiny(2.0)
    monkeypatch.setenv("CC", "/bin/false")  # distutils' compiler: every compile fails
    monkeypatch.setenv("LDSHARED", "/bin/false")
    x, out = np.arange(3.0), np.zeros(3)
    compiled.call(mod.scale, x, out)
    assert np.array_equal(out, 2.0 * x)  # numba's JIT ran it
    notes = list((tmp_path / "cache" / "wingalign-aot").glob("*.failed"))
    assert len(notes) == 1 and notes[0].read_text().strip()
    assert len(said) == 1 and "JIT runs instead" in said[0]
    compiled._loaded.clear()  # a new process does not try again for the same source
    calls = []
    monkeypatch.setattr(compiled, "_build", lambda *a: calls.append(a))
    compiled.call(mod.scale, x, out)
    assert calls == [] and np.array_equal(out, 2.0 * x)


def test_a_damaged_build_is_not_loaded(tiny, tmp_path):
    mod = tiny(2.0)
    x, out = np.arange(3.0), np.zeros(3)
    compiled.call(mod.scale, x, out)
    (so,) = [p for p in (tmp_path / "cache" / "wingalign-aot").glob("wa_*") if p.suffix == ".so"]
    bad = so.with_name("damaged")
    bad.write_bytes(b"not an ELF file")
    os.replace(bad, so)  # a new file (this process keeps the loaded one mapped)
    code = ("import sys, numpy as np; sys.path.insert(0, sys.argv[1]); import wa_tiny_kernel as m; from wingalign.core import compiled; "
            "x, out = np.arange(3.0), np.zeros(3); print(compiled.ahead(m.scale, (x, out)) is None); compiled.call(m.scale, x, out); print(out.tolist())")
    r = subprocess.run([sys.executable, "-c", code, str(tmp_path)], capture_output=True, text=True, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    assert r.stdout.split("\n")[:2] == ["True", "[0.0, 2.0, 4.0]"]  # numba's JIT ran it
    assert "could not load" in r.stderr


def test_wingalign_aot_0_means_numbas_jit_throughout(tiny, tmp_path, monkeypatch):
    mod = tiny(2.0)
    monkeypatch.setenv(compiled.AOT_ENV, "0")
    x, out = np.arange(3.0), np.zeros(3)
    assert compiled.ahead(mod.scale, (x, out)) is None
    compiled.call(mod.scale, x, out)
    assert np.array_equal(out, 2.0 * x) and _builds(tmp_path) == []


def test_only_kernels_declared_ahead_are_built(tiny):
    mod = tiny(2.0)
    assert compiled.ahead(mod._twice, (1.0,)) is None


def _servo_records(inp, fn):
    from wingalign.servo.run import kernel_outputs

    rec = kernel_outputs(inp)
    fn(*inp.kernel_args(), inp.substeps, inp.n_ticks, True, *rec)
    return rec


def test_the_servo_loops_build_equals_its_jit_bit_for_bit():
    from wingalign.servo import api as S
    from wingalign.servo import kernel as K
    from wingalign.servo.run import kernel_outputs

    cell = wingalign.load_cell(None).with_move(duration=4.0)
    inp = S.build_inputs(cell, ["P2.z:stall@1s", "P1.x:offset=0.1mm"])
    aot = compiled.ahead(K.simulate_kernel, (*inp.kernel_args(), inp.substeps, inp.n_ticks, True, *kernel_outputs(inp)))
    assert aot is not None
    built = _servo_records(inp, aot)
    for a, b in zip(built, _servo_records(inp, K.simulate_kernel)):  # calling the kernel is the JIT
        assert np.array_equal(a, b, equal_nan=True)
    assert 1.0 < built[5][K.EV_DETECTED_AT] < 4.0  # the stall tripped the supervisor: its paths ran


@pytest.mark.parametrize("path", ["euler313", "geodesic"])
@pytest.mark.parametrize("friction", [True, False])
def test_the_inverse_kernels_build_equals_its_jit_bit_for_bit(monkeypatch, path, friction):
    from wingalign.core import kernel as CK

    cell = wingalign.load_cell(None).with_move(path=path, rate=200.0)
    ref = CK.run_kernel(cell, friction=friction)  # through the build (run_kernel calls compiled.call)
    monkeypatch.setenv(compiled.AOT_ENV, "0")
    jit = CK.run_kernel(cell, friction=friction)
    for name in ("joint", "velocity", "acceleration", "force", "torque", "contact_force", "contact_force_wing", "wrench"):
        assert np.array_equal(getattr(ref, name), getattr(jit, name)), name
    assert np.array_equal(ref.motion.R, jit.motion.R)


def test_a_servo_command_from_builds_starts_no_numba(tmp_path):
    env = dict(os.environ, WINGALIGN_FIGURE_WORKER="0")
    code = textwrap.dedent(f"""
        import sys
        from wingalign.cli import app
        try:
            app(["servo", "--duration", "2", "--no-figures", "--out", sys.argv[1]])
        except SystemExit as e:
            assert not e.code, e.code
        print('numba' in sys.modules)
    """)
    first = subprocess.run([sys.executable, "-c", code, str(tmp_path / "a")], capture_output=True, text=True, env=env)
    assert first.returncode == 0, first.stderr  # builds what is missing
    again = subprocess.run([sys.executable, "-c", code, str(tmp_path / "b")], capture_output=True, text=True, env=env)
    assert again.returncode == 0, again.stderr
    assert again.stdout.strip().splitlines()[-1] == "False"
    assert (tmp_path / "b" / "servo.csv").read_text() == (tmp_path / "a" / "servo.csv").read_text()


def test_warm_builds_both_kernels_and_says_so():
    import json

    from wingalign.core import kernel as CK
    from wingalign.servo import kernel as K

    p = subprocess.run([sys.executable, "-m", "wingalign", "warm", "--json"], capture_output=True, text=True, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    assert doc["ahead_of_time"] == {"inverse_pipeline": True, "servo_kernel": True}
    assert doc["servo_jit_s"] >= 0 and doc["servo_kernel_s"] >= 0
    assert compiled.built(CK._samples) and compiled.built(K.simulate_kernel)
