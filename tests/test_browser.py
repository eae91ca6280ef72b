"""Real-browser tests: JupyterLab + headless Debian chromium driven by Playwright.

* ``test_browser_harness_slider`` builds a tiny notebook on the fly (``%matplotlib inline``,
  an ``IntSlider`` under ``interact`` that prints its value) and proves the whole harness
  works end to end: server, page, Run All, keyboard on the slider, output change.
* ``test_browser_tolerance_notebook`` does the same for ``notebooks/07_tolerance.ipynb``
  (its first ``.widget-slider`` must change a widget output, text or plot).  It is skipped
  only while that notebook does not exist AND we are not under CI; with ``CI=true`` a
  missing notebook (or a missing chromium) is a failure.

Each test serves a temporary COPY of its notebook (Lab autosaves) and writes a screenshot
under ``$FOURBAR_SCREENSHOT_DIR`` or a pytest temporary directory; the path is printed.
The machinery lives in ``tests/browser_support.py``.
"""

from __future__ import annotations

import contextlib
import re
import time
from pathlib import Path

import nbformat
import pytest

try:  # tests/ is not a package (rootdir-relative "prepend" import mode)...
    import browser_support as bs
except ImportError:  # ...but keep working if someone makes it one.
    from . import browser_support as bs

TOLERANCE_NOTEBOOK = bs.REPO_ROOT / "notebooks" / "07_tolerance.ipynb"


def _require_chromium() -> None:
    # Never a skip: without chromium the browser tests cannot prove anything.
    if not bs.CHROMIUM.exists():
        pytest.fail(
            f"{bs.CHROMIUM} is missing; install it with "
            "`apt-get update && apt-get install -y --no-install-recommends chromium` "
            "(.ci/run does this)",
            pytrace=False,
        )


@pytest.fixture
def jupyterlab(tmp_path):
    """Factory: ``server, copy = jupyterlab(notebook_path)``.

    Copies the notebook into a fresh served directory under ``tmp_path``, starts a
    JupyterLab on 127.0.0.1 (free port, empty token, temporary Jupyter dirs) and, at
    teardown, stops it by its PID -- also when the test failed.
    """
    with contextlib.ExitStack() as stack:

        def start(notebook: Path):
            served = tmp_path / "served"
            copy = bs.copy_notebook(notebook, served)
            server = stack.enter_context(bs.running_jupyterlab(served))
            return server, copy

        yield start


@pytest.fixture
def screenshot_path(request, tmp_path_factory) -> Path:
    """Where this test's screenshot goes (never inside the repository)."""
    shots = bs.screenshot_dir(tmp_path_factory.mktemp("screenshots"))
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", request.node.name)
    # The harness prints the path once the screenshot is actually written.
    return shots / f"{name}-{time.strftime('%Y%m%d-%H%M%S')}.png"


def _harness_notebook(path: Path) -> Path:
    """A minimal notebook with one interactive slider whose printed output tracks it."""
    nb = nbformat.v4.new_notebook(
        metadata={
            "kernelspec": {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"},
            "language_info": {"name": "python"},
        }
    )
    nb.cells = [
        nbformat.v4.new_markdown_cell("# Browser harness self-test"),
        nbformat.v4.new_code_cell(
            "%matplotlib inline\nimport ipywidgets as widgets\nfrom ipywidgets import interact"
        ),
        nbformat.v4.new_code_cell(
            "def show(n):\n"
            "    print(f'harness value={n} squared={n * n}')\n"
            "\n"
            "_ = interact(show, n=widgets.IntSlider(value=3, min=0, max=10, step=1, description='n'))"
        ),
    ]
    nbformat.validate(nb)
    nbformat.write(nb, path)
    return path


def test_browser_harness_slider(jupyterlab, screenshot_path, tmp_path, record_property):
    _require_chromium()
    t0 = time.monotonic()
    source = _harness_notebook(tmp_path / "harness_slider.ipynb")
    server, copy = jupyterlab(source)
    run = bs.drive_first_slider(server, copy, screenshot_path, presses=3)
    elapsed = time.monotonic() - t0
    record_property("screenshot", str(screenshot_path))
    record_property("seconds", round(elapsed, 1))
    print(f"[browser] harness test took {elapsed:.1f} s; steps: {run.timings}")

    assert "harness value=3 squared=9" in run.before, run.before
    assert "harness value=" in run.after and "harness value=3 " not in run.after, run.after
    # noUiSlider reports the handle position as aria-valuenow (e.g. "3.0").
    assert float(run.slider_before) == 3
    assert float(run.slider_after) > 3
    assert screenshot_path.is_file() and screenshot_path.stat().st_size > 0


def test_browser_tolerance_notebook(jupyterlab, screenshot_path, record_property):
    if not TOLERANCE_NOTEBOOK.exists():
        if bs.ci_enabled():
            pytest.fail(f"{TOLERANCE_NOTEBOOK} is missing (CI is set, so this must run)", pytrace=False)
        pytest.skip(f"{TOLERANCE_NOTEBOOK.relative_to(bs.REPO_ROOT)} not written yet (not under CI)")
    _require_chromium()
    t0 = time.monotonic()
    server, copy = jupyterlab(TOLERANCE_NOTEBOOK)
    run = bs.drive_first_slider(server, copy, screenshot_path, presses=3)
    elapsed = time.monotonic() - t0
    record_property("screenshot", str(screenshot_path))
    record_property("seconds", round(elapsed, 1))
    print(f"[browser] tolerance notebook test took {elapsed:.1f} s; steps: {run.timings}")

    assert run.before != run.after
    assert screenshot_path.is_file() and screenshot_path.stat().st_size > 0
