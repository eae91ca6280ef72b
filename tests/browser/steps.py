"""Step functions that drive a notebook in JupyterLab through a Playwright page.

Every wait is on an explicit condition, never on a quiet period (docs/notebooks.md: a loaded machine
delays kernel replies by seconds): the kernel-idle indicator
``.jp-Notebook-ExecutionIndicator[data-status='idle']`` together with the kernel's
``execution_state`` from the REST API, no cell prompt showing ``[*]``, the saved notebook's
execution counts, the slider's readout moving, and the expected output being present.
"""
from __future__ import annotations

import contextlib
import re
import secrets
import time
import urllib.error
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from .server import LabServer
from .util import log, short

#: Default timeouts (s): one step (page load, kernel idle, output), and all cells of a notebook
#: (nbval allows 300 s per cell; the notebooks here take well under a minute on 2 cores).
STEP_TIMEOUT, RUN_TIMEOUT = 120.0, 300.0

KERNEL_IDLE = ".jp-Notebook-ExecutionIndicator[data-status='idle']"
SLIDER_HANDLE = ".widget-slider .noUi-handle"

#: The "watched output": widget Output areas (``interact`` prints and plots go there) and HTML
#: widgets. The slider's own readout is deliberately NOT part of it, otherwise a test would pass
#: just because the number next to the slider moved.
DEFAULT_WATCH_SELECTOR = ".widget-output, .widget-html-content"

# The watched output as one string: the text of every matching element plus the src of every
# img inside it (inline matplotlib figures are <img src="data:image/png...">).
_SNAPSHOT_JS = """
(sel) => Array.from(document.querySelectorAll(sel)).map(
    (el) => el.innerText + ' | ' + Array.from(el.querySelectorAll('img')).map((i) => i.src).join(' ')
).join('\\n')
"""

# The readout of the slider a handle belongs to (the number shown next to it, in its
# readout_format). aria-valuenow is rounded to one decimal by noUiSlider (and is log10 of the
# value for a FloatLogSlider), so small moves are seen only in the readout.
_READOUT_JS = """
(handle) => {
    const box = handle.closest('.widget-slider');
    const readout = box && box.querySelector('.widget-readout');
    return readout ? readout.textContent.trim() : null;
}
"""

_PROMPTS_JS = """
() => Array.from(document.querySelectorAll('.jp-Notebook .jp-CodeCell .jp-InputPrompt'))
        .map((p) => p.textContent.trim())
"""


@dataclass
class NotebookPage:
    """A notebook open in a page: what every step needs, and how a step fails."""

    page: Any
    server: LabServer
    name: str
    screenshot_path: Path
    errors: list[str] = field(default_factory=list)
    step_timeout: float = STEP_TIMEOUT
    run_timeout: float = RUN_TIMEOUT

    def fail(self, msg: str) -> AssertionError:
        """An AssertionError with the screenshot (taken now), page errors and the server log."""
        screenshot(self)
        extra = "\n".join(self.errors[-10:])
        return AssertionError(f"{msg}\nscreenshot: {self.screenshot_path}\n"
                              + (f"page errors:\n{extra}\n" if extra else "")
                              + f"server log tail:\n{self.server.log_tail(2000)}")

    def poll(self, condition: Callable[[], Any], what: str, timeout: float | None = None,
             detail: Callable[[], str] | None = None, required: bool = True):
        """Poll ``condition()`` every 250 ms until it is truthy and return its value. After
        ``timeout`` (default: the step timeout): raise :meth:`fail`, or return None if not
        ``required``."""
        timeout = self.step_timeout if timeout is None else timeout
        deadline = time.monotonic() + timeout
        while True:
            value = condition()
            if value:
                return value
            if time.monotonic() > deadline:
                if not required:
                    return None
                raise self.fail(f"{what}: not reached within {timeout:.0f} s" + (f"; {detail()}" if detail else ""))
            self.page.wait_for_timeout(250)


