"""Compiled kernels: numba's JIT made on first use, and ahead-of-time builds of it.

The kernel modules (:mod:`wingalign.core.kernel`, :mod:`wingalign.servo.kernel`) decorate
their functions with :func:`njit` from here instead of numba's own. Importing a kernel
module then imports no numba: each function is a :class:`LazyKernel` holding the plain
Python function and numba's options. The first call of any of them (or an attribute numba
would have, ``signatures``, ``py_func``...) replaces every kernel of that module by numba's
dispatcher (:func:`jit_module`), so numba compiles, caches and inlines exactly as with
numba's own decorator.

Starting numba costs a fresh process about 0.8 s (its import, then its type system when
the first compiled function loads from the disk cache), far more than a servo run's
inputs. A kernel declared ``njit(..., ahead=True)`` (it must return nothing) can therefore
run from an ahead-of-time build instead: :func:`call` compiles it once per argument-type
signature with numba's ``pycc`` into a small extension module that needs no numba to
load, and later processes load that module in milliseconds. The build is the kernel's
own numba code compiled as numba's JIT compiles it (the same flags: error model, fastmath;
this machine's CPU and its instruction sets), so it gives the JIT's bits
(``tests/test_compiled.py`` checks this) at the JIT's speed (docs/performance.md).

Where the builds live: ``$NUMBA_CACHE_DIR/wingalign-aot`` if that is set, else the kernel
module's ``__pycache__`` when it is writable, else ``~/.cache/wingalign/aot``. A build's
name carries a digest of the kernel module's source, this module's source, the argument
types, numpy's and Python's versions and the CPU, so an edit of the kernel is never run
stale and a build never runs on another processor.

The environment variable ``WINGALIGN_AOT`` = ``0`` never uses a build (numba's JIT
throughout); unset or ``1`` uses one and builds it when it is missing. A build that
failed (no C compiler, say) leaves a ``.failed`` note with the error beside it and is not
retried for the same digest; the kernel then runs on the JIT, as it would without builds.

This module imports numpy only; numba is imported when a kernel is first compiled.
"""
from __future__ import annotations

import contextlib
import functools
import hashlib
import importlib.machinery
import importlib.util
import logging
import os
import shutil
import sys
import tempfile
import threading
import warnings
from pathlib import Path

import numpy as np

__all__ = ["njit", "prange", "LazyKernel", "jit_module", "num_threads", "call", "ahead", "built", "build_dir", "AOT_ENV"]

AOT_ENV = "WINGALIGN_AOT"
_log = logging.getLogger(__name__)
_lock = threading.RLock()
#: (kernel id, signature codes) -> the ahead-of-time function, or None where there is none
_loaded: dict = {}
#: numba's dispatcher -> the LazyKernel it was made from (a compiled module's globals are dispatchers)
_lazy_of: dict = {}


def prange(*args):
    """numba's ``prange`` in a kernel module: a plain ``range`` until the module is compiled."""
    return range(*args)


class LazyKernel:
    """A function to be compiled by numba's ``njit(**options)`` when first used.

    py_func: the Python function. options: numba's njit options. ahead: the function may run
    from an ahead-of-time build (:func:`call`); it must return nothing.
    """

    def __init__(self, py_func, options: dict, ahead: bool = False):
        self.py_func = py_func
        self.options = dict(options)
        self.ahead = bool(ahead)
        self.dispatcher = None
        functools.update_wrapper(self, py_func)

    def jit(self):
        """numba's dispatcher of this function (compiling the module's kernels on first use)."""
        if self.dispatcher is None:
            jit_module(sys.modules[self.py_func.__module__])
        return self.dispatcher

    def __call__(self, *args):
        return self.jit()(*args)

    def __getattr__(self, name):  # what numba's dispatcher has: signatures, inspect_types, ...
        if name.startswith("__"):
            raise AttributeError(name)
        return getattr(self.jit(), name)

    def __repr__(self) -> str:
        return f"<LazyKernel {self.py_func.__module__}.{self.py_func.__qualname__}>"


def njit(*args, ahead: bool = False, **options):
    """numba's ``njit`` decorator, applied when the function is first used (see the module).

    ``@njit`` or ``@njit(cache=True, ...)``; ``ahead=True`` marks a kernel that
    :func:`call` may run from an ahead-of-time build (it must return nothing).
    """
    if args and callable(args[0]) and not options:
        return LazyKernel(args[0], {}, ahead)
    if args:
        raise TypeError("njit: options are keywords (njit(cache=True, ...))")
    return lambda f: LazyKernel(f, options, ahead)


