"""Real-browser test harness: JupyterLab + Playwright (sync API) + Debian chromium.

Used by ``tests/test_browser.py``. What works on these machines is written up in
``JUPYTER.md`` (shared design notes); this module follows it:

* ``running_jupyterlab(serve_dir)`` starts ``jupyter lab`` as a subprocess on 127.0.0.1 on a
  free port, with an empty token, ``--allow-root`` and throw-away
  ``JUPYTER_CONFIG_DIR`` / ``JUPYTER_DATA_DIR`` / ``JUPYTER_RUNTIME_DIR`` (plus IPython and
  JupyterLab settings/workspaces dirs), news and update checks off, polls ``/api/status``,
  and on exit shuts down its kernels through the REST API and ends the server *by its PID*
  (``terminate()``, then ``kill()`` after a timeout).  Nothing is ever killed by name.
* ``copy_notebook(src, dest_dir)`` puts a COPY of the notebook under test in the served dir
  (JupyterLab autosaves, so the repository's file must never be the one that is opened).
* ``drive_first_slider(...)`` opens the notebook in headless chromium, waits for the kernel,
  runs all cells (menu Run > Run All Cells, retried: the first click on a cold server can be
  swallowed), checks that no cell raised, focuses the first ``.widget-slider .noUi-handle``,
  presses ArrowRight a few times, waits until the watched output (text and ``img`` src of
  the widget output areas) changes and then until it has settled (no change for 1.5 s).
  A screenshot is always written (success or failure) to a printed path under
  ``$FOURBAR_SCREENSHOT_DIR`` or a temporary directory, never inside the repository.

Timeouts are generous (about 120 s per step) so the tests stay reliable on 2 cores.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

import nbformat

REPO_ROOT = Path(__file__).resolve().parent.parent

#: Debian's chromium (``apt-get install chromium``); Playwright cannot download its own here.
CHROMIUM = Path("/usr/bin/chromium")

#: Flags from JUPYTER.md: no GPU, no /dev/shm reliance, and no network chatter.
CHROMIUM_ARGS = [
    "--disable-gpu",
    "--disable-dev-shm-usage",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]

#: Default per-step timeout in seconds (server start, page load, kernel idle, output change).
STEP_TIMEOUT = 120.0

#: What "the output" means by default: the widget Output areas (``interact`` prints and
#: plots go there) and HTML widgets.  The slider's own readout is deliberately NOT part of
#: it, otherwise the test would pass just because the number next to the slider moved.
DEFAULT_WATCH_SELECTOR = ".widget-output, .widget-html-content"

#: Lab settings written into the temporary user-settings dir:
#: no news / update checks and no toasts over the page; attach every cell to the DOM
#: (windowing would detach off-screen cells and hide their prompts from the harness).
LAB_USER_SETTINGS = {
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
        "doNotDisturbMode": True,
    },
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {
        "windowingMode": "none",
    },
}


def ci_enabled() -> bool:
    """True when running under CI (``CI=true``, as ``.ci/run`` is invoked)."""
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def log(msg: str) -> None:
    """Progress message (visible with ``pytest -s`` or in the captured output on failure)."""
    print(f"[browser] {msg}", flush=True)


# --------------------------------------------------------------------------------------
# JupyterLab server
# --------------------------------------------------------------------------------------


@dataclass
class LabServer:
    """A running JupyterLab started by :func:`running_jupyterlab`."""

    proc: subprocess.Popen
    port: int
    root_dir: Path
    log_path: Path

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def notebook_url(self, name: str) -> str:
        return f"{self.base_url}/lab/tree/{name}"

    def log_tail(self, n_chars: int = 4000) -> str:
        try:
            return self.log_path.read_text(errors="replace")[-n_chars:]
        except OSError:
            return "<no server log>"


def free_port() -> int:
    """A TCP port on 127.0.0.1 that is free right now (the OS picks it)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _http_json(url: str, method: str = "GET", timeout: float = 10.0):
    req = urllib.request.Request(url, method=method)
    with urllib.request.urlopen(req, timeout=timeout) as resp:  # noqa: S310 (loopback only)
        body = resp.read()
    return json.loads(body) if body else None


