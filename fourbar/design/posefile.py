"""Pose files: an engineer's poses in, a pose set (N, 3, 2) out.

Two layouts, in CSV (a header row names the columns) or JSON:

- ``x, y, angle``: the position of the coupler's reference point and the coupler's angle, in
  **degrees** counter-clockwise. The three coupler points p, q, r are then placed in the coupler
  frame: q at the load point ``load_at`` (default the reference point itself), p and r at
  ``arm`` along the coupler's x and y axes from q (default: a tenth of the poses' spread), so
  the load acts at q as in the paper;
- ``px, py, qx, qy, rx, ry``: the three coupler points of each pose, as in the paper's Table 1
  (the load acts at q).

CSV: one pose per row, a header naming the columns (any order, case-insensitive, extra columns
ignored); lines starting with ``#`` are comments, and a comment ``# units: mm`` (first word) names
the length unit; rows are numbered by their line in the file. JSON: a list of objects with those
keys, or an object ``{"poses": [...], "units": "mm"}``; or the JSON a design wrote
(``python -m fourbar design ... --json OUT``): its prescribed poses (``points``, p, q, r) and its
length unit, so a design can be run again from its own record.
Every problem raises :class:`PoseFileError` (a ValueError) naming the file, the row and the
column.
"""
import csv
import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..model.poses import points_from_xytheta, validate_points

__all__ = ["PoseFile", "PoseFileError", "read_poses", "XYA_COLUMNS", "POINT_COLUMNS"]

XYA_COLUMNS = ("x", "y", "angle")
POINT_COLUMNS = ("px", "py", "qx", "qy", "rx", "ry")


class PoseFileError(ValueError):
    """A pose file that cannot be read: the message names the file, row and column."""


@dataclass(frozen=True, eq=False)
class PoseFile:
    """A pose file read by :func:`read_poses`: ``points`` (N, 3, 2); ``layout`` "x, y, angle" or
    "points"; ``units`` (the length unit label, "" if the file gives none); ``path``;
    ``angles_deg`` (N,) for the x, y, angle layout, else None."""
    points: np.ndarray
    layout: str
    units: str
    path: str
    angles_deg: np.ndarray = None
    rows: tuple = None                   # the file's row (CSV line, JSON entry) of each pose

    def name_rows(self, message):
        """``message`` about "pose(s) [j, ...]" (numbered in file order) with the file and its rows."""
        if not self.rows:
            return f"{self.path}: {message}"
        word = "row" if str(self.path).lower().endswith(".csv") else "pose"

        def rows(m):
            ks = [int(k) for k in re.findall(r"\d+", m.group(1))]
            named = [str(self.rows[k - 1]) for k in ks if 0 < k <= len(self.rows)]
            return m.group(0) + f" ({word}{'s' if len(named) > 1 else ''} {', '.join(named)})"
        return f"{self.path}: " + re.sub(r"pose\(s\) \[([\d, ]+)\]", rows, message, count=1)


def _rows_csv(path):
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as exc:
        raise PoseFileError(f"{path}: not a text file ({exc.reason})") from None
    numbered = [(k + 1, ln) for k, ln in enumerate(text.splitlines()) if ln.strip()]
    lines = [(k, ln) for k, ln in numbered if not ln.lstrip().startswith("#")]
    if not lines:
        raise PoseFileError(f"{path}: the file is empty; expected a header row "
                            f"({', '.join(XYA_COLUMNS)} or {', '.join(POINT_COLUMNS)}) and one row per pose")
    reader = csv.reader([ln for _, ln in lines], skipinitialspace=True)
    header = [h.strip().lower() for h in next(reader)]
    # rows are numbered by their line in the file (comment and blank lines counted)
    cells = [(k, r) for (k, _), r in zip(lines[1:], reader)]
    for lineno, r in cells:
        if any(c.strip() for c in r[len(header):]):      # e.g. decimal commas: 10,5 read as two values
            raise PoseFileError(f"{path}, row {lineno}: {len(r)} values for the {len(header)} columns {header} "
                                "(a decimal comma? write decimals with a point)")
    rows = [(k, dict(zip(header, (c.strip() for c in r)))) for k, r in cells]
    for lineno, row in rows:
        if len(row) < len(header) or any(v == "" for v in row.values()):
            missing = [h for h in header if not row.get(h)]
            raise PoseFileError(f"{path}, row {lineno}: missing value(s) for {missing}")
    return header, rows, _comment_units(ln for _, ln in numbered if ln.lstrip().startswith("#"))


def _comment_units(lines):
    """The length unit of a ``# units: mm, degrees; ...`` comment line (its first word), else ""."""
    for line in lines:
        text = line.strip().lstrip("#").strip()
        if text.lower().startswith("units:"):
            words = text.split(":", 1)[1].replace(",", " ").replace(";", " ").split()
            return words[0] if words else ""
    return ""


def _rows_json(path):
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise PoseFileError(f"{path}: not valid JSON ({exc})") from None
    units = ""
    if isinstance(data, dict):
        units = data.get("units", "")
        design = "poses" not in data and "points" in data and "mechanism" in data
        if design and isinstance(units, dict):         # a design's record: its length unit
            units = units.get("length", "")
            if not isinstance(units, str):
                raise PoseFileError(f"{path}: a design's 'units' 'length' must be a string such as \"mm\", got {units!r}")
        if not isinstance(units, str):
            raise PoseFileError(f"{path}: 'units' must be a string such as \"mm\", got {units!r}")
        data = _design_rows(path, data["points"]) if design else data.get("poses")
    if not isinstance(data, list) or not all(isinstance(r, dict) for r in data):
        raise PoseFileError(f"{path}: expected a list of pose objects, or {{\"poses\": [...]}}; each pose an object "
                            f"with keys {', '.join(XYA_COLUMNS)} or {', '.join(POINT_COLUMNS)}")
    rows = [(k + 1, {str(key).strip().lower(): v for key, v in r.items()}) for k, r in enumerate(data)]
    header = list(rows[0][1]) if rows else []
    return header, rows, units