def jit_module(module):
    """Replace every :class:`LazyKernel` of ``module`` (and :func:`prange`) by numba's own.

    Kernels that ``module`` imported from another kernel module are compiled with theirs.
    Returns the module.
    """
    with _lock:
        import numba

        items = list(vars(module).items())
        for name, obj in items:
            if isinstance(obj, LazyKernel) and obj.py_func.__module__ == module.__name__:
                if obj.dispatcher is None:
                    obj.dispatcher = numba.njit(**obj.options)(obj.py_func)
                    _lazy_of[obj.dispatcher] = obj
                setattr(module, name, obj.dispatcher)
            elif obj is prange:
                setattr(module, name, numba.prange)
        for name, obj in items:
            if isinstance(obj, LazyKernel) and obj.py_func.__module__ != module.__name__:
                setattr(module, name, obj.jit())
    return module


def num_threads() -> int:
    """numba's thread count (starts numba)."""
    import numba

    return numba.get_num_threads()


# ---------------------------------------------------------------------------
# Ahead-of-time builds
# ---------------------------------------------------------------------------


def _arg_code(a) -> str | None:
    """The numba type of one argument as a short code, or None where no build can take it."""
    if isinstance(a, np.ndarray):
        if a.dtype not in (np.float64, np.int64) or not a.flags.aligned or a.dtype.byteorder not in "=|":
            return None
        layout = "C" if a.flags.c_contiguous else ("F" if a.flags.f_contiguous else "A")
        return f"{a.dtype.char}{a.ndim}{layout}{'w' if a.flags.writeable else 'r'}"
    if isinstance(a, (bool, np.bool_)):
        return "b"
    if isinstance(a, (int, np.integer)):
        return "i"
    if isinstance(a, (float, np.floating)):
        return "f"
    return None


def _numba_type(code: str):
    from numba import types

    scalar = {"b": types.boolean, "i": types.int64, "f": types.float64}
    if code in scalar:
        return scalar[code]
    dtype = {"d": types.float64, "l": types.int64, "q": types.int64}[code[0]]
    return types.Array(dtype, int(code[1:-2]), code[-2], readonly=code[-1] == "r")


def build_dir(kernel: LazyKernel) -> Path:
    """Where the builds of ``kernel`` live (see the module)."""
    env = os.environ.get("NUMBA_CACHE_DIR")
    if env:
        return Path(env) / "wingalign-aot"
    here = Path(sys.modules[kernel.py_func.__module__].__file__).parent / "__pycache__"
    try:
        here.mkdir(exist_ok=True)
        if os.access(here, os.W_OK):
            return here
    except OSError:
        pass
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "wingalign" / "aot"


@functools.lru_cache(maxsize=None)
def _source_digest(path: str) -> bytes:
    return hashlib.sha256(Path(path).read_bytes()).digest()


def _build_stem(kernel: LazyKernel) -> str:
    """The name all builds of ``kernel``'s current source share: the module, the function,
    a digest of the kernel module's and this module's sources, numpy's and Python's versions
    and this machine's CPU."""
    h = hashlib.sha256()
    h.update(_source_digest(sys.modules[kernel.py_func.__module__].__file__))
    h.update(_source_digest(__file__))
    h.update(repr((kernel.py_func.__qualname__, np.__version__, sys.version, sys.platform, _host_id())).encode())
    return f"wa_{kernel.py_func.__module__.replace('.', '_')}_{kernel.py_func.__name__.strip('_')}_{h.hexdigest()[:16]}"


def _build_name(kernel: LazyKernel, codes: tuple) -> str:
    """The build's module name: :func:`_build_stem` and a digest of the argument types."""
    return f"{_build_stem(kernel)}_{hashlib.sha256(repr(codes).encode()).hexdigest()[:10]}"


def built(kernel) -> bool:
    """Whether an ahead-of-time build of ``kernel``'s current source exists (for any argument types)."""
    lazy = kernel if isinstance(kernel, LazyKernel) else _lazy_of.get(kernel)
    if lazy is None:
        return False
    return any(build_dir(lazy).glob(_build_stem(lazy) + "_*" + importlib.machinery.EXTENSION_SUFFIXES[0]))


