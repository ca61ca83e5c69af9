"""The calibration measurements file, and the corrected cell file.

Measurements: CSV text (UTF-8), ``#`` comments and blank lines ignored, a header line,
then one measured point per line::

    # calibration of cell paper-2009, tracker in {F}
    config,point,x [mm],y [mm],z [mm],sigma [mm],P1_x [mm],P1_y [mm],P1_z [mm],P2_x [mm],...
    C1,P1,512.301,1102.118,1201.560,0.012,12.0,2.5,1.0,...
    C5,ERS1,1012.7,1101.2,1400.3,0.012,12.0,2.5,1.0,...

* ``config``: the joint configuration's label; every row of a configuration carries the
  same joint readings ``<positioner>_x, _y, _z`` (all N positioners, checked).
* ``point``: a positioner's name (the tracker measured that positioner's ball centre, the
  wing off) or the name of a wing reference point (the wing resting on the balls), whose
  nominal coordinates in {M} come from the ``--nominal`` point file.
* ``x, y, z``: the measured point in the cell frame {F}; optional ``sigma`` (1-sigma,
  isotropic) or ``sx, sy, sz``. Without sigmas the fit uses unit weights and scales the
  covariance by chi^2 / dof.
* Units in the header: a column name may carry its unit in brackets (``x [mm]``,
  ``P1_z [in]``); a column without one is in ``--unit`` (default mm, as the point files of
  :mod:`wingalign.metrology.pointfile`).

Every problem raises :class:`CalibrationFileError` (exit 2) naming file, line and value.
"""
from __future__ import annotations

import io
import math
import re
from pathlib import Path

import numpy as np

from wingalign.metrology.pointfile import PointFileError, _fields, _text, length_unit
from wingalign.model.errors import InputError
from wingalign.study.calibration import PARAMS, Measurements

__all__ = ["CalibrationFileError", "read_measurements", "write_measurements", "corrected_cell_text", "result_dict", "FORMAT_HELP"]

FORMAT_HELP = "expected a header config,point,x,y,z[,sigma | sx,sy,sz],<positioner>_x,_y,_z for every positioner (units in brackets, e.g. x [mm])"
_HEAD = re.compile(r"^\s*([A-Za-z0-9_.\- ]*?)\s*(?:\[([^\]]*)\])?\s*$")


class CalibrationFileError(InputError):
    """A measurements file that cannot be used; names file, line and value."""


def _columns(path, head_line, head, names, unit):
    """Column name -> (index, metres per unit)."""
    cols = {}
    for i, raw in enumerate(_fields(path, head_line, head, CalibrationFileError)):
        m = _HEAD.match(raw)
        if not m:
            raise CalibrationFileError(f"{path}: line {head_line}: cannot read column {raw!r}; {FORMAT_HELP}")
        key, u = m.group(1).strip(), m.group(2)
        low = key.lower()
        if low in cols:
            raise CalibrationFileError(f"{path}: line {head_line}: column {key!r} appears twice")
        scale = 1.0
        if low not in ("config", "point"):
            try:
                scale = length_unit(u.strip() if u else unit)
            except PointFileError as exc:
                raise CalibrationFileError(f"{path}: line {head_line}: column {raw.strip()!r}: {exc}") from None
        cols[low] = (i, scale)
    shown = ["config", "point", "x", "y", "z"] + [f"{n}_{a}" for n in names for a in "xyz"]
    need = [c.lower() for c in shown]
    missing = [c for c, low in zip(shown, need) if low not in cols]
    if missing:
        raise CalibrationFileError(f"{path}: line {head_line}: header lacks {', '.join(missing)}; {FORMAT_HELP}")
    allowed = set(need) | {"sigma", "sx", "sy", "sz"}
    extra = [c for c in cols if c not in allowed]
    if extra:
        raise CalibrationFileError(f"{path}: line {head_line}: unknown column(s) {', '.join(extra)} (cell positioners: {', '.join(names)})")
    per = [c for c in ("sx", "sy", "sz") if c in cols]
    if "sigma" in cols and per or per and len(per) != 3:
        raise CalibrationFileError(f"{path}: line {head_line}: give sigma, or all of sx, sy, sz")
    return cols, (["sigma"] if "sigma" in cols else per)


def _num(path, lineno, label, text, scale):
    try:
        x = float(text)
    except ValueError:
        raise CalibrationFileError(f"{path}: line {lineno}: {label} = {text!r} is not a number") from None
    if not math.isfinite(x):
        raise CalibrationFileError(f"{path}: line {lineno}: {label} = {text!r} is not finite")
    return x * scale


