"""Results folders you can trust: one run per folder, written completely or not at all.

``atomic_folder(out)`` yields a temporary sibling folder; when the block ends without an
exception a ``manifest.json`` is added (the command line, the software version, every
input with its SHA-256, every file written with its SHA-256) and the temporary folder
takes the place of ``out`` in one atomic exchange (Linux ``renameat2(RENAME_EXCHANGE)``;
elsewhere two renames, and a crash between them is repaired by the next writer, which
puts the old folder back first). The rules:

* one run per folder: a folder that already holds a run (its ``manifest.json``) is
  refused, unless ``force``, and then replaced whole: no old file survives beside new ones;
* a folder holding files but no manifest is not a results folder: it is refused even
  with ``force`` (nothing of a user's is deleted); ``.``, ``..``, ``''``, an existing
  file, an unwritable parent are refused before any work (:func:`claim`);
* a symbolic link as ``out`` is followed: the folder it points to is written, the link stays;
* one writer per folder: :func:`claim` takes an exclusive lock (``.NAME.lock`` beside the
  folder, ``flock``); a second writer is refused at its start, never silently lost;
* stale temporary folders of a killed writer (``.NAME.tmp-*``, ``.NAME.old-*``) are removed
  by the next writer, which holds the lock.

Every refusal is an :class:`~wingalign.model.errors.InputError` (exit 2).
"""
from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import datetime as _dt
import errno
import hashlib
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

from wingalign.model.errors import InputError

__all__ = ["atomic_folder", "claim", "release", "note_input", "MANIFEST", "sha256_file", "read_manifest", "release_all"]

MANIFEST = "manifest.json"
_CLAIMS: dict[str, tuple[int, bool]] = {}  # resolved path -> (lock fd, force)
_INPUTS: dict[str, dict] = {}  # inputs the current command read, path -> {sha256, bytes}


class FolderError(InputError):
    """A results folder that cannot be written as asked."""


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def note_input(path) -> None:
    """Record an input file of the current command (listed in the manifest with its SHA-256)."""
    if path is None:
        return
    p = Path(path)
    try:
        if p.is_file():
            _INPUTS[str(p)] = {"path": str(p), "sha256": sha256_file(p), "bytes": p.stat().st_size}
    except OSError:
        pass


def _target(out) -> Path:
    """The folder to write: ``out`` with a symbolic link followed; refuses names that are no folder to replace."""
    text = str(out)
    if text.strip() == "":
        raise FolderError("--out = '': give a folder name")
    p = Path(text)
    if p.name in ("", ".", "..") or p.resolve() == Path.cwd().resolve() or p.resolve() == Path(p.resolve().anchor):
        raise FolderError(f"--out = {text!r}: is the current folder, a parent or the root; give a new folder for the results")
    if p.is_symlink():
        p = Path(os.path.realpath(p))
    if p.exists() and not p.is_dir():
        raise FolderError(f"--out = {text!r}: exists and is not a folder")
    home = Path.home().resolve() if Path.home().exists() else None
    if home is not None and p.resolve() == home:
        raise FolderError(f"--out = {text!r}: is your home folder; give a new folder for the results")
    return p.absolute()


def read_manifest(folder: Path) -> dict | None:
    """The folder's manifest.json as a dict, or None when it has none (or it is unreadable)."""
    m = Path(folder) / MANIFEST
    if not m.is_file():
        return None
    try:
        obj = json.loads(m.read_text(encoding="utf-8"))
    except (OSError, ValueError, UnicodeDecodeError):
        return {}
    return obj if isinstance(obj, dict) else {}


def _check_existing(p: Path, text: str, force: bool) -> None:
    if not p.exists():
        return
    try:
        items = [i.name for i in p.iterdir()]
    except OSError as exc:
        raise FolderError(f"--out {text}: cannot read the folder ({exc.strerror})") from None
    if not items:
        return
    man = read_manifest(p)
    if man is None:
        raise FolderError(f"--out {text}: holds {len(items)} file(s) but no {MANIFEST}: it is not a wingalign results folder "
                          f"(nothing of it is replaced, even with --force); give a new or empty folder")
    if not force:
        cmd = " ".join(man.get("command", [])[:6]) if isinstance(man.get("command"), list) else "?"
        raise FolderError(f"--out {text}: holds the results of another run ({cmd!r}, {man.get('created_utc', '?')}); "
                          "--force replaces them all, or give a new folder")


def _lock_path(p: Path) -> Path:
    return p.parent / f".{p.name}.lock"


def _lock(p: Path, text: str) -> int:
    """An exclusive flock on ``.NAME.lock`` beside the folder (removed again by :func:`release`).

    The file is unlinked on release, so after locking, the path must still name the locked
    inode (else another writer removed it meanwhile: try again)."""
    import fcntl

    lock = _lock_path(p)
    for _ in range(20):
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            raise FolderError(f"--out {text}: cannot write in {p.parent} ({exc.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            raise FolderError(f"--out {text}: another wingalign command is writing this folder now (lock {lock}); "
                              "wait for it or give another folder") from None
        try:
            same = os.stat(lock).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            same = False
        if same:
            return fd
        os.close(fd)
    raise FolderError(f"--out {text}: cannot take the lock {lock}")


