"""``python -m fourbar design POSES [options]``: the engineer's main job.

Exit codes: 0 a design that meets everything (poses reached within the tolerance, every limit
held, the synthesis's constraints and its independent check); 1 a design that does not (the
message names the limit and the poses, or the pose error); 2 bad input (a bad or missing file,
a missing column, a non-numeric cell, an unwritable output path, an inconsistent option), reported
before any work starts, without a traceback.
"""
import argparse
import os
import sys
from pathlib import Path

__all__ = ["add_parser", "run"]

_OUTPUTS = ("json", "dxf", "svg", "csv", "figures")


def add_parser(sub):
    p = sub.add_parser("design", help="synthesize a four-bar for your poses and write a buildable design",
                       description=__doc__.splitlines()[0],
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("poses", type=Path, metavar="POSES",
                   help="CSV or JSON pose file: columns x, y, angle (degrees) or px, py, qx, qy, rx, ry")
    p.add_argument("--units", default=None, help="length unit label (e.g. mm, in); default the file's, else none")
    p.add_argument("--grashof", default="any", choices=("any", "crank-rocker", "double-crank", "rocker"),
                   help="how the input is driven, as in fourbar.integrated_synthesis: crank-rocker or "
                        "double-crank (a crank through full turns, that Grashof type), rocker (the input rocks "
                        "over part of a turn through the poses: any Grashof type), any (the three searches from "
                        "the same starts, the best of all); the result says which type it found")
    p.add_argument("--mu-min", type=float, default=40.0, help="smallest transmission angle (deg)")
    p.add_argument("--mu-max", type=float, default=140.0, help="largest transmission angle (deg)")
    p.add_argument("--starts", type=int, default=64, help="starting points of the multistart search")
    p.add_argument("--seed", type=int, default=0, help="seed of the starting points")
    p.add_argument("--displacements", default="auto", choices=("auto", "affine", "rigid"),
                   help="displacement matrices: eq 3 (affine), least-squares rigid fits (rigid; for measured, "
                        "noisy poses), or eq 3 for exact data and rigid fits for rounded data (auto)")
    p.add_argument("--pose-tolerance", type=float, default=None,
                   help="largest acceptable pose error (length); default 1e-3 of the poses' size")
    p.add_argument("--min-link", type=float, default=None,
                   help="shortest link length allowed (length), e.g. what can be built: a constraint on crank, "
                        "coupler, follower and ground; default none (only links under 1 %% of the poses' size are "
                        "refused as degenerate)")
    g = p.add_argument_group("load case (all of --force, --E, --crank-diameter, --follower-diameter, --tau-max, "
                             "--delta-max together; none: a kinematic design)")
    g.add_argument("--force", type=float, nargs=2, metavar=("FX", "FY"), help="force on the coupler")
    g.add_argument("--load-at", type=float, nargs=2, metavar=("U", "V"), default=None,
                   help="load point in the coupler frame (x, y, angle files); default the reference point")
    g.add_argument("--E", type=float, help="Young's modulus of crank and follower")
    g.add_argument("--crank-diameter", type=float, help="solid round crank diameter")
    g.add_argument("--follower-diameter", type=float, help="solid round follower diameter")
    g.add_argument("--tau-max", type=float, help="largest crank torque (eq 18)")
    g.add_argument("--delta-max", type=float, help="largest crank-tip deflection (eq 25)")
    g.add_argument("--yield-strength", type=float, default=None, help="Johnson's load for short followers")
    g.add_argument("--size-sections", action="store_true",
                   help="also the smallest crank and follower diameters that meet the limits for the designed "
                        "mechanism, at the configurations it reaches, as the loads per pose (fourbar.size_sections; "
                        "in the JSON under 'sizing')")
    g.add_argument("--allowable-stress", type=float, default=None,
                   help="with --size-sections: also size for the crank's bending and the follower's axial stress")
    o = p.add_argument_group("outputs")
    o.add_argument("--json", type=Path, metavar="OUT", help="the design as JSON")
    o.add_argument("--dxf", type=Path, metavar="OUT", help="a DXF drawing of the linkage at pose 1")
    o.add_argument("--svg", type=Path, metavar="OUT", help="an SVG figure of the linkage and the poses")
    o.add_argument("--csv", type=Path, metavar="OUT", help="a CSV link table")
    o.add_argument("--figures", type=Path, metavar="DIR", help="a folder for the figures (design.svg: the mechanism "
                   "in the poses)")
    return p


class _BadInput(ValueError):
    pass


def _check_output(path, is_dir=False):
    """Fail now, not after the synthesis, when ``path`` cannot be written."""
    if path is None:
        return
    if is_dir:
        target = path if path.exists() else path.parent
        if path.exists() and not path.is_dir():
            raise _BadInput(f"{path}: exists and is not a folder")
    else:
        if path.is_dir():
            raise _BadInput(f"{path}: is a folder, expected a file path")
        target = path.parent if str(path.parent) else Path(".")
    if not target.exists():
        raise _BadInput(f"{path}: the folder {target} does not exist")
    if not os.access(target, os.W_OK):
        raise _BadInput(f"{path}: cannot write in {target} (permission denied)")


def _load_case(ns):
    from ..model.elastic import LoadCase, RoundRod
    names = {"force": ns.force, "E": ns.E, "crank-diameter": ns.crank_diameter,
             "follower-diameter": ns.follower_diameter, "tau-max": ns.tau_max, "delta-max": ns.delta_max}
    given = [k for k, v in names.items() if v is not None]
    if not given:
        if ns.yield_strength is not None:
            raise _BadInput("--yield-strength needs a load case (--force, --E, ...)")
        return None
    missing = [f"--{k}" for k, v in names.items() if v is None]
    if missing:
        raise _BadInput(f"a load case needs {', '.join(missing)} too (given: {', '.join('--' + k for k in given)})")
    try:
        return LoadCase(force=ns.force, tau_max=ns.tau_max, delta_max=ns.delta_max,
                        crank=RoundRod(ns.E, ns.crank_diameter), follower=RoundRod(ns.E, ns.follower_diameter),
                        yield_strength=ns.yield_strength)
    except ValueError as exc:
        raise _BadInput(f"load case: {exc}") from None


def _validate(ns):
    from .posefile import read_poses
    if ns.starts < 1:
        raise _BadInput(f"--starts must be at least 1, got {ns.starts}")
    if ns.seed < 0:
        raise _BadInput(f"--seed must be >= 0, got {ns.seed}")
    if not 0.0 <= ns.mu_min < ns.mu_max <= 180.0:
        raise _BadInput(f"need 0 <= --mu-min < --mu-max <= 180 (deg), got {ns.mu_min} and {ns.mu_max}")
    if ns.pose_tolerance is not None and not ns.pose_tolerance > 0:
        raise _BadInput(f"--pose-tolerance must be positive, got {ns.pose_tolerance}")
    if ns.min_link is not None and not 0.0 <= ns.min_link < float("inf"):
        raise _BadInput(f"--min-link must be a finite length >= 0, got {ns.min_link}")
    for name in ("json", "dxf", "svg", "csv"):
        _check_output(getattr(ns, name))
    _check_output(ns.figures, is_dir=True)
    lc = _load_case(ns)
    if ns.allowable_stress is not None and not ns.size_sections:
        raise _BadInput("--allowable-stress applies with --size-sections")
    if ns.size_sections and lc is None:
        raise _BadInput("--size-sections needs the load case (--force, --E, --crank-diameter, --follower-diameter, "
                        "--tau-max, --delta-max)")
    if ns.allowable_stress is not None and not (ns.allowable_stress > 0 and ns.allowable_stress < float("inf")):
        raise _BadInput(f"--allowable-stress must be a positive number, got {ns.allowable_stress}")
    if ns.load_at is not None and lc is None:
        raise _BadInput("--load-at places the load on the coupler; it needs the load case (--force, --E, "
                        "--crank-diameter, --follower-diameter, --tau-max, --delta-max)")
    pf = read_poses(ns.poses, load_at=ns.load_at if ns.load_at is not None else (0.0, 0.0), units=ns.units)
    if ns.load_at is not None and pf.layout == "points":
        raise _BadInput("--load-at applies to x, y, angle pose files; in a px..ry file (or a design's JSON) the load "
                        "acts at q")
    return pf, lc


def run(ns):
    """Run the design command; returns the exit code."""
    from .posefile import PoseFileError
    try:
        pf, lc = _validate(ns)
    except (_BadInput, PoseFileError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    from . import export, make_design
    try:
        design = make_design(pf.points, lc, grashof=None if ns.grashof == "any" else ns.grashof, mu_min=ns.mu_min, mu_max=ns.mu_max,
                             n_starts=ns.starts, seed=ns.seed, pose_tolerance=ns.pose_tolerance, units=pf.units,
                             displacements=ns.displacements, min_link=ns.min_link)
    except ValueError as exc:           # e.g. poses that are no rigid motions: named by file and row
        print(f"error: {pf.name_rows(str(exc))}", file=sys.stderr)
        return 2
    print(design.summary())
    if design.loads is not None:
        print("\nper pose:\n" + design.loads.table())
    extra = {}
    if ns.size_sections:
        from ..studies.sizing import size_sections
        try:
            sizing = size_sections(design.mechanism, pf.points, lc, configuration="reached",   # as the loads above
                                   allowable_stress=ns.allowable_stress)
        except ValueError as exc:      # e.g. a design that reaches none of the poses
            print(f"\nsection sizing: not possible: {exc}")
        else:
            print("\n" + sizing.summary(design.units.get("length", "")))
            extra["sizing"] = sizing.to_dict(design.units)
    for name, writer in (("json", lambda d, p: export.write_json(d, p, extra)), ("csv", export.write_link_table),
                         ("dxf", export.write_dxf), ("svg", export.write_svg)):
        path = getattr(ns, name)
        if path is not None:
            print(f"wrote {writer(design, path)}")
    if ns.figures is not None:
        ns.figures.mkdir(parents=True, exist_ok=True)
        print(f"wrote {export.write_svg(design, ns.figures / 'design.svg')}")
    return 0 if design.ok else 1