def _write_lab_settings(settings_dir: Path) -> None:
    for rel, content in LAB_USER_SETTINGS.items():
        path = settings_dir / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(content, indent=2))


def _start_server(serve_dir: Path, state_dir: Path, port: int) -> LabServer:
    """Launch ``jupyter lab`` (the current interpreter's, i.e. the venv's) in the background."""
    dirs = {name: state_dir / name for name in ("config", "data", "runtime", "ipython")}
    for d in dirs.values():
        d.mkdir(parents=True, exist_ok=True)
    user_settings = dirs["config"] / "lab" / "user-settings"
    workspaces = dirs["config"] / "lab" / "workspaces"
    _write_lab_settings(user_settings)
    workspaces.mkdir(parents=True, exist_ok=True)

    env = dict(os.environ)
    env.update(
        JUPYTER_CONFIG_DIR=str(dirs["config"]),
        JUPYTER_DATA_DIR=str(dirs["data"]),
        JUPYTER_RUNTIME_DIR=str(dirs["runtime"]),
        IPYTHONDIR=str(dirs["ipython"]),
        PYDEVD_DISABLE_FILE_VALIDATION="1",
    )
    # Anything from the outer environment that could point Jupyter at other state, or make
    # the kernel's matplotlib non-inline (JUPYTER.md: never MPLBACKEND for notebook runs).
    for var in (
        "JUPYTER_PATH",
        "JUPYTER_CONFIG_PATH",
        "JUPYTERLAB_SETTINGS_DIR",
        "JUPYTERLAB_WORKSPACES_DIR",
        "JUPYTER_TOKEN",
        "MPLBACKEND",
    ):
        env.pop(var, None)

    cmd = [
        sys.executable, "-m", "jupyterlab",
        "--no-browser",
        "--allow-root",
        "--ServerApp.ip=127.0.0.1",
        f"--port={port}",
        "--ServerApp.port_retries=0",
        "--IdentityProvider.token=",
        f"--ServerApp.root_dir={serve_dir}",
        "--ServerApp.terminals_enabled=False",
        "--LabApp.news_url=None",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        f"--LabApp.user_settings_dir={user_settings}",
        f"--LabApp.workspaces_dir={workspaces}",
    ]
    log_path = state_dir / f"jupyterlab-{port}.log"
    log(f"starting JupyterLab on 127.0.0.1:{port}, serving {serve_dir} (log: {log_path})")
    with open(log_path, "wb") as log_file:
        proc = subprocess.Popen(
            cmd,
            cwd=serve_dir,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=log_file,
            stderr=subprocess.STDOUT,
        )
    return LabServer(proc=proc, port=port, root_dir=serve_dir, log_path=log_path)


def _wait_for_status(server: LabServer, timeout: float) -> None:
    """Poll ``/api/status`` until the server answers (or dies, or the timeout passes)."""
    deadline = time.monotonic() + timeout
    url = f"{server.base_url}/api/status"
    while time.monotonic() < deadline:
        if server.proc.poll() is not None:
            raise RuntimeError(
                f"JupyterLab exited early with code {server.proc.returncode}:\n{server.log_tail()}"
            )
        try:
            _http_json(url, timeout=5)
            return
        except (urllib.error.URLError, ConnectionError, OSError, ValueError):
            time.sleep(0.5)
    raise TimeoutError(f"JupyterLab did not answer {url} within {timeout:.0f} s:\n{server.log_tail()}")


def stop_server(server: LabServer, timeout: float = 30.0) -> None:
    """Shut down the server's kernels (by id, via REST), then end the server by its PID."""
    proc = server.proc
    if proc.poll() is None:
        try:
            for kernel in _http_json(f"{server.base_url}/api/kernels", timeout=5) or []:
                with contextlib.suppress(Exception):
                    _http_json(f"{server.base_url}/api/kernels/{kernel['id']}", "DELETE", timeout=15)
        except Exception as exc:  # the server will still clean up its kernels on SIGTERM
            log(f"could not list/shut down kernels via REST: {exc!r}")
    if proc.poll() is None:
        log(f"terminating JupyterLab (pid {proc.pid})")
        proc.terminate()
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            log(f"JupyterLab pid {proc.pid} ignored SIGTERM for {timeout:.0f} s: killing it")
            proc.kill()
            proc.wait(timeout=timeout)
    log(f"JupyterLab pid {proc.pid} ended with code {proc.returncode}")