def _unlock(key: str, fd: int) -> None:
    with contextlib.suppress(OSError):
        os.unlink(_lock_path(Path(key)))
    with contextlib.suppress(OSError):
        os.close(fd)


def _clean_stale(p: Path) -> None:
    """Under the lock: put back a folder left only as ``.NAME.old-*`` by a crash, remove stale temporaries."""
    olds = sorted(p.parent.glob(f".{glob_escape(p.name)}.old-*"))
    for old in olds:
        inner = old / p.name
        if not p.exists() and inner.is_dir():
            os.replace(inner, p)
        shutil.rmtree(old, ignore_errors=True)
    for tmp in p.parent.glob(f".{glob_escape(p.name)}.tmp-*"):
        shutil.rmtree(tmp, ignore_errors=True)


def glob_escape(name: str) -> str:
    return "".join(f"[{c}]" if c in "*?[" else c for c in name)


def claim(out, *, force: bool = False) -> Path:
    """Take ``out`` for this process before any work: validate it, lock it, clean stale
    temporaries. Returns the folder that will be written (a link followed). Raises FolderError."""
    text = str(out)
    p = _target(out)
    key = str(p)
    if key in _CLAIMS:
        return p
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise FolderError(f"--out {text}: cannot create {p.parent} ({exc.strerror})") from None
    fd = _lock(p, text)
    try:
        _clean_stale(p)
        _check_existing(p, text, force)
        probe = tempfile.mkdtemp(prefix=f".{p.name}.tmp-", dir=p.parent)  # the parent is writable (root ignores mode bits)
        os.rmdir(probe)
    except OSError as exc:
        _unlock(key, fd)
        raise FolderError(f"--out {text}: cannot write in {p.parent} ({exc.strerror})") from None
    except BaseException:
        _unlock(key, fd)
        raise
    _CLAIMS[key] = (fd, force)
    return p


def release(out) -> None:
    """Drop the lock taken by :func:`claim` (no-op if not claimed)."""
    try:
        p = _target(out)
    except InputError:
        return
    fd, _ = _CLAIMS.pop(str(p), (None, None))
    if fd is not None:
        _unlock(str(p), fd)


def release_all() -> None:
    """Drop every claim of this process and forget the inputs noted (the end of a command)."""
    for key, (fd, _) in list(_CLAIMS.items()):
        _unlock(key, fd)
    _CLAIMS.clear()
    _INPUTS.clear()


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two paths (Linux renameat2 RENAME_EXCHANGE); False where unsupported."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    AT_FDCWD, RENAME_EXCHANGE = -100, 2
    if fn(AT_FDCWD, os.fsencode(a), AT_FDCWD, os.fsencode(b), RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP):
        return False
    raise OSError(err, os.strerror(err), str(b))


def _manifest(tmp: Path, extra: dict | None) -> dict:
    from wingalign._version import __version__

    files = []
    for f in sorted(tmp.rglob("*")):
        if f.is_file() and f.name != MANIFEST:
            files.append({"path": f.relative_to(tmp).as_posix(), "sha256": sha256_file(f), "bytes": f.stat().st_size})
    return {
        "tool": "wingalign", "version": __version__,
        "command": [Path(sys.argv[0]).name] + sys.argv[1:] if sys.argv and sys.argv[0] else list(sys.argv),
        "cwd": os.getcwd(),
        "created_utc": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "python": sys.version.split()[0],
        "inputs": sorted(_INPUTS.values(), key=lambda d: d["path"]),
        "files": files,
        **(extra or {}),
    }


@contextlib.contextmanager
def atomic_folder(out, *, force: bool | None = None, manifest: dict | None = None):
    """Context manager: yields a temporary folder Path that replaces ``out`` on success.

    force: replace a folder holding another run (default: as given to :func:`claim`, else
    False). manifest: extra entries of manifest.json (e.g. the verdict)."""
    text = str(out)
    p = _target(out)
    claim(out, force=bool(force))  # no-op when the command claimed it before its work
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{p.name}.tmp-", dir=p.parent))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes 0700; a results folder is an ordinary folder
        try:
            yield tmp
            with open(tmp / MANIFEST, "w", encoding="utf-8") as fh:
                json.dump(_manifest(tmp, manifest), fh, indent=1, allow_nan=False)
                fh.write("\n")
            _swap(tmp, p, text)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
    except OSError as exc:
        raise FolderError(f"--out {text}: cannot write the results ({exc.strerror or exc}); nothing was written") from None
    finally:
        release(out)


def _swap(tmp: Path, p: Path, text: str) -> None:
    if not p.exists():
        os.replace(tmp, p)
        return
    if _exchange(tmp, p):  # tmp now holds the old run
        shutil.rmtree(tmp, ignore_errors=True)
        return
    old = Path(tempfile.mkdtemp(prefix=f".{p.name}.old-", dir=p.parent))
    os.replace(p, old / p.name)  # a crash here: the next claim() puts the old folder back
    os.replace(tmp, p)
    shutil.rmtree(old, ignore_errors=True)