def open_notebook(page, server: LabServer, name: str, screenshot_path: Path, errors: list[str]) -> NotebookPage:
    """Open notebook ``name`` (served by ``server``) in a fresh Lab workspace of ``page``; wait
    for its cells to be in the DOM."""
    nbp = NotebookPage(page, server, name, screenshot_path, errors)
    workspace = f"test-{secrets.token_hex(4)}"   # a fresh workspace: no tabs restored from a previous test
    url = server.notebook_url(name).replace("/lab/tree/", f"/lab/workspaces/{workspace}/tree/", 1)
    page.goto(url, wait_until="domcontentloaded")
    try:
        page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=nbp.step_timeout * 1000)
    except Exception:
        raise nbp.fail(f"notebook {name} did not open") from None
    return nbp


def kernel_idle(nbp: NotebookPage) -> bool:
    """The toolbar indicator says idle AND the server says the notebook's kernel is idle (the
    indicator alone also reads idle while there is no kernel at all)."""
    return nbp.page.locator(KERNEL_IDLE).count() > 0 and nbp.server.kernel_state(nbp.name) == "idle"


def wait_kernel_idle(nbp: NotebookPage) -> None:
    """Wait until the notebook's kernel is idle, accepting Lab's kernel selection dialog if asked."""
    def ready():
        dialog = nbp.page.locator(".jp-Dialog")
        if dialog.count() and "kernel" in dialog.first.inner_text().lower():
            log("accepting the kernel selection dialog")
            dialog.locator(".jp-Dialog-button.jp-mod-accept").first.click()
        return kernel_idle(nbp)
    nbp.poll(ready, "kernel idle")


def prompts(nbp: NotebookPage) -> list[str]:
    """Prompt texts of all code cells, e.g. ``["[1]:", "[*]:", "[ ]:"]``."""
    return nbp.page.evaluate(_PROMPTS_JS)


def run_all_cells(nbp: NotebookPage) -> int:
    """Menu Run > Run All Cells, retried until some prompt shows ``[*]`` or a number (the first
    click on a cold server can be swallowed). Returns the number of attempts."""
    from playwright.sync_api import Error as PlaywrightError

    started = re.compile(r"^\[(\*|\d+)\]")
    deadline = time.monotonic() + nbp.step_timeout
    for attempt in range(1, 1000):
        with contextlib.suppress(PlaywrightError):
            nbp.page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).first.click(timeout=10_000)
            nbp.page.locator(".lm-Menu-itemLabel", has_text=re.compile(r"^Run All Cells$")).first.click(timeout=10_000)
        if nbp.poll(lambda: any(started.match(p) for p in prompts(nbp)), "run started", 5.0, required=False):
            return attempt
        if time.monotonic() > deadline:
            raise nbp.fail(f"Run All Cells never started ({attempt} attempts)")
        log(f"Run All Cells attempt {attempt} did not start; retrying")
        nbp.page.keyboard.press("Escape")  # close a menu left open, if any
    raise nbp.fail("Run All Cells never started")


def wait_cells_done(nbp: NotebookPage) -> list[str]:
    """After :func:`run_all_cells`: wait until no prompt shows ``[*]`` and the kernel is idle.
    Lab marks every queued cell ``[*]`` at once and clears the rest of the queue when a cell
    raises, so this is reached both at the end and after an error (see
    :func:`assert_no_cell_errors`). Returns the prompts."""
    def done():
        p = prompts(nbp)
        return (p or ["(no code cells)"]) if not any(x.startswith("[*]") for x in p) and kernel_idle(nbp) else None
    return nbp.poll(done, "all cells executed", nbp.run_timeout, detail=lambda: f"prompts {prompts(nbp)}")