@contextlib.contextmanager
def running_jupyterlab(serve_dir: Path, timeout: float = STEP_TIMEOUT) -> Iterator[LabServer]:
    """Context manager: a JupyterLab serving ``serve_dir``, always stopped on exit.

    Server state (config/data/runtime/settings, the log) lives in a fresh temporary
    directory that is removed afterwards.  A port race (someone grabbing the port between
    :func:`free_port` and the bind) is retried with another port.
    """
    state_dir = Path(tempfile.mkdtemp(prefix="fourbar-lab-state-"))
    server = None
    try:
        for attempt in range(3):
            server = _start_server(Path(serve_dir), state_dir, free_port())
            try:
                t0 = time.monotonic()
                _wait_for_status(server, timeout)
                log(f"JupyterLab up after {time.monotonic() - t0:.1f} s (pid {server.proc.pid})")
                break
            except RuntimeError:
                # Exited early (e.g. the port was taken in the meantime): try another port.
                if attempt == 2 or "already in use" not in server.log_tail().lower():
                    raise
                log("port was taken, retrying with another one")
        yield server
    finally:
        if server is not None:
            stop_server(server)
        shutil.rmtree(state_dir, ignore_errors=True)


def copy_notebook(src: Path, dest_dir: Path) -> Path:
    """Copy ``src`` into ``dest_dir`` (the directory the server will serve).

    A notebook without ``kernelspec`` metadata (e.g. one written with a bare
    ``nbformat.v4.new_notebook()``) opens in Lab with "No Kernel" and Run All does nothing,
    so the COPY gets the default ``python3`` kernelspec; the original is never touched.
    """
    dest_dir.mkdir(parents=True, exist_ok=True)
    dest = dest_dir / Path(src).name
    shutil.copy2(src, dest)
    nb = nbformat.read(dest, as_version=4)
    if not nb.metadata.get("kernelspec", {}).get("name"):
        log(f"{Path(src).name} has no kernelspec metadata; the served copy gets python3")
        nb.metadata["kernelspec"] = {
            "name": "python3",
            "display_name": "Python 3 (ipykernel)",
            "language": "python",
        }
        nbformat.write(nb, dest)
    return dest


# --------------------------------------------------------------------------------------
# Screenshots
# --------------------------------------------------------------------------------------


def screenshot_dir(fallback: Path) -> Path:
    """``$FOURBAR_SCREENSHOT_DIR`` if set (and outside the repository), else ``fallback``."""
    env_dir = os.environ.get("FOURBAR_SCREENSHOT_DIR")
    if env_dir:
        d = Path(env_dir).expanduser().resolve()
        if d == REPO_ROOT or REPO_ROOT in d.parents:
            log(f"FOURBAR_SCREENSHOT_DIR={d} is inside the repository; using {fallback} instead")
        else:
            d.mkdir(parents=True, exist_ok=True)
            return d
    fallback.mkdir(parents=True, exist_ok=True)
    return fallback


# --------------------------------------------------------------------------------------
# Driving the notebook in chromium
# --------------------------------------------------------------------------------------

# JS: the "watched output" as one string: the text of every matching element plus the src
# of every img inside it (inline matplotlib figures are <img src="data:image/png...">).
_SNAPSHOT_JS = """
(sel) => Array.from(document.querySelectorAll(sel)).map(
    (el) => el.innerText + ' | ' + Array.from(el.querySelectorAll('img')).map((i) => i.src).join(' ')
).join('\\n')
"""

# JS: the readout (the number shown next to it, in the slider's readout_format) of the first
# slider, the one whose handle is driven.  aria-valuenow is rounded to one decimal by noUiSlider
# (and is log10 of the value for a FloatLogSlider), so small moves are seen only here.
_READOUT_JS = """
() => {
    const handle = document.querySelector('.widget-slider .noUi-handle');
    const box = handle && handle.closest('.widget-slider');
    const readout = box && box.querySelector('.widget-readout');
    return readout ? readout.textContent.trim() : null;
}
"""

