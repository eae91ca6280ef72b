"""The reproduce command: runs on the paper's example, prints paper beside package, writes JSON
and figures; its findings are computed, not copied."""
import json
import subprocess
import sys
import time

import numpy as np
import pytest

from fourbar.examples import PRINTED, ccw_to_paper_angle, paper_angle_to_ccw


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("reproduce")
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "fourbar", "reproduce", "--json", str(d / "out.json"),
                           "--figures", str(d / "figs")], capture_output=True, text=True, timeout=600)
    elapsed = time.perf_counter() - t
    print(f"python -m fourbar reproduce took {elapsed:.1f} s")
    assert proc.returncode == 0, proc.stderr
    return proc.stdout, json.loads((d / "out.json").read_text()), d


def test_text_report_shows_paper_beside_package(run):
    text, _, _ = run
    for section in ("Reading decisions", "The selected mechanism", "Table 2", "Table 3", "Crank angles",
                    "Synthesis", "Selection", "Integrated synthesis"):
        assert section in text
    for printed in ("2.0357", "6.8927", "3.8685", "6.1676", "1464.0", "133.5271", "878", "0.0057", "556"):
        assert printed in text, printed
    assert text.count("reason:") > 30


def test_json_has_integrated_mechanism_and_objectives(run):
    _, rep, _ = run
    integrated = [v for k, v in rep.items() if "integrated" in k and isinstance(v, dict) and "a0" in v]
    assert integrated, "a top-level key containing 'integrated' holds the mechanism"
    m = integrated[0]
    assert all(len(m[k]) == 2 and np.all(np.isfinite(m[k])) for k in ("a0", "a1", "b0", "b1"))
    assert m["all_conditions_met"] is True
    obj = rep["objective_26"]
    assert obj["paper_mechanism"] > 100 * obj["sweep_best"]
    assert len(obj["sweep"]["objective_26"]) == 81 and all(obj["sweep"]["success"])
    assert rep["mechanisms"]["integrated"]["objective_26"] == pytest.approx(m["objective_26"])


def test_reading_findings(run):
    _, rep, _ = run
    rows = {r["quantity"]: r for r in rep["reading"] + rep["mechanism"]}
    assert abs(rows["coupler length with b1y = 2.947"]["difference"]) < 1e-4
    assert abs(rows["coupler length with printed b1 = (0.659, 2.847)"]["difference"]) > 0.02
    assert abs(rows["first crank angle: 180 - (CCW angle of a0->a1) with that a0 (deg)"]["difference"]) < 1e-3
    assert rows["transmission angle range over a full rotation (deg)"]["package"][0] < 40.0
    assert rows["follower critical load P_cr (lbf)"]["package"] == pytest.approx(1160.3, abs=0.1)
    scale = {r["quantity"]: r["package"] for r in rep["reading"] if "pose scale" in r["quantity"]}
    assert scale["pose scale 12: max distance, rigid mechanism at the printed angles vs Table 3 (in)"] < \
        0.1 * scale["pose scale 1: max distance, rigid mechanism at the printed angles vs Table 3 (in)"]


def test_figures_written(run):
    _, _, d = run
    names = sorted(p.name for p in (d / "figs").glob("*.png"))
    assert "fig6_mechanism_paper.png" in names and "fig7_transmission_paper.png" in names
    assert "fig5_loci.png" in names and "fig6_mechanism_integrated.png" in names
    assert all((d / "figs" / n).stat().st_size > 5000 for n in names)


def test_angle_convention_round_trip():
    a = np.array(PRINTED["crank_angles"])
    np.testing.assert_allclose(ccw_to_paper_angle(paper_angle_to_ccw(a)), a, atol=1e-12)


def test_bad_pose_scale_is_a_clear_error():
    proc = subprocess.run([sys.executable, "-m", "fourbar", "reproduce", "--pose-scale", "-1", "--no-synthesis"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "pose_scale must be a positive number" in proc.stderr