def assert_no_cell_errors(nbp: NotebookPage) -> list[int]:
    """Save the notebook (Ctrl+S; the served copy) and read it back through the REST API: no
    cell may have raised, every code cell must have run. The DOM renders errors and stderr alike,
    hence the saved file. Returns the execution counts."""
    path = f"/api/contents/{nbp.name}"
    before = nbp.server.rest(f"{path}?content=0")["last_modified"]
    last_press = [0.0]

    def saved():
        if time.monotonic() - last_press[0] > 10:   # (re)press: a save already in flight may predate the run
            nbp.page.locator(".jp-Notebook").first.click(position={"x": 5, "y": 5})
            nbp.page.keyboard.press("Control+s")
            last_press[0] = time.monotonic()
        try:
            model = nbp.server.rest(f"{path}?content=1", timeout=30)
        except urllib.error.HTTPError as exc:      # read while a save was writing the file: jupyter_server
            if exc.code not in (400, 500):         # then restores its atomic-write copy (a 500 seen once in
                raise                              # CI, the notebook left as .invalid): poll again
            return None
        if model["last_modified"] == before:
            return None
        code = [c for c in model["content"]["cells"] if c["cell_type"] == "code"]
        errors = [f"cell {i}: {o.get('ename')}: {o.get('evalue')}" for i, c in enumerate(code)
                  for o in c.get("outputs", []) if o.get("output_type") == "error"]
        counts = [c.get("execution_count") for c in code]
        return (errors, counts) if errors or all(counts) else None

    errors, counts = nbp.poll(saved, "notebook saved after the run with every code cell executed",
                              detail=lambda: f"prompts {prompts(nbp)}")
    if errors:
        raise nbp.fail("cells raised errors:\n" + "\n".join(errors))
    return counts


def find_slider(nbp: NotebookPage, index: int = 0):
    """The handle of slider number ``index`` (0: the first in the notebook), once visible."""
    handle = nbp.page.locator(SLIDER_HANDLE).nth(index)
    try:
        handle.wait_for(state="visible", timeout=nbp.step_timeout * 1000)
    except Exception:
        raise nbp.fail(f"no visible slider handle {SLIDER_HANDLE!r} number {index}") from None
    return handle


def slider_state(handle) -> tuple[str | None, str | None]:
    """``(aria-valuenow, readout text)`` of the slider of ``handle``."""
    return handle.get_attribute("aria-valuenow"), handle.evaluate(_READOUT_JS)


def press_key(nbp: NotebookPage, handle, key: str = "ArrowRight", presses: int = 1) -> None:
    """Focus ``handle`` and press ``key`` ``presses`` times, each time waiting until the slider
    (its position or readout) has moved."""
    handle.scroll_into_view_if_needed()
    handle.focus()
    for i in range(presses):
        before = slider_state(handle)
        handle.press(key)
        nbp.poll(lambda: slider_state(handle) != before, f"slider moved by {key} number {i + 1}",
                 detail=lambda: f"slider state {before}")


def snapshot(nbp: NotebookPage, selector: str = DEFAULT_WATCH_SELECTOR) -> str:
    """The watched output (text and img src of every element matching ``selector``)."""
    return nbp.page.evaluate(_SNAPSHOT_JS, selector)


def wait_for_output(nbp: NotebookPage, shows: Callable[[str], bool], selector: str = DEFAULT_WATCH_SELECTOR,
                    differs_from: str | None = None) -> str:
    """Wait until the watched output satisfies ``shows`` (and differs from ``differs_from``) and
    the kernel is idle (every update the kernel sent has arrived); return the output."""
    def ready():
        snap = snapshot(nbp, selector)
        return snap if snap != differs_from and shows(snap) and kernel_idle(nbp) else None
    return nbp.poll(ready, "expected output" + (" (changed)" if differs_from is not None else ""),
                    detail=lambda: f"output: {short(snapshot(nbp, selector))}")


def screenshot(nbp: NotebookPage) -> Path | None:
    """Write the full-page screenshot to ``nbp.screenshot_path``; None if the page is gone."""
    try:
        nbp.page.screenshot(path=str(nbp.screenshot_path), full_page=True)
    except Exception as exc:  # noqa: BLE001 - a failing screenshot must not hide the real failure
        log(f"screenshot failed: {exc!r}")
        return None
    log(f"screenshot written to {nbp.screenshot_path}")
    return nbp.screenshot_path


