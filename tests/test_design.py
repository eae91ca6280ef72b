"""The engineer's workflow: ``python -m fourbar design POSES`` on planted pose files.

The planted poses come from a known crank-rocker, so an exact solution exists. The pose error of
the design is checked against an independent position analysis written here (circle
intersection and a dense crank-angle scan), not against the package's own search.
"""
import json
import subprocess
import sys
import time

import numpy as np
import pytest

import fourbar
from fourbar.__main__ import main
from fourbar.design import Design
from fourbar.design.posefile import PoseFileError, read_poses
from oracles import scan_pose_error, torque_by_virtual_work

PIVOTS = dict(a0=(0.0, 0.0), a1=(20.0, 30.0), b0=(120.0, 5.0), b1=(110.0, 80.0))
COUPLER = np.array([(40.0, 60.0), (60.0, 70.0), (50.0, 90.0)])
CRANK_STEPS_DEG = np.arange(0, 300, 50)          # six poses over 250 deg of crank turn
LOAD = ["--E", "200000", "--crank-diameter", "12", "--follower-diameter", "8", "--force", "0", "-500"]
ROOMY = ["--tau-max", "40000", "--delta-max", "0.5"]


def _planted_points():
    fb = fourbar.FourBar(*PIVOTS.values(), coupler_points=COUPLER)
    return np.asarray(fb.assemble(fb.theta0 + np.radians(CRANK_STEPS_DEG)).points)


def _write_points_csv(path, pts):
    rows = ["px,py,qx,qy,rx,ry"] + [",".join(f"{v:.12g}" for v in t.reshape(-1)) for t in pts]
    path.write_text("\n".join(rows) + "\n")
    return path


def _write_xya_csv(path, pts):
    ang = np.degrees(np.arctan2(*(pts[:, 1] - pts[:, 0]).T[::-1]))
    rows = ["x,y,angle"] + [f"{x:.12g},{y:.12g},{a:.12g}" for (x, y), a in zip(pts[:, 1], ang)]
    path.write_text("\n".join(rows) + "\n")
    return path


@pytest.mark.parametrize("layout", ["points", "xya"])
def test_design_reaches_planted_poses(tmp_path, layout, capsys):
    pts = _planted_points()
    src = (_write_points_csv if layout == "points" else _write_xya_csv)(tmp_path / f"{layout}.csv", pts)
    out = {k: tmp_path / f"design.{k}" for k in ("json", "dxf", "svg", "csv")}
    code = main(["design", str(src), "--units", "mm", "--starts", "8", "--mu-min", "20", "--mu-max", "160",
                 *LOAD, *ROOMY, *sum(([f"--{k}", str(p)] for k, p in out.items()), [])])
    text = capsys.readouterr().out
    assert code == 0, text
    assert text.splitlines()[0].startswith("worst pose error:")
    d = json.loads(out["json"].read_text())
    assert set(d["mechanism"]) == {"a0", "a1", "b0", "b1"}
    assert all(isinstance(v, list) and len(v) == 2 for v in d["mechanism"].values())
    prescribed = read_poses(src).points
    size = np.ptp(prescribed.reshape(-1, 2), axis=0).max()
    indep = scan_pose_error(d["mechanism"], prescribed, n=20000)
    # a dense scan of 20000 angles resolves the crank angle to 3e-4 rad: the scan's own error is at
    # most ~ crank * 3e-4 / 2 + coupler arm * 3e-4 / 2, about 0.03 mm here
    assert indep.max() < 0.05, indep
    assert np.max(d["pose_error"]) < 1e-6 * size                  # the package's refined search
    np.testing.assert_allclose(np.asarray(d["pose_error"]), indep, atol=0.05)
    import ezdxf
    doc = ezdxf.readfile(out["dxf"])
    centres = sorted(tuple(np.round(np.array(e.dxf.center)[:2], 6)) for e in doc.modelspace().query("CIRCLE"))
    want = sorted(tuple(np.round(np.asarray(d["mechanism"][k], float), 6)) for k in ("a0", "a1", "b0", "b1"))
    assert centres == want
    assert {e.dxf.layer for e in doc.modelspace()} == {"LINKS", "PIVOTS", "POSES"}
    assert len(doc.modelspace().query("LWPOLYLINE")) == len(pts)
    assert out["svg"].read_text().lstrip().startswith("<?xml")
    links = out["csv"].read_text().splitlines()
    assert links[0].endswith("length [mm]") and len(links) == 5