def read_measurements(path, names, *, nominal=None, unit: str = "mm") -> Measurements:
    """Read a measurements file for a cell of positioners ``names``.

    nominal: a :class:`~wingalign.metrology.pointfile.PointSet` of the wing's reference
    points in {M} (needed when rows name such points). Returns :class:`Measurements` (SI).
    """
    p = Path(path)
    try:
        text = _text(p)
    except PointFileError as exc:
        raise CalibrationFileError(str(exc).replace("point file", "measurements file")) from None
    rows = [(i, ln) for i, ln in enumerate(io.StringIO(text), start=1) if ln.strip() and not ln.strip().startswith("#")]
    if not rows:
        raise CalibrationFileError(f"{p}: empty measurements file; {FORMAT_HELP}")
    cols, sig_cols = _columns(p, rows[0][0], rows[0][1], names, unit)
    width = max(i for i, _ in cols.values()) + 1
    jcols = [f"{n}_{a}".lower() for n in names for a in "xyz"]
    nom = {} if nominal is None else dict(zip(nominal.names, nominal.xyz))
    configs, joint, seen = [], [], {}
    ball, ers, lines = [], [], []
    for lineno, line in rows[1:]:
        f = [x.strip() for x in _fields(p, lineno, line, CalibrationFileError)]
        if len(f) != width:
            raise CalibrationFileError(f"{p}: line {lineno}: {len(f)} fields, the header has {width}")

        def val(c):
            i, s = cols[c]
            return _num(p, lineno, c, f[i], s)

        cfg, name = f[cols["config"][0]], f[cols["point"][0]]
        if not cfg or not name:
            raise CalibrationFileError(f"{p}: line {lineno}: empty config or point name")
        j = np.array([val(c) for c in jcols]).reshape(-1, 3)
        if cfg not in seen:
            seen[cfg] = (len(configs), lineno)
            configs.append(cfg)
            joint.append(j)
        k, first = seen[cfg]
        if np.abs(joint[k] - j).max() > 1e-9:
            raise CalibrationFileError(f"{p}: line {lineno}: config {cfg!r} has joint readings different from its line {first}; a configuration is one set of joint readings")
        xyz = [val(c) for c in "xyz"]
        if sig_cols:
            s = [val(c) for c in sig_cols]
            if not all(v > 0 for v in s):
                raise CalibrationFileError(f"{p}: line {lineno}: point {name!r}: sigma must be positive")
            s = s * 3 if len(s) == 1 else s
        else:
            s = [1.0, 1.0, 1.0]
        if (k, name) in {(r[0], r[1]) for r in ball + ers}:
            raise CalibrationFileError(f"{p}: line {lineno}: point {name!r} measured twice in config {cfg!r}")
        if name in names:
            ball.append((k, name, names.index(name), xyz, s, lineno))
        elif name in nom:
            ers.append((k, name, nom[name], xyz, s, lineno))
        elif nominal is None:
            raise CalibrationFileError(f"{p}: line {lineno}: point {name!r} is not a positioner ({', '.join(names)}); "
                                       "for wing reference points give their nominal coordinates with --nominal")
        else:
            raise CalibrationFileError(f"{p}: line {lineno}: point {name!r} is neither a positioner ({', '.join(names)}) nor in {nominal.source}")
    if not ball and not ers:
        raise CalibrationFileError(f"{p}: no measurements (only the header)")

    def arr(rs, i, shape):
        return np.array([r[i] for r in rs], dtype=float).reshape(shape)

    return Measurements(
        names=tuple(names), configs=tuple(configs), joint=np.array(joint),
        ball_config=np.array([r[0] for r in ball], dtype=int), ball_pos=np.array([r[2] for r in ball], dtype=int),
        ball_xyz=arr(ball, 3, (-1, 3)), ball_sigma=arr(ball, 4, (-1, 3)),
        ers_config=np.array([r[0] for r in ers], dtype=int), ers_names=tuple(r[1] for r in ers),
        ers_nominal=arr(ers, 2, (-1, 3)), ers_xyz=arr(ers, 3, (-1, 3)), ers_sigma=arr(ers, 4, (-1, 3)),
        sigma_given=bool(sig_cols), lines=tuple(r[5] for r in ball) + tuple(r[5] for r in ers), source=str(p),
    )