# Per cell of the notebook (DOM order = the notebook's order): its kind, the MathJax 3 output
# elements (<mjx-container>) in its rendered Markdown and in its outputs, and the raw "$...$"
# formulas left in the text of either (text outside code, pre and mjx-container elements).
_MATH_JS = r"""
() => {
    const raw = (el) => {
        if (!el) return [];
        const copy = el.cloneNode(true);
        copy.querySelectorAll('mjx-container, code, pre, script, style').forEach((x) => x.remove());
        return copy.textContent.match(/\$\$[^$]+\$\$|\$[^$\s][^$]*\$/g) || [];
    };
    return Array.from(document.querySelectorAll('.jp-Notebook .jp-Cell')).map((cell) => {
        const md = cell.classList.contains('jp-MarkdownCell') ? cell.querySelector('.jp-RenderedMarkdown') : null;
        const latex = Array.from(cell.querySelectorAll('.jp-OutputArea .jp-RenderedLatex'));
        return {
            kind: cell.classList.contains('jp-MarkdownCell') ? 'markdown'
                  : cell.classList.contains('jp-CodeCell') ? 'code' : 'raw',
            rendered: md !== null,
            markdown_mjx: md ? md.querySelectorAll('mjx-container').length : 0,
            markdown_raw: raw(md),
            output_latex: latex.length,
            output_mjx: latex.reduce((n, el) => n + el.querySelectorAll('mjx-container').length, 0),
            output_raw: latex.flatMap(raw),
        };
    });
}
"""


def math_report(nbp: NotebookPage) -> list[dict]:
    """Per cell: ``kind``, ``rendered`` (Markdown shown rendered), ``markdown_mjx`` / ``output_mjx``
    (MathJax elements in the rendered Markdown / in the LaTeX outputs), ``markdown_raw`` /
    ``output_raw`` (raw ``$...$`` formulas still in their text), ``output_latex`` (LaTeX outputs)."""
    return nbp.page.evaluate(_MATH_JS)


def wait_math_typeset(nbp: NotebookPage, math_cells: list[int], outputs: bool = False) -> list[dict]:
    """Wait until every cell of ``math_cells`` (indices of Markdown cells whose source has math)
    is rendered with MathJax elements in it, and no rendered Markdown cell (nor, with ``outputs``,
    LaTeX output) still shows a raw ``$...$``; return :func:`math_report`. MathJax typesets
    asynchronously after the render, hence the polling."""
    def problems(report):
        bad = [f"cell {i}: not rendered" for i in math_cells if not report[i]["rendered"]]
        bad += [f"cell {i}: no mjx-container" for i in math_cells if report[i]["rendered"]
                and not report[i]["markdown_mjx"]]
        bad += [f"cell {i}: raw {c['markdown_raw'][:3]}" for i, c in enumerate(report) if c["markdown_raw"]]
        if outputs:
            bad += [f"cell {i}: LaTeX output without mjx-container" for i, c in enumerate(report)
                    if c["output_latex"] and not c["output_mjx"]]
            bad += [f"cell {i}: raw output {c['output_raw'][:3]}" for i, c in enumerate(report) if c["output_raw"]]
        return bad

    def ready():
        report = math_report(nbp)
        return report if len(report) > max(math_cells, default=-1) and not problems(report) else None
    return nbp.poll(ready, "math typeset by MathJax" + (" (Markdown and outputs)" if outputs else ""),
                    detail=lambda: "; ".join(problems(math_report(nbp)))[:2000])


def scroll_to_cell(nbp: NotebookPage, index: int) -> None:
    """Scroll cell ``index`` into view (for the screenshot: Lab scrolls inside its own panel)."""
    nbp.page.locator(".jp-Notebook .jp-Cell").nth(index).scroll_into_view_if_needed()
