"""Triangle meshes for the report's 3D view: a reader of STL (ASCII and binary) and OBJ.

``read_mesh(path, scale=1.0)`` returns a :class:`Mesh`: vertices (V, 3) and triangles
(F, 3) of vertex indices. Coordinates are multiplied by ``scale`` (the file's unit in
metres: 1e-3 for a mesh drawn in mm), so the result is SI like everything inside.

STL stores each triangle with its own three corners; the reader merges corners that are
bit-identical, so a closed STL surface comes back as a closed indexed mesh. OBJ polygons
with more than three corners are split into a fan of triangles; ``v/vt/vn`` references
and negative (relative) indices are understood, everything but ``v`` and ``f`` is skipped.

Errors are :class:`MeshError` (an :class:`~wingalign.model.errors.InputError`) naming the file,
the line or triangle, and the value. Never imported by the math modules.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError

__all__ = ["Mesh", "MeshError", "read_mesh", "read_stl", "read_obj", "write_stl"]


class MeshError(InputError):
    """A mesh file that cannot be read; the message names the file, line and value."""


@dataclass(frozen=True)
class Mesh:
    """An indexed triangle mesh.

    vertices: (V, 3) float, m (in the frame the file was drawn in, {M} for a wing).
    faces: (F, 3) int, indices into ``vertices``, counter-clockwise seen from outside
    when the file follows the STL/OBJ convention.
    """

    vertices: np.ndarray
    faces: np.ndarray

    def area(self) -> float:
        """Total surface area, m^2."""
        a, b, c = (self.vertices[self.faces[:, k]] for k in range(3))
        return float(0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum())

    def volume(self) -> float:
        """Signed enclosed volume (divergence theorem), m^3; positive for an outward-oriented closed surface."""
        a, b, c = (self.vertices[self.faces[:, k]] for k in range(3))
        return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)

    def transformed(self, R, X) -> np.ndarray:
        """Vertices moved by rigid motions. R: (..., 3, 3); X: (..., 3) m. Returns (..., V, 3) m."""
        return np.einsum("...ij,vj->...vi", np.asarray(R, dtype=float), self.vertices) + np.asarray(X, dtype=float)[..., None, :]


def read_mesh(path: str | Path, scale: float = 1.0) -> Mesh:
    """Read an STL (ASCII or binary) or OBJ file, chosen by the file's suffix.

    scale: metres per file unit (1.0 for a file in m, 1e-3 for mm).
    """
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix == ".stl":
        return read_stl(p, scale)
    if suffix == ".obj":
        return read_obj(p, scale)
    raise MeshError(f"{p}: unknown mesh format {p.suffix!r} (expected .stl or .obj)")


def _read_bytes(p: Path) -> bytes:
    try:
        return p.read_bytes()
    except OSError as exc:
        raise MeshError(f"{p}: cannot read the mesh file ({exc.strerror or exc})") from None


def _finish(p: Path, corners: np.ndarray, scale: float) -> Mesh:
    """Merge identical corners of (F, 3, 3) triangles into an indexed mesh."""
    if len(corners) == 0:
        raise MeshError(f"{p}: the mesh has no triangles")
    bad = np.argwhere(~np.isfinite(corners).all(axis=(1, 2)))
    if bad.size:
        k = int(bad[0, 0])
        raise MeshError(f"{p}: triangle {k} has a coordinate that is not finite: {corners[k].tolist()}")
    verts, inverse = np.unique(corners.reshape(-1, 3), axis=0, return_inverse=True)
    return Mesh(vertices=verts * float(scale), faces=inverse.reshape(-1, 3).astype(np.int64))


def read_stl(path: str | Path, scale: float = 1.0) -> Mesh:
    """Read an STL file, binary or ASCII (detected by content, not by the first word)."""
    p = Path(path)
    data = _read_bytes(p)
    if len(data) >= 84:
        (n,) = struct.unpack_from("<I", data, 80)
        if len(data) == 84 + 50 * n:
            rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")]), count=n, offset=84)
            return _finish(p, rec["v"].astype(float), scale)
        as_binary = f"as binary STL its {n} triangles need {84 + 50 * n} bytes, the file has {len(data)}"
    else:
        as_binary = f"{len(data)} bytes, shorter than a binary STL header"
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError:
        raise MeshError(f"{p}: neither a binary STL ({as_binary}) nor ASCII text") from None
    if not text.lstrip().lower().startswith("solid"):
        raise MeshError(f"{p}: not an STL file: {as_binary}; an ASCII STL starts with 'solid'")
    corners, tri = [], []
    for lineno, line in enumerate(text.splitlines(), 1):
        words = line.split()
        if not words or words[0].lower() != "vertex":
            if words and words[0].lower() == "endloop" and len(tri) != 3:
                raise MeshError(f"{p}: line {lineno}: a facet has {len(tri)} vertices, expected 3")
            if words and words[0].lower() == "endloop":
                corners.append(tri)
                tri = []
            continue
        try:
            xyz = [float(w) for w in words[1:]]
        except ValueError:
            raise MeshError(f"{p}: line {lineno}: cannot read {line.strip()!r} as 'vertex x y z'") from None
        if len(xyz) != 3:
            raise MeshError(f"{p}: line {lineno}: {line.strip()!r} has {len(xyz)} coordinates, expected 3")
        tri.append(xyz)
    return _finish(p, np.array(corners, dtype=float).reshape(-1, 3, 3), scale)


def _obj_index(word: str, nv: int, p: Path, lineno: int) -> int:
    head = word.split("/")[0]
    try:
        k = int(head)
    except ValueError:
        raise MeshError(f"{p}: line {lineno}: face index {word!r} is not an integer") from None
    idx = k - 1 if k > 0 else nv + k
    if k == 0 or not 0 <= idx < nv:
        raise MeshError(f"{p}: line {lineno}: face index {k} refers to no vertex (the file has {nv} so far)")
    return idx


def read_obj(path: str | Path, scale: float = 1.0) -> Mesh:
    """Read the vertices and faces of a Wavefront OBJ file (polygons split into fans)."""
    p = Path(path)
    try:
        text = _read_bytes(p).decode("utf-8")
    except UnicodeDecodeError:
        raise MeshError(f"{p}: an OBJ file must be UTF-8 text") from None
    verts, faces = [], []
    for lineno, line in enumerate(text.splitlines(), 1):
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        if words[0] == "v":
            try:
                xyz = [float(w) for w in words[1:4]]
            except ValueError:
                raise MeshError(f"{p}: line {lineno}: cannot read {line.strip()!r} as 'v x y z'") from None
            if len(xyz) != 3 or not np.isfinite(xyz).all():
                raise MeshError(f"{p}: line {lineno}: {line.strip()!r} needs 3 finite coordinates")
            verts.append(xyz)
        elif words[0] == "f":
            idx = [_obj_index(w, len(verts), p, lineno) for w in words[1:]]
            if len(idx) < 3:
                raise MeshError(f"{p}: line {lineno}: a face needs at least 3 vertices, got {len(idx)}")
            faces.extend([idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1))
    if not faces:
        raise MeshError(f"{p}: the mesh has no faces")
    return Mesh(vertices=np.array(verts, dtype=float) * float(scale), faces=np.array(faces, dtype=np.int64))


def write_stl(path: str | Path, mesh: Mesh, *, binary: bool = True, scale: float = 1.0) -> None:
    """Write ``mesh`` as an STL (vertices divided by ``scale``: the file's unit in m)."""
    tri = mesh.vertices[mesh.faces] / float(scale)  # (F, 3, 3)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    if binary:
        rec = np.zeros(len(tri), dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")]))
        rec["n"], rec["v"] = n, tri
        with open(path, "wb") as fh:
            fh.write(b"wingalign mesh".ljust(80, b" "))
            fh.write(struct.pack("<I", len(tri)))
            fh.write(rec.tobytes())
        return
    lines = ["solid wingalign"]
    for nk, t in zip(n, tri):
        lines.append(f"  facet normal {nk[0]:.9g} {nk[1]:.9g} {nk[2]:.9g}\n    outer loop")
        lines += [f"      vertex {v[0]:.9g} {v[1]:.9g} {v[2]:.9g}" for v in t]
        lines.append("    endloop\n  endfacet")
    lines.append("endsolid wingalign\n")
    Path(path).write_text("\n".join(lines))