# JS: prompt texts of all code cells, e.g. ["[1]:", "[*]:", "[ ]:"].
_PROMPTS_JS = """
() => Array.from(document.querySelectorAll('.jp-Notebook .jp-CodeCell .jp-InputPrompt'))
        .map((p) => p.textContent.trim())
"""


@dataclass
class SliderRun:
    """What :func:`drive_first_slider` observed."""

    screenshot: Path
    before: str = ""
    after: str = ""
    slider_before: str | None = None
    slider_after: str | None = None
    readout_before: str | None = None
    readout_after: str | None = None
    timings: dict[str, float] = field(default_factory=dict)


def _short(text: str, n: int = 200) -> str:
    """Shorten a snapshot for messages (data-URI images are huge)."""
    text = re.sub(r"data:image/[a-z+]+;base64,[A-Za-z0-9+/=]+", lambda m: f"<img {len(m.group())} chars>", text)
    return text if len(text) <= n else text[:n] + "..."


def _code_cell_count(nb_path: Path) -> int:
    nb = nbformat.read(nb_path, as_version=4)
    return sum(1 for c in nb.cells if c.cell_type == "code")


def _kernel_state_via_rest(server: LabServer, name: str) -> str | None:
    """Execution state of the kernel of the session for notebook ``name`` (None: no kernel)."""
    try:
        sessions = _http_json(f"{server.base_url}/api/sessions", timeout=10) or []
    except Exception:
        return None
    for sess in sessions:
        if sess.get("path") == name and sess.get("kernel"):
            return sess["kernel"].get("execution_state")
    return None


def _error_outputs_via_rest(server: LabServer, name: str) -> list[str]:
    """Errors recorded in the notebook as the *server* last saw it (after we saved it)."""
    model = _http_json(f"{server.base_url}/api/contents/{name}?content=1", timeout=30)
    errors = []
    for i, cell in enumerate(model["content"]["cells"]):
        for out in cell.get("outputs", []) if cell["cell_type"] == "code" else []:
            if out.get("output_type") == "error":
                errors.append(f"cell {i}: {out.get('ename')}: {out.get('evalue')}")
    return errors