def test_design_round_trip(tmp_path):
    pts = _planted_points()
    lc = fourbar.LoadCase(force=(0, -500), tau_max=4e4, delta_max=0.5, crank=fourbar.RoundRod(2e5, 12),
                          follower=fourbar.RoundRod(2e5, 8))
    des = fourbar.design.make_design(pts, lc, mu_min=20, mu_max=160, n_starts=8, units="mm")
    blob = json.dumps(des.to_dict())
    back = Design.from_dict(json.loads(blob))
    assert back.to_dict() == json.loads(blob)


def test_infeasible_load_case_exits_1_naming_the_limit(tmp_path, capsys):
    src = _write_points_csv(tmp_path / "p.csv", _planted_points())
    code = main(["design", str(src), "--starts", "8", "--mu-min", "20", "--mu-max", "160", *LOAD,
                 "--tau-max", "10", "--delta-max", "0.5"])
    text = capsys.readouterr().out
    assert code == 1
    assert "torque" in text and "EXCEEDED" in text and "does NOT meet everything" in text


@pytest.mark.parametrize("content, fragment", [
    ("a,b,c\n1,2,3\n4,5,6\n7,8,9\n", "neither the columns"),
    ("x,y\n1,2\n3,4\n5,6\n", "neither the columns"),
    ("x,y,angle\n1,2,3\n4,five,6\n7,8,9\n", "row 3, column 'y': not a number"),
    ("x,y,angle\n1,2,3\n4,,6\n7,8,9\n", "row 3: missing value"),
    ("# units: mm\n# a comment\n\nx,y,angle\n1,2,3\n4,five,6\n7,8,9\n", "row 6, column 'y'"),  # line of the file
    ("x,y,angle\n1,2,3\n", "at least 3"),
    ("", "empty"),
    ("x,y,angle\n0,0,0\n10,2,3,4\n20,5,7\n30,1,2\n", "row 3: 4 values for the 3 columns"),   # a decimal comma
    ("x,y,angle\n0,0,0,\n10,2,3,4\n20,5,7\n30,1,2\n", "row 3: 4 values for the 3 columns"),   # trailing comma ok
    ("x,y,angle\n0,0,0\n1e160,0,10\n2e160,1e160,20\n", "coordinates up to 1e+60 in magnitude"),
])
def test_bad_pose_file_exits_2_naming_file_and_row(tmp_path, capsys, content, fragment):
    src = tmp_path / "bad.csv"
    src.write_text(content)
    t = time.perf_counter()
    code = main(["design", str(src)])
    err = capsys.readouterr().err
    assert code == 2 and time.perf_counter() - t < 1.0
    assert str(src) in err and fragment in err, err


@pytest.mark.parametrize("args, fragment", [
    (["--json", "/nonexistent-dir/out.json"], "/nonexistent-dir/out.json"),
    (["--dxf", "."], "is a folder"),
    (["--force", "0", "-1"], "a load case needs"),
    (["--starts", "0"], "--starts"),
    (["--mu-min", "150", "--mu-max", "140"], "--mu-min"),
    (["--load-at", "300", "0"], "--load-at places the load on the coupler; it needs the load case"),
])
def test_bad_options_exit_2_before_any_work(tmp_path, capsys, args, fragment):
    src = _write_points_csv(tmp_path / "p.csv", _planted_points())
    t = time.perf_counter()
    code = main(["design", str(src), *args])
    err = capsys.readouterr().err
    assert code == 2 and time.perf_counter() - t < 1.0
    assert fragment in err, err