def _load(name: str, path: Path):
    loader = importlib.machinery.ExtensionFileLoader(name, str(path))
    spec = importlib.util.spec_from_file_location(name, path, loader=loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module.kernel


@functools.lru_cache(maxsize=None)
def _host_id() -> str:
    """This machine's CPU, as the builds are compiled for it (name and instruction sets)."""
    import platform

    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
        keep = [ln for ln in lines if ln.split(":")[0].strip() in ("vendor_id", "model name", "flags", "Features", "CPU part")]
        ident = "\n".join(dict.fromkeys(keep))  # the first core's lines (the others repeat them)
    except OSError:
        ident = platform.processor()
    return f"{platform.machine()}\n{ident}"


@contextlib.contextmanager
def _as_numbas_jit(dispatcher):
    """pycc compiling as the JIT does: ``dispatcher``'s flags (error model, fastmath, ...) and
    this machine's CPU with its instruction sets, so the build gives the JIT's bits."""
    from numba.core import codegen, compiler
    from numba.pycc import compiler as pycc_compiler

    def flags():
        f = compiler.Flags()
        dispatcher.targetdescr.options.parse_as_flags(f, dispatcher.targetoptions)
        return f

    saved = pycc_compiler.Flags, codegen.AOTCPUCodegen._customize_tm_features
    pycc_compiler.Flags = flags
    codegen.AOTCPUCodegen._customize_tm_features = codegen.CPUCodegen._get_host_cpu_features
    try:
        yield
    finally:
        pycc_compiler.Flags, codegen.AOTCPUCodegen._customize_tm_features = saved


def _build(kernel: LazyKernel, codes: tuple, name: str, path: Path) -> None:
    """Compile ``kernel`` for the argument types ``codes`` into the extension module ``path``."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # pycc's pending-deprecation notice
        from numba import types
        from numba.pycc import CC

        dispatcher = kernel.jit()  # the module's other kernels as numba dispatchers: the build inlines and calls them
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=".build-", dir=path.parent))
        try:
            cc = CC(name, source_module=sys.modules[kernel.py_func.__module__])
            cc.output_dir = str(tmp)
            cc.target_cpu = "host"
            cc.export("kernel", types.void(*(_numba_type(c) for c in codes)))(kernel.py_func)
            with _as_numbas_jit(dispatcher):
                cc.compile()
            os.replace(tmp / path.name, path)  # whole or absent: another process may load it at once
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


def ahead(kernel: LazyKernel, args: tuple):
    """The ahead-of-time build of ``kernel`` (a :class:`LazyKernel` or the numba dispatcher
    made from one) for the types of ``args``, or None.

    None where ``kernel`` is not declared ``ahead=True``, an argument's type has no build
    (see :func:`_arg_code`), ``WINGALIGN_AOT=0``, or the build is missing and cannot be made
    (the failure is noted beside the build and logged once). Built when missing.
    """
    if not isinstance(kernel, LazyKernel):
        kernel = _lazy_of.get(kernel)  # the module is compiled: its globals are numba's dispatchers
    if kernel is None or not kernel.ahead or os.environ.get(AOT_ENV, "1") == "0":
        return None
    codes = tuple(_arg_code(a) for a in args)
    if None in codes:
        return None
    key = (id(kernel), codes)
    if key in _loaded:
        return _loaded[key]
    with _lock:
        if key in _loaded:
            return _loaded[key]
        name = _build_name(kernel, codes)
        path = build_dir(kernel) / (name + importlib.machinery.EXTENSION_SUFFIXES[0])
        failed = path.with_name(name + ".failed")
        fn = None
        if not path.exists() and not failed.exists():
            try:
                _build(kernel, codes, name, path)
            except Exception as exc:  # no compiler, a full disk: the JIT runs instead
                _log.warning("no ahead-of-time build of %s (%s: %s); numba's JIT runs instead", kernel.__name__, type(exc).__name__, exc)
                try:
                    failed.write_text(f"{type(exc).__name__}: {exc}\n")
                except OSError:
                    pass
        if path.exists():
            try:
                fn = _load(name, path)
            except Exception as exc:  # a damaged file: the JIT runs instead
                _log.warning("could not load %s (%s); numba's JIT runs instead", path, exc)
        _loaded[key] = fn
        return fn


def call(kernel: LazyKernel, *args):
    """Run ``kernel(*args)`` from its ahead-of-time build where there is one (see :func:`ahead`),
    else through numba's JIT. Both give the same bits."""
    fn = ahead(kernel, args)
    if fn is None:
        return kernel(*args)
    return fn(*args)
