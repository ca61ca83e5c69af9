"""The calibration measurements file, and the corrected cell file.

Measurements: a point-like text file, read by the one reader of every point file
(:func:`wingalign.metrology.pointfile.read_layout`: commas, semicolons with decimal
commas, tabs or runs of spaces; ``#`` or ``//`` comments; a header that may be written as
the last comment line, as SpatialAnalyzer exports it), a header line, then one measured
point per line::

    # calibration of cell paper-2009, tracker in {F}
    config,point,x [mm],y [mm],z [mm],sigma [mm],P1_x [mm],P1_y [mm],P1_z [mm],P2_x [mm],...
    C1,P1,512.301,1102.118,1201.560,0.012,12.0,2.5,1.0,...
    C5,ERS1,1012.7,1101.2,1400.3,0.012,12.0,2.5,1.0,...

* ``config``: the joint configuration's label; every row of a configuration carries the
  same joint readings ``<positioner>_x, _y, _z`` (all N positioners, checked).
* ``point`` (or ``name``, ``target``...: the point files' name columns): a positioner's
  name (the tracker measured that positioner's ball centre, the wing off) or the name of
  a wing reference point (the wing resting on the balls), whose nominal coordinates in
  {M} come from the ``--nominal`` point file. SpatialAnalyzer's ``Collection::Group::Target``
  names the point ``Target``.
* ``x, y, z``: the measured point in the cell frame {F}; optional ``sigma`` (or
  ``uncertainty``, 1-sigma, isotropic) or ``sx, sy, sz``. Without sigmas the fit uses
  unit weights and scales the covariance by chi^2 / dof.
* Units, as in every point file: a column may carry its unit (``x [mm]``, ``P1_z (in)``);
  a column without one is in the file's unit: a ``# Units: mm`` / ``// Units: Millimeters``
  comment or the x, y, z columns' unit, else ``--unit`` (default mm).
* Other columns (a time stamp, a tolerance...) are ignored and named in the file's
  description (:attr:`Measurements.description`, printed by ``wingalign calibrate``).

Every problem raises :class:`CalibrationFileError` (exit 2) naming file, line and value.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from wingalign.metrology.pointfile import (_AXIS_COLS, _NAME_COLS, _SIGMA_COLS, PointFileError, column_scale, coordinate, file_unit,
                                           layout_words, length_unit, read_layout, split_name)
from wingalign.metrology.pointtable import split_header
from wingalign.model.errors import InputError
from wingalign.study.calibration import PARAMS, Measurements

__all__ = ["CalibrationFileError", "read_measurements", "write_measurements", "corrected_cell_text", "result_dict", "FORMAT_HELP"]

FORMAT_HELP = "expected a header config,point,x,y,z[,sigma | sx,sy,sz],<positioner>_x,_y,_z for every positioner (units in brackets, e.g. x [mm])"
#: the point-name columns of a measurements file (the point files' names, "point" first)
_POINT_COLS = ("point",) + _NAME_COLS


class CalibrationFileError(InputError):
    """A measurements file that cannot be used; names file, line and value."""


def _key(text: str) -> str:
    """A column name as the reader compares it (pointtable.split_header: lower case, "_" as " ")."""
    return split_header(text)[0]


def _roles(path, line, head, names):
    """Header fields -> ({column index: (role, unit or None)}, sigma roles, ignored names).
    Roles: config, point, x, y, z, sigma / sx, sy, sz, and "<positioner>_<axis>"."""
    joints = {_key(f"{n}_{a}"): f"{n}_{a}" for n in names for a in "xyz"}
    keys = [split_header(f) for f in head]
    point = next((k for k in _POINT_COLS if k in [h for h, _ in keys]), None)
    roles, seen, ignored = {}, {}, []
    for i, (k, u) in enumerate(keys):
        role = ("config" if k == "config" else "point" if k == point else k if k in ("x", "y", "z") else
                "sigma" if k in _SIGMA_COLS else _AXIS_COLS.get(k) or joints.get(k))
        if role is None:
            ignored.append(head[i] or f"column {i + 1}")
            continue
        if role in seen:
            raise CalibrationFileError(f"{path}: line {line}: column {head[i]!r} appears twice (columns {seen[role] + 1} and {i + 1})")
        seen[role] = i
        roles[i] = (role, u)
    shown = ["config", "point", "x", "y", "z"] + list(joints.values())
    missing = [c for c in shown if c not in seen]
    if missing:
        extra = f" (columns not used: {', '.join(ignored)}; cell positioners: {', '.join(names)})" if ignored else ""
        raise CalibrationFileError(f"{path}: line {line}: header lacks {', '.join(missing)}{extra}; {FORMAT_HELP}")
    per = [c for c in ("sx", "sy", "sz") if c in seen]
    if "sigma" in seen and per or per and len(per) != 3:
        raise CalibrationFileError(f"{path}: line {line}: give sigma, or all of sx, sy, sz")
    return roles, (["sigma"] if "sigma" in seen else per), ignored


def read_measurements(path, names, *, nominal=None, unit: str = "mm") -> Measurements:
    """Read a measurements file for a cell of positioners ``names``.

    nominal: a :class:`~wingalign.metrology.pointfile.PointSet` of the wing's reference
    points in {M} (needed when rows name such points). unit: the length unit of columns
    the file gives none for (``--unit``). Returns :class:`Measurements` (SI) whose
    ``description`` says how the file was read.
    """
    p = Path(path)
    try:
        return _read(p, list(names), nominal, unit)
    except CalibrationFileError:
        raise
    except PointFileError as exc:
        raise CalibrationFileError(str(exc).replace("point file", "measurements file")) from None


def _read(p: Path, names: list, nominal, unit: str) -> Measurements:
    length_unit(unit)
    table = read_layout(p)
    rows = list(table.rows)
    if table.header is None:
        if not rows:
            raise CalibrationFileError(f"{p}: empty measurements file; {FORMAT_HELP}")
        line, head = rows.pop(0)  # a header without x, y, z: named as lacking them
        table = dataclasses.replace(table, header=head, header_line=line)
    roles, sig_cols, ignored = _roles(p, table.header_line, table.header, names)
    fu, source = file_unit(p, table, roles, None, unit, "--unit")
    col = {r: i for i, (r, _) in roles.items()}
    scale = {r: (1.0 if r in ("config", "point") else column_scale(p, table, i, u or fu)) for i, (r, u) in roles.items()}
    width = len(table.header)
    jcols = [f"{n}_{a}" for n in names for a in "xyz"]
    nom = {} if nominal is None else dict(zip(nominal.names, nominal.xyz))
    configs, joint, seen = [], [], {}
    ball, ers, taken = [], [], set()
    for lineno, f in rows:
        if len(f) != width:
            raise CalibrationFileError(f"{p}: line {lineno}: {len(f)} fields, the header has {width} ({table.layout})")
        cfg, (_, name) = f[col["config"]], split_name(f[col["point"]])
        if not cfg or not name:
            raise CalibrationFileError(f"{p}: line {lineno}: empty config or point name")

        def val(c):
            return coordinate(p, f"line {lineno}, point {name!r}", c, f[col[c]], scale[c])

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
        if (k, name) in taken:
            raise CalibrationFileError(f"{p}: line {lineno}: point {name!r} measured twice in config {cfg!r}")
        taken.add((k, name))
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

    desc = [layout_words(table), f"{fu} ({source})", f"{len(ball) + len(ers)} points in {len(configs)} configuration{'s' if len(configs) > 1 else ''}"]
    if ignored:
        desc.append(f"{len(ignored)} column{'s' if len(ignored) > 1 else ''} ignored ({', '.join(ignored)})")
    return Measurements(
        names=tuple(names), configs=tuple(configs), joint=np.array(joint),
        ball_config=np.array([r[0] for r in ball], dtype=int), ball_pos=np.array([r[2] for r in ball], dtype=int),
        ball_xyz=arr(ball, 3, (-1, 3)), ball_sigma=arr(ball, 4, (-1, 3)),
        ers_config=np.array([r[0] for r in ers], dtype=int), ers_names=tuple(r[1] for r in ers),
        ers_nominal=arr(ers, 2, (-1, 3)), ers_xyz=arr(ers, 3, (-1, 3)), ers_sigma=arr(ers, 4, (-1, 3)),
        sigma_given=bool(sig_cols), lines=tuple(r[5] for r in ball) + tuple(r[5] for r in ers), source=str(p),
        description=", ".join(desc),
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