def test_missing_file_and_json_layout(tmp_path):
    with pytest.raises(PoseFileError, match="no such file"):
        read_poses(tmp_path / "nope.csv")
    pts = _planted_points()
    js = tmp_path / "p.json"
    keys = ("px", "py", "qx", "qy", "rx", "ry")
    js.write_text(json.dumps({"units": "mm", "poses": [dict(zip(keys, map(float, t.reshape(-1)))) for t in pts]}))
    pf = read_poses(js)
    np.testing.assert_allclose(pf.points, pts, atol=1e-12)
    assert pf.units == "mm" and pf.layout == "points"
    js.write_text(json.dumps([{"x": 1, "y": 2, "angle": "ten"}] * 3))
    with pytest.raises(PoseFileError, match="pose 1, column 'angle'"):
        read_poses(js)


def test_command_line_process(tmp_path):
    """The real command, as a user types it: bad input exits 2 without a traceback."""
    src = tmp_path / "bad.csv"
    src.write_text("x,y,angle\n1,2,3\n")
    p = subprocess.run([sys.executable, "-m", "fourbar", "design", str(src)], capture_output=True, text=True)
    assert p.returncode == 2 and "Traceback" not in p.stderr and str(src) in p.stderr


def test_size_sections_option_sizes_the_designed_mechanism(tmp_path, capsys):
    """``--size-sections``: the smallest sections for the designed mechanism, printed and in the JSON
    under "sizing", equal to fourbar.size_sections recomputed from the JSON's own mechanism; the
    sized load case passes the limit check; the JSON still reads back as a Design."""
    src = _write_points_csv(tmp_path / "p.csv", _planted_points())
    out = tmp_path / "d.json"
    code = main(["design", str(src), "--units", "mm", "--starts", "8", "--mu-min", "20", "--mu-max", "160", *LOAD,
                 *ROOMY, "--size-sections", "--allowable-stress", "150", "--json", str(out)])
    text = capsys.readouterr().out
    assert code == 0, text
    d = json.loads(out.read_text())
    lc = fourbar.LoadCase(force=(0, -500), tau_max=4e4, delta_max=0.5, crank=fourbar.RoundRod(2e5, 12),
                          follower=fourbar.RoundRod(2e5, 8))
    pts = read_poses(src).points
    mech = np.concatenate([d["mechanism"][k] for k in ("a0", "a1", "b0", "b1")])
    want = fourbar.size_sections(mech, pts, lc, configuration="reached", allowable_stress=150.0)
    assert d["sizing"]["crank_diameter"] == pytest.approx(want.crank_diameter, rel=1e-9)
    assert d["sizing"]["follower_diameter"] == pytest.approx(want.follower_diameter, rel=1e-9)
    assert d["sizing"]["check"]["ok"] and want.check.ok
    assert f"crank diameter {want.crank_diameter:.4g} mm (set by {want.active['crank'].limit}" in text
    assert "section sizing at the reached configurations" in text
    # sized at the per-pose table's configurations: the torque (no diameter changes it) is the table's
    table = np.abs([row["torque"] for row in d["loads"]["poses"]])
    np.testing.assert_allclose(d["sizing"]["check"]["limits"]["torque"]["value"], table, rtol=1e-12)
    Design.from_dict(d)


@pytest.mark.parametrize("args, fragment", [(["--size-sections"], "needs the load case"),
                                            (["--allowable-stress", "100", *LOAD, *ROOMY], "applies with --size-sections"),
                                            (["--allowable-stress", "100"], "applies with --size-sections"),
                                            (["--size-sections", "--allowable-stress", "-1", *LOAD, *ROOMY],
                                             "--allowable-stress must be a positive number")])