def write_measurements(meas: Measurements, path, *, comment: str | None = None) -> None:
    """Write ``meas`` in the measurements format (mm, 6 decimals: 1 nm)."""
    head = ["config", "point", "x [mm]", "y [mm]", "z [mm]"] + (["sx [mm]", "sy [mm]", "sz [mm]"] if meas.sigma_given else [])
    head += [f"{n}_{a} [mm]" for n in meas.names for a in "xyz"]
    out = [f"# {comment}"] if comment else []
    out.append(",".join(head))
    rows = [(k, meas.names[i], x, s) for k, i, x, s in zip(meas.ball_config, meas.ball_pos, meas.ball_xyz, meas.ball_sigma)]
    rows += list(zip(meas.ers_config, meas.ers_names, meas.ers_xyz, meas.ers_sigma))
    for k, name, x, s in sorted(rows, key=lambda r: r[0]):
        vals = list(x * 1e3) + (list(s * 1e3) if meas.sigma_given else []) + list(meas.joint[k].ravel() * 1e3)
        out.append(",".join([meas.configs[k], name] + [f"{v:.6f}" for v in vals]))
    Path(path).write_text("\n".join(out) + "\n")


def corrected_cell_text(source_text: str, result, *, note: str) -> str:
    """The cell file's text with base origins, yaws and ball centres (attach) replaced by
    the calibrated cell's, every other line and comment kept (tomlkit). note: a comment
    line put at the top (what calibrated it and what stayed unidentified)."""
    import tomlkit

    doc = tomlkit.parse(source_text)
    cell = result.cell
    for i, tab in enumerate(doc["positioner"]):
        _set_array(tab, "attach", [f"{v * 1e3:.4f} mm" for v in cell.attach[i]])
        if "base" not in tab:
            tab["base"] = tomlkit.inline_table()
        base = tab["base"]
        base["origin"] = [f"{v * 1e3:.4f} mm" for v in cell.base_origin[i]]
        base["yaw"] = f"{np.degrees(cell.base_yaw[i]):.7f} deg"
    body = tomlkit.dumps(doc)
    head = "".join(f"# {ln}\n" for ln in note.splitlines())
    return head + body


def _set_array(tab, key, values):
    import tomlkit

    new = tomlkit.array()
    new.extend(values)
    old = tab.get(key)
    if old is not None and getattr(old, "trivia", None) is not None:
        new.trivia.comment_ws = old.trivia.comment_ws
        new.trivia.comment = old.trivia.comment
    tab[key] = new


def result_dict(result, meas: Measurements) -> dict:
    """JSON-ready summary, SI: per parameter nominal, estimate (None if unidentified),
    sigma, correction; the unidentified list; correlation; residuals per row; chi2, dof."""
    per = {}
    for lab, n0, est, sd, ok in zip(result.labels, result.nominal, result.estimate, result.sigma, result.identified):
        per[lab] = {"nominal": n0, "estimate": est if ok else None, "sigma": sd if ok else None,
                    "correction": (est - n0) if ok else None, "identified": bool(ok)}
    sd = np.where(result.identified, result.sigma, np.nan)
    corr = result.cov / np.outer(sd, sd)
    rows = []
    for k, i, e, ln in zip(meas.ball_config, meas.ball_pos, result.residual_ball, meas.lines[: len(meas.ball_pos)]):
        rows.append({"config": meas.configs[k], "point": meas.names[i], "line": ln, "residual_m": e, "distance_m": float(np.linalg.norm(e))})
    for k, nm, e, ln in zip(meas.ers_config, meas.ers_names, result.residual_ers, meas.lines[len(meas.ball_pos):]):
        rows.append({"config": meas.configs[k], "point": nm, "line": ln, "residual_m": e, "distance_m": float(np.linalg.norm(e))})
    dist = np.array([r["distance_m"] for r in rows])
    return {
        "parameters": per,
        "parameter_order": list(PARAMS),
        "unidentified": result.unidentified,
        "rank": result.rank,
        "parameters_total": len(result.labels),
        "relative_singular_values": result.singular,
        "correlation": {lab: {l2: (None if not np.isfinite(c) else float(c)) for l2, c in zip(result.labels, row)} for lab, row in zip(result.labels, corr)},
        "chi2": result.chi2,
        "dof": result.dof,
        "covariance_scale": result.scale,
        "sigmas_from_file": meas.sigma_given,
        "converged": result.converged,
        "residual_rms_m": float(np.sqrt((dist**2).mean())),
        "residual_max_m": float(dist.max()),
        "residuals": rows,
        "configs": len(meas.configs),
        "rows": meas.rows,
    }
