"""Writes paper-wing.stl: a tapered wing panel (binary STL, mm, wing frame {M}) whose flat
lower skin lies 40 mm above the paper's three end-effector centres, for the example cell
cells/paper-2009-mesh.toml. Run: python cells/meshes/make_paper_wing.py"""
from pathlib import Path

import numpy as np

from wingalign.mesh import Mesh, write_stl

R_ATTACH = np.array([[500, 1100, 1200], [-450, 1320, 1250], [250, -1500, 1100]], float)  # mm, the paper's r_i
BALL = 40.0  # mm, skin above the ball centre


def panel(K=20, span=(-1900.0, 1700.0), stations=13):
    r1, r2, r3 = R_ATTACH
    n = np.cross(r2 - r1, r3 - r1)
    n = n if n[2] > 0 else -n
    n /= np.linalg.norm(n)

    def lower_z(x, y):  # plane n . (p - r1) = BALL
        return r1[2] + (BALL - n[0] * (x - r1[0]) - n[1] * (y - r1[1])) / n[2]

    u = 0.5 * (1 - np.cos(np.linspace(0, np.pi, K + 1)))  # chord stations, dense at the edges
    thick = 5 * 0.12 * (0.2969 * np.sqrt(u) - 0.126 * u - 0.3516 * u**2 + 0.2843 * u**3 - 0.1036 * u**4)  # NACA 0012 half, closed TE
    rings = []
    for y in np.linspace(*span, stations):
        s = (y - span[0]) / (span[1] - span[0])
        le, te = -1000 + 250 * s, 1000 - 250 * s  # taper: 2.0 m root chord, 1.5 m tip chord
        x = le + u * (te - le)
        zl = lower_z(x, y)
        zu = zl + 2 * thick * (te - le)
        low = np.stack([x, np.full_like(x, y), zl], -1)[::-1]  # TE -> LE
        up = np.stack([x, np.full_like(x, y), zu], -1)[1:-1]  # LE -> TE, ends shared
        rings.append(np.concatenate([low, up]))
    rings = np.array(rings)  # (S, 2K, 3)
    S, M, _ = rings.shape
    V = [rings.reshape(-1, 3), rings[0].mean(0, keepdims=True), rings[-1].mean(0, keepdims=True)]
    F = []
    for a in range(S - 1):
        for b in range(M):
            p, q, r, t = a * M + b, a * M + (b + 1) % M, (a + 1) * M + b, (a + 1) * M + (b + 1) % M
            F += [[p, q, t], [p, t, r]]
    c0, c1 = S * M, S * M + 1
    F += [[c0, (b + 1) % M, b] for b in range(M)]
    F += [[c1, (S - 1) * M + b, (S - 1) * M + (b + 1) % M] for b in range(M)]
    mesh = Mesh(np.concatenate(V), np.array(F))
    if mesh.volume() < 0:
        mesh = Mesh(mesh.vertices, mesh.faces[:, ::-1].copy())
    return mesh


if __name__ == "__main__":
    out = Path(__file__).with_name("paper-wing.stl")
    m = panel()
    write_stl(out, m, binary=True)
    print(f"{out}: {len(m.faces)} triangles, volume {m.volume() / 1e9:.4f} m^3, area {m.area() / 1e6:.3f} m^2")