def drive_first_slider(
    server: LabServer,
    notebook: Path,
    screenshot_path: Path,
    *,
    presses: int = 3,
    watch_selector: str = DEFAULT_WATCH_SELECTOR,
    step_timeout: float = STEP_TIMEOUT,
    run_timeout: float = 300.0,
) -> SliderRun:
    """Open ``notebook`` (a file inside ``server.root_dir``) in headless chromium and check
    that moving the first slider with the keyboard changes the watched output.

    ``run_timeout`` bounds the wait for *all* cells to finish (cells may legitimately take
    long on 2 cores: nbval allows 300 s per cell); every other step gets ``step_timeout``.
    Raises ``AssertionError`` (with the screenshot path and the page's JS errors) when any
    step fails.  Always writes the screenshot and prints where it is.
    """
    # Imported here so that a missing playwright gives a clear error in the test, not at
    # collection time of unrelated tests.
    from playwright.sync_api import Error as PlaywrightError
    from playwright.sync_api import sync_playwright

    assert CHROMIUM.exists(), (
        f"{CHROMIUM} not found: install it with "
        "`apt-get update && apt-get install -y --no-install-recommends chromium`"
    )
    name = notebook.relative_to(server.root_dir).as_posix()
    n_code = _code_cell_count(notebook)
    ms = lambda seconds: seconds * 1000.0  # noqa: E731  (Playwright takes milliseconds)
    result = SliderRun(screenshot=screenshot_path)
    page_errors: list[str] = []
    t_start = time.monotonic()
    t_last = t_start

    def step(label: str) -> None:
        nonlocal t_last
        now = time.monotonic()
        result.timings[label] = round(now - t_last, 2)
        t_last = now
        log(f"{label}: {now - t_start:.1f} s")

    def fail(msg: str) -> AssertionError:
        extra = "\n".join(page_errors[-10:])
        return AssertionError(
            f"{msg}\nscreenshot: {screenshot_path}\n"
            + (f"page errors:\n{extra}\n" if extra else "")
            + f"server log tail:\n{server.log_tail(2000)}"
        )

    with sync_playwright() as pw:
        browser = pw.chromium.launch(
            executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS
        )
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.set_default_timeout(ms(step_timeout))
            page.on("pageerror", lambda exc: page_errors.append(f"pageerror: {exc}"))
            page.on(
                "console",
                lambda m: page_errors.append(f"console.{m.type}: {m.text}") if m.type == "error" else None,
            )
            try:
                step("browser launched")

                # 1. Open the notebook and wait for its kernel to be idle.  If Lab asks which
                #    kernel to use, accept the default.  The toolbar indicator also reads
                #    'idle' when there is no kernel at all, so ask the server too.
                page.goto(server.notebook_url(name), wait_until="domcontentloaded")
                page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=ms(step_timeout))
                idle = page.locator(".jp-Notebook-ExecutionIndicator[data-status='idle']")
                deadline = time.monotonic() + step_timeout
                while not (idle.count() and _kernel_state_via_rest(server, name) == "idle"):
                    dialog = page.locator(".jp-Dialog")
                    if dialog.count() and "kernel" in dialog.first.inner_text().lower():
                        log("accepting the kernel selection dialog")
                        dialog.locator(".jp-Dialog-button.jp-mod-accept").first.click()
                    if time.monotonic() > deadline:
                        raise fail(f"kernel not idle within {step_timeout:.0f} s")
                    page.wait_for_timeout(250)
                step("notebook open, kernel idle")

                # 2. Run > Run All Cells, retried until some prompt shows [*] or [n]: on a cold
                #    server the first click can be swallowed while Lab is still settling.
                started = re.compile(r"^\[(\*|\d+)\]")
                deadline = time.monotonic() + step_timeout
                attempt = 0
                while True:
                    attempt += 1
                    with contextlib.suppress(PlaywrightError):
                        page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).first.click(
                            timeout=ms(10)
                        )
                        page.locator(
                            ".lm-Menu-itemLabel", has_text=re.compile(r"^Run All Cells$")
                        ).first.click(timeout=ms(10))
                    polled_until = time.monotonic() + 5
                    while time.monotonic() < polled_until:
                        if any(started.match(p) for p in page.evaluate(_PROMPTS_JS)):
                            break
                        page.wait_for_timeout(250)
                    else:
                        if time.monotonic() > deadline:
                            raise fail(f"Run All Cells never started ({attempt} attempts)")
                        log(f"Run All Cells attempt {attempt} did not start; retrying")
                        page.keyboard.press("Escape")  # close a menu left open, if any
                        continue
                    break
                step(f"run all started (attempt {attempt})")

                # 3. Wait until every code cell has a number and the kernel is idle again.
                #    Lab queues all cells at once ([*]) and drops the rest of the queue when a
                #    cell raises, so "idle, no [*], some [ ]" for a few seconds means stopped:
                #    go on to step 4, which reports the error.
                deadline = time.monotonic() + run_timeout
                stopped_since = None
                while True:
                    prompts = page.evaluate(_PROMPTS_JS)
                    done = len(prompts) == n_code and all(re.match(r"^\[\d+\]", p) for p in prompts)
                    if done and idle.count():
                        break
                    if idle.count() and not any(p.startswith("[*]") for p in prompts):
                        stopped_since = stopped_since or time.monotonic()
                        if time.monotonic() - stopped_since > 3:
                            log(f"execution stopped early; prompts: {prompts}")
                            break
                    else:
                        stopped_since = None
                    if time.monotonic() > deadline:
                        raise fail(f"cells not finished within {run_timeout:.0f} s; prompts: {prompts}")
                    page.wait_for_timeout(500)
                step("all cells executed")

                # 4. No cell may have raised.  The DOM renders errors and stderr alike, so save
                #    the (temporary copy of the) notebook and read its outputs from the server.
                #    Wait for a save newer than this point (not an earlier autosave).
                mtime_before = notebook.stat().st_mtime_ns
                page.locator(".jp-Notebook").first.click(position={"x": 5, "y": 5})
                page.keyboard.press("Control+s")
                deadline = time.monotonic() + step_timeout
                while notebook.stat().st_mtime_ns == mtime_before:
                    if time.monotonic() > deadline:
                        raise fail("notebook was not saved after running (Ctrl+S)")
                    page.wait_for_timeout(250)
                page.wait_for_timeout(500)  # let the write finish before reading
                saved = nbformat.read(notebook, as_version=4)
                counts = [c.execution_count for c in saved.cells if c.cell_type == "code"]
                errors = _error_outputs_via_rest(server, name)
                if errors:
                    raise fail("cells raised errors:\n" + "\n".join(errors))
                if not all(counts):
                    raise fail(f"execution stopped before the end; execution counts {counts}")
                step("saved, no errors")

                # 5. The slider and the watched output must be there, and the output must have
                #    settled (widgets/figures render asynchronously after the kernel is idle).
                handle = page.locator(".widget-slider .noUi-handle").first
                handle.wait_for(state="visible", timeout=ms(step_timeout))
                deadline = time.monotonic() + step_timeout
                before = page.evaluate(_SNAPSHOT_JS, watch_selector)
                stable_since = time.monotonic()
                while time.monotonic() - stable_since < 1.5 or not before.strip():
                    page.wait_for_timeout(250)
                    now = page.evaluate(_SNAPSHOT_JS, watch_selector)
                    if now != before:
                        before, stable_since = now, time.monotonic()
                    if time.monotonic() > deadline:
                        raise fail(f"watched output {watch_selector!r} empty or never settled")
                result.before = before
                result.slider_before = handle.get_attribute("aria-valuenow")
                result.readout_before = page.evaluate(_READOUT_JS)
                step("slider visible, output settled")

                # 6. Focus the first slider handle and press ArrowRight a few times.
                handle.scroll_into_view_if_needed()
                handle.focus()
                for _ in range(presses):
                    handle.press("ArrowRight")
                    page.wait_for_timeout(100)

                # 7. Wait until the watched output changes.
                try:
                    page.wait_for_function(
                        f"([sel, old]) => ({_SNAPSHOT_JS})(sel) !== old",
                        arg=[watch_selector, before],
                        timeout=ms(step_timeout),
                        polling=250,
                    )
                except PlaywrightError:
                    raise fail(
                        f"output did not change within {step_timeout:.0f} s after {presses} x ArrowRight "
                        f"(slider aria-valuenow {result.slider_before} -> "
                        f"{handle.get_attribute('aria-valuenow')}); output: {_short(before)}"
                    ) from None
                # 8. Let it settle: every key press may trigger its own update (continuous sliders),
                #    and a widget's text and image arrive as separate messages, so the first
                #    change seen can be an intermediate state.  Wait until the output and the
                #    slider stay the same for 1.5 s.
                after = page.evaluate(_SNAPSHOT_JS, watch_selector)
                slider_after = handle.get_attribute("aria-valuenow")
                deadline = time.monotonic() + step_timeout
                stable_since = time.monotonic()
                while time.monotonic() - stable_since < 1.5:
                    page.wait_for_timeout(250)
                    now = (page.evaluate(_SNAPSHOT_JS, watch_selector), handle.get_attribute("aria-valuenow"))
                    if now != (after, slider_after):
                        (after, slider_after), stable_since = now, time.monotonic()
                    if time.monotonic() > deadline:
                        raise fail(f"watched output never settled after {presses} x ArrowRight")
                result.after, result.slider_after = after, slider_after
                result.readout_after = page.evaluate(_READOUT_JS)
                step("output changed and settled")
            finally:
                # Always leave a screenshot behind, on success and on failure.
                with contextlib.suppress(Exception):
                    page.screenshot(path=str(screenshot_path), full_page=True)
                    log(f"screenshot written to {screenshot_path}")
        finally:
            browser.close()
    result.timings["total"] = round(time.monotonic() - t_start, 2)
    log(
        f"slider {result.slider_before} -> {result.slider_after} (readout {result.readout_before} -> "
        f"{result.readout_after}); output "
        f"{_short(result.before, 80)!r} -> {_short(result.after, 80)!r}; timings {result.timings}"
    )
    return result