def test_size_sections_bad_options_exit_2(tmp_path, capsys, args, fragment):
    src = _write_points_csv(tmp_path / "p.csv", _planted_points())
    assert main(["design", str(src), *args]) == 2
    assert fragment in capsys.readouterr().err


def test_missed_poses_the_summaries_name_the_limits_where_the_mechanism_is():
    """A torque limit the exact mechanism cannot meet: the syntheses hold eq 18 at their synthesis
    configurations (feasible) and miss the poses; at the configurations the mechanism reaches the
    torque differs. The summaries give the utilisation there, checked by virtual work on an
    independent position analysis at the reached crank angles: synthesize ends with eq 18 active
    there (u = 1 within round-off: it holds, a success), the integrated synthesis over the limit
    (no success, and the message says why); the design's verdict names the excess."""
    from fourbar.model.limits import utilisation_number
    pts = _planted_points()
    lc = fourbar.LoadCase(force=(0, -500), tau_max=5e3, delta_max=0.5, crank=fourbar.RoundRod(2e5, 12),
                          follower=fourbar.RoundRod(2e5, 8))
    seen = set()
    for res in (fourbar.synthesize(pts, lc),
                fourbar.integrated_synthesis(pts, lc, grashof=None, mu_min=20, mu_max=160, n_starts=8, progress=False)):
        assert not res.reached
        pe = res.pose_error
        u = np.max(torque_by_virtual_work(res.x, pts[0], pe.theta, lc.force)) / lc.tau_max
        text = res.summary()
        assert res.success == (u <= 1 + 1e-6), text
        assert res.constraints_hold, res.message           # the program's constraints and check hold
        if u > 1 + 1e-6:
            assert f"over its limit: torque utilisation {utilisation_number(u)}" in text, text
            assert "not feasible where the mechanism is: torque utilisation" in res.message
        else:                            # at most 1 to the virtual work's accuracy: held (an active limit)
            assert "every limit holds" in text and "EXCEEDED" not in text, text
        seen.add(u > 1 + 1e-6)
    assert seen == {True, False}
    des = fourbar.design.make_design(pts, lc, mu_min=20, mu_max=160, n_starts=8, units="mm")
    u = np.nanmax(des.loads.utilisation["torque"])
    assert u > 1.0 and not des.ok and des.feasible          # feasible: the synthesis met its constraints
    assert "torque over its limit at the configuration reached at pose" in des.summary()
    assert "did not meet its constraints" not in des.summary()


def test_csv_pose_file_names_its_unit_in_a_comment(tmp_path):
    """``# units: mm, degrees; ...`` (the form of benchmarks/problems) gives the length unit; the
    --units option overrides it; without either it is ""."""
    body = "x,y,angle\n0,0,0\n40,25,-15\n85,30,-35\n120,30,-60\n"
    (tmp_path / "a.csv").write_text("# source: mine\n# units: mm, degrees; x, y of q\n" + body)
    (tmp_path / "b.csv").write_text(body)
    assert read_poses(tmp_path / "a.csv").units == "mm"
    assert read_poses(tmp_path / "a.csv", units="in").units == "in"
    assert read_poses(tmp_path / "b.csv").units == ""


def test_pose_file_errors_name_rows_of_the_file(tmp_path):
    """A repeated pose is named by pose and by row (its line in the file, comments counted);
    JSON true is not a number (float(True) would read 1.0)."""
    src = tmp_path / "dup.csv"
    src.write_text("# units: mm\n# c\nx,y,angle\n0,0,0\n40,25,-15\n85,30,-35\n40,25,-15\n")
    with pytest.raises(PoseFileError, match=r"poses 2 and 4 \(rows 5 and 7\) are the same pose"):
        read_poses(src)
    js = tmp_path / "b.json"
    js.write_text(json.dumps([{"x": 0, "y": 0, "angle": 0}, {"x": 1, "y": True, "angle": 10},
                              {"x": 2, "y": 1, "angle": 20}]))
    with pytest.raises(PoseFileError, match=r"pose 2, column 'y': not a number: True"):
        read_poses(js)