def _design_rows(path, points):
    """The poses of a design's JSON record (its ``points``: N poses of p, q, r) as pose objects."""
    try:
        P = np.asarray(points, dtype=object)
        ok = P.ndim == 3 and P.shape[1:] == (3, 2)
    except ValueError:
        ok = False
    if not ok:
        raise PoseFileError(f"{path}: a design's 'points' must be a list of poses, each [p, q, r] as [x, y] pairs")
    return [dict(zip(POINT_COLUMNS, (c for pt in pose for c in pt))) for pose in P.tolist()]


def _number(path, lineno, col, value, unit_row="row"):
    try:
        if isinstance(value, bool):             # JSON true/false: float() would read 1.0 and 0.0
            raise TypeError
        v = float(value)
    except (TypeError, ValueError):
        raise PoseFileError(f"{path}, {unit_row} {lineno}, column '{col}': not a number: {value!r}") from None
    if not np.isfinite(v):
        raise PoseFileError(f"{path}, {unit_row} {lineno}, column '{col}': must be finite, got {value!r}")
    return v


def read_poses(path, load_at=(0.0, 0.0), arm=None, units=None):
    """Read a pose file (module notes) into a :class:`PoseFile`.

    Parameters
    ----------
    path : str or Path
        A ``.csv`` or ``.json`` file.
    load_at : (2,) array_like
        For the x, y, angle layout: the load point q in the coupler frame (reference point at
        the origin, x along the coupler's angle).
    arm : float, optional
        For the x, y, angle layout: distance of p and r from q; default a tenth of the spread of
        the reference points (the largest extent of their bounding box), or 1 if they coincide.
    units : str, optional
        Length unit label (overrides the file's ``units``).
    """
    path = Path(path)
    if not path.is_file():
        raise PoseFileError(f"{path}: no such file")
    kind = path.suffix.lower()
    if kind not in (".csv", ".json"):
        raise PoseFileError(f"{path}: unknown pose-file type '{path.suffix}'; use .csv or .json")
    header, rows, file_units = (_rows_csv if kind == ".csv" else _rows_json)(path)
    row_word = "row" if kind == ".csv" else "pose"
    if len(rows) < 3:
        raise PoseFileError(f"{path}: {len(rows)} pose(s); motion generation needs at least 3 (one per {row_word})")
    keys = set(header)
    if set(POINT_COLUMNS) <= keys:
        layout, cols = "points", POINT_COLUMNS
    elif set(XYA_COLUMNS) <= keys:
        layout, cols = "x, y, angle", XYA_COLUMNS
    else:
        raise PoseFileError(f"{path}: the header {header} has neither the columns {', '.join(XYA_COLUMNS)} "
                            f"(angle in degrees) nor {', '.join(POINT_COLUMNS)}")
    for lineno, row in rows:
        missing = [c for c in cols if c not in row]
        if missing:
            raise PoseFileError(f"{path}, {row_word} {lineno}: missing column(s) {missing}")
    vals = np.array([[_number(path, n, c, row[c], row_word) for c in cols] for n, row in rows])
    label = units if units is not None else file_units
    if layout == "points":
        pts = vals.reshape(-1, 3, 2)
        angles = None
    else:
        x, y, angles = vals.T
        if arm is None:
            spread = float(np.ptp(vals[:, :2], axis=0).max())
            arm = 0.1 * spread if spread > 0 else 1.0
        arm = float(arm)
        if not (np.isfinite(arm) and arm > 0):
            raise PoseFileError(f"arm must be a positive length, got {arm!r}")
        u, v = (float(c) for c in np.asarray(load_at, float).reshape(2))
        if not (np.isfinite(u) and np.isfinite(v)):
            raise PoseFileError(f"load_at (--load-at) must be two finite numbers, got {(u, v)}")
        local = ((u - arm, v), (u, v), (u, v + arm))
        try:
            pts = points_from_xytheta(x, y, angles, degrees=True, local_points=local)
        except ValueError as exc:          # e.g. coordinates so large that the coupler triangle overflows
            raise PoseFileError(f"{path}: no coupler points p, q, r can be built from these x, y, angle values "
                                f"(largest coordinate {np.abs(vals[:, :2]).max():.3g}, points {arm:.3g} apart): "
                                f"{exc}") from None
    try:
        pts = validate_points(pts, "points", min_poses=3, distinct=True)
    except ValueError as exc:
        # poses are counted in file order; say on which rows of the file they are
        text = re.sub(r"poses (\d+) and (\d+)", lambda m: m.group(0) + f" ({row_word}s " + " and ".join(
            str(rows[int(k) - 1][0]) for k in m.groups()) + ")", str(exc), count=1)
        raise PoseFileError(f"{path}: {text}") from None
    return PoseFile(points=pts, layout=layout, units=label, path=str(path), angles_deg=angles,
                    rows=tuple(n for n, _ in rows))