def test_load_at_must_be_finite(tmp_path, capsys):
    src = _write_xya_csv(tmp_path / "p.csv", _planted_points())
    assert main(["design", str(src), "--load-at", "nan", "0", *LOAD, *ROOMY]) == 2
    assert "--load-at" in capsys.readouterr().err


def test_the_first_line_gives_each_worst_error_with_its_own_pose():
    """The worst pose error and the worst rotation error are named with their own poses."""
    pts = _planted_points()
    des = fourbar.design.make_design(pts, None, mu_min=20, mu_max=160, n_starts=4, units="mm")
    line = des.summary().splitlines()[0]
    d, r = np.asarray(des.pose_error), np.abs(np.asarray(des.rotation_error_deg))
    assert f"(pose {int(np.nanargmax(d)) + 1}); worst rotation error {np.nanmax(r):.4g} deg " \
           f"(pose {int(np.nanargmax(r)) + 1})" in line, line


def test_euler_buckling_without_a_yield_strength_says_when_it_holds():
    """Without a yield strength the buckling limit is Euler's (eq 19): the summary gives the
    critical stress P_cr / A and the yield strength it needs (twice that, Johnson's limit)."""
    pts = _planted_points()
    lc = fourbar.LoadCase(force=(0, -500), tau_max=1e9, delta_max=1e3, crank=fourbar.RoundRod(2e5, 12),
                          follower=fourbar.RoundRod(2e5, 8))
    des = fourbar.design.make_design(pts, lc, mu_min=20, mu_max=160, n_starts=4, units="mm")
    stress = np.nanmax(des.loads.buckling_load) / (np.pi * 8.0 ** 2 / 4)
    text = des.summary()
    assert f"critical stress P_cr/A up to {stress:.4g} MPa" in text and f"exceeds {2 * stress:.4g} MPa" in text
    assert "; synthesis (lengths in mm): " in text           # the synthesis's own numbers are in the poses' unit
    lcy = lc.replace(yield_strength=250.0)
    assert "Euler's load" not in fourbar.design.make_design(pts, lcy, mu_min=20, mu_max=160, n_starts=4,
                                                            units="mm").summary()


def test_poses_that_are_no_rigid_motions_are_named_by_file_and_row(tmp_path, capsys):
    src = tmp_path / "nr.csv"
    src.write_text("px,py,qx,qy,rx,ry\n# a comment\n0,0,1,0,0,1\n1,1,3,1,1,3\n2,0,3,0,2,1\n4,1,5,1,4,2\n")
    assert main(["design", str(src), "--starts", "2"]) == 2
    err = capsys.readouterr().err
    assert str(src) in err and "pose(s) [2] (row 4) are not rigid motions" in err, err


def test_a_designs_json_reads_back_as_its_pose_file(tmp_path, capsys):
    """The JSON a design writes is a pose file too: its prescribed poses and its length unit, so the
    design runs again from its own record and finds the same mechanism."""
    src = _write_xya_csv(tmp_path / "p.csv", _planted_points())
    first, again = tmp_path / "d.json", tmp_path / "again.json"
    args = ["--units", "mm", "--starts", "4", "--mu-min", "20", "--mu-max", "160"]
    assert main(["design", str(src), *args, "--json", str(first)]) == 0
    pf = read_poses(first)
    np.testing.assert_array_equal(pf.points, read_poses(src).points)
    assert pf.units == "mm"
    assert main(["design", str(first), "--starts", "4", "--mu-min", "20", "--mu-max", "160", "--json", str(again)]) == 0
    a, b = json.loads(first.read_text()), json.loads(again.read_text())
    assert a["mechanism"] == b["mechanism"] and b["units"]["length"] == "mm"
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**a, "points": [[1, 2]]}))
    with pytest.raises(PoseFileError, match="a design's 'points'"):
        read_poses(bad)
    capsys.readouterr()
