"""Fixtures for the browser tests: a throwaway JupyterLab server and headless Chromium.

Nothing here downloads anything. The browser is Debian's ``chromium`` package
(``tools/install_browser.sh`` installs it), driven by the Python package
``playwright`` through ``executable_path``; Playwright's own browser download does
not work on this project's machines and is never called.

When the browser or Playwright is missing, the tests fail if ``CI=true`` (CI must
never pass by skipping them) and are skipped with the reason in a local run.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
#: Screenshots and logs of the browser tests (git-ignored via ``/test-artifacts/``).
ARTIFACTS_DIR = REPO_ROOT / "test-artifacts" / "browser"
CHROMIUM = Path("/usr/bin/chromium")
#: The flags known to work on this project's machines (closed network, root, no GPU).
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
SERVER_START_TIMEOUT_S = 60.0
SERVER_STOP_TIMEOUT_S = 15.0

# The fixture notebooks are inputs of the browser tests, not lessons: keep nbval
# (``--nbval-lax`` in addopts collects every .ipynb under testpaths) away from them.
collect_ignore_glob = ["fixtures/*"]


def pytest_configure(config: pytest.Config) -> None:
    # Also registered in pyproject.toml; repeated here so that the marker is known
    # however this folder is reached.
    config.addinivalue_line(
        "markers", "browser: end-to-end test in JupyterLab and headless Chromium"
    )


def in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() == "true"


def require(condition: bool, reason: str) -> None:
    """Fail in CI, skip in a local run, when a browser-test prerequisite is missing."""
    if condition:
        return
    if in_ci():
        pytest.fail(f"{reason} (CI=true: the browser tests must run in CI)", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def sync_playwright_api():
    """Playwright's sync API, imported lazily so that collection never needs it."""
    try:
        from playwright import sync_api
    except ImportError as exc:
        missing = str(exc)
    else:
        return sync_api
    require(False, f"the Python package 'playwright' is not installed ({missing}); "
                   "install the test extras: python3 -m pip install '.[test]'")


@pytest.fixture(scope="session")
def chromium_executable() -> Path:
    require(
        CHROMIUM.is_file() and os.access(CHROMIUM, os.X_OK),
        f"{CHROMIUM} not found; install it with: bash tools/install_browser.sh",
    )
    return CHROMIUM


@pytest.fixture(scope="session")
def artifacts_dir() -> Path:
    ARTIFACTS_DIR.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS_DIR


# --------------------------------------------------------------------------- server


@dataclass(frozen=True)
class LabServer:
    """A running JupyterLab server on loopback, rooted at the repository."""

    port: int
    token: str
    log_path: Path

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def lab_url(self, notebook: str) -> str:
        """URL that opens ``notebook`` (a path relative to the repository root).

        ``reset`` starts from an empty workspace, so a notebook opened by an earlier
        test is not restored beside it.
        """
        return f"{self.base_url}/lab/tree/{notebook}?reset&token={self.token}"

    def api(self, method: str, path: str, timeout: float = 5.0):
        request = urllib.request.Request(
            f"{self.base_url}{path}",
            method=method,
            headers={"Authorization": f"token {self.token}"},
            data=b"" if method in {"POST", "PUT", "PATCH"} else None,
        )
        with urllib.request.urlopen(request, timeout=timeout) as response:
            body = response.read()
        return json.loads(body) if body else None

    def shutdown_all_kernels(self) -> None:
        for session in self.api("GET", "/api/sessions"):
            self.api("DELETE", f"/api/sessions/{session['id']}", timeout=15.0)


def _free_loopback_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def _write_lab_settings(settings_dir: Path) -> None:
    """User settings of the throwaway lab: deterministic and side-effect free."""
    settings = {
        # Never write the executed notebook (outputs, widget state) back into the repo.
        "@jupyterlab/docmanager-extension:plugin": {"autosave": False},
        # Render every cell, also those outside the viewport.
        "@jupyterlab/notebook-extension:tracker": {"windowingMode": "none"},
        # No news or update pop-ups (and no attempt to fetch them).
        "@jupyterlab/apputils-extension:notification": {
            "fetchNews": "false",
            "checkForUpdates": False,
        },
    }
    for plugin_id, values in settings.items():
        package, plugin = plugin_id.split(":")
        path = settings_dir / package / f"{plugin}.jupyterlab-settings"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values, indent=2))


def _processes_with_env(marker: str) -> list[int]:
    """Pids of processes whose environment carries ``marker`` (Linux /proc only).

    Kernels run in sessions of their own, so killing the server's process group
    does not reach them; they inherit this marker from the server.
    """
    proc = Path("/proc")
    if not proc.is_dir():
        return []
    needle = marker.encode()
    pids = []
    for entry in proc.iterdir():
        if not entry.name.isdigit() or int(entry.name) == os.getpid():
            continue
        try:
            environ = (entry / "environ").read_bytes()
        except OSError:
            continue
        if needle in environ.split(b"\0"):
            pids.append(int(entry.name))
    return pids


def _stop_server(proc: subprocess.Popen, server: LabServer | None, marker: str) -> None:
    """Stop the server and every kernel it started, whatever state they are in."""
    if proc.poll() is None and server is not None:
        try:  # Graceful: the server shuts its kernels down, then exits.
            server.api("POST", "/api/shutdown")
            proc.wait(timeout=SERVER_STOP_TIMEOUT_S)
        except (OSError, urllib.error.URLError, subprocess.TimeoutExpired):
            pass
    for sig in (signal.SIGTERM, signal.SIGKILL):
        if proc.poll() is not None:
            break
        try:
            os.killpg(proc.pid, sig)  # the server was started as its own group leader
        except ProcessLookupError:
            break
        try:
            proc.wait(timeout=SERVER_STOP_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            pass
    for pid in _processes_with_env(marker):  # orphaned kernels, if any
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


@pytest.fixture(scope="module")
def jupyter_lab(tmp_path_factory, artifacts_dir, chromium_executable, sync_playwright_api):
    """Start JupyterLab on 127.0.0.1 with a random token and port; stop it at the end.

    All of Jupyter's state (runtime, config, data, lab settings and workspaces,
    checkpoints, IPython profile) lives in a temporary folder, so neither the
    developer's own Jupyter setup nor the repository is touched. Depends on the
    browser fixtures only so that a missing browser skips or fails before the
    server starts.
    """
    root = tmp_path_factory.mktemp("jupyter")
    settings_dir = root / "lab-settings"
    _write_lab_settings(settings_dir)
    marker = f"ROWCOUPLE_BROWSER_TEST_SERVER={secrets.token_hex(8)}"
    env = dict(os.environ)
    env.update(
        JUPYTER_RUNTIME_DIR=str(root / "runtime"),
        JUPYTER_CONFIG_DIR=str(root / "config"),
        JUPYTER_DATA_DIR=str(root / "data"),
        JUPYTERLAB_SETTINGS_DIR=str(settings_dir),
        JUPYTERLAB_WORKSPACES_DIR=str(root / "lab-workspaces"),
        IPYTHONDIR=str(root / "ipython"),
        MPLCONFIGDIR=str(root / "matplotlib"),
        JUPYTER_PLATFORM_DIRS="1",
        PYDEVD_DISABLE_FILE_VALIDATION="1",
    )
    env.pop("JUPYTER_PATH", None)
    env.pop("JUPYTER_CONFIG_PATH", None)
    key, value = marker.split("=")
    env[key] = value

    port = _free_loopback_port()
    token = secrets.token_hex(24)
    command = [
        sys.executable, "-m", "jupyterlab",
        "--no-browser",
        "--allow-root",  # CI and the development machines run as root
        "--ServerApp.ip=127.0.0.1",
        f"--ServerApp.port={port}",
        "--ServerApp.port_retries=0",
        # ServerApp.token is deprecated since jupyter-server 2.0; this is its new name.
        f"--IdentityProvider.token={token}",
        f"--ServerApp.root_dir={REPO_ROOT}",
        f"--FileCheckpoints.checkpoint_dir={root / 'checkpoints'}",
        f"--LabApp.user_settings_dir={settings_dir}",
        f"--LabApp.workspaces_dir={root / 'lab-workspaces'}",
        "--LabApp.extension_manager=readonly",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
    ]
    log_path = root / "jupyter-server.log"
    server = None
    with open(log_path, "wb") as log:
        proc = subprocess.Popen(
            command,
            cwd=REPO_ROOT,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # own process group, killed as a whole below
        )
    try:
        candidate = LabServer(port=port, token=token, log_path=log_path)
        deadline = time.monotonic() + SERVER_START_TIMEOUT_S
        while True:
            if proc.poll() is not None:
                pytest.fail(
                    f"JupyterLab exited with code {proc.returncode} before it answered:\n"
                    + log_path.read_text(errors="replace")[-4000:],
                    pytrace=False,
                )
            try:
                candidate.api("GET", "/api/status", timeout=2.0)
                break
            except (OSError, urllib.error.URLError):
                if time.monotonic() > deadline:
                    pytest.fail(
                        f"JupyterLab did not answer within {SERVER_START_TIMEOUT_S:.0f} s:\n"
                        + log_path.read_text(errors="replace")[-4000:],
                        pytrace=False,
                    )
                time.sleep(0.2)
        server = candidate
        yield server
    finally:
        _stop_server(proc, server, marker)
        shutil.copyfile(log_path, artifacts_dir / "jupyter-server.log")


# -------------------------------------------------------------------------- browser


@pytest.fixture(scope="module")
def browser_context(tmp_path_factory, chromium_executable, sync_playwright_api):
    """Debian's Chromium, headless, with a new empty profile; closed at the end."""
    profile = tmp_path_factory.mktemp("chromium-profile")
    with sync_playwright_api.sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            str(profile),
            executable_path=str(chromium_executable),
            headless=True,
            args=CHROMIUM_ARGS,
            viewport={"width": 1280, "height": 1000},
        )
        try:
            yield context
        finally:
            context.close()


@pytest.fixture
def lab_page(browser_context, jupyter_lab) -> Iterator:
    """A fresh page; its notebook's kernel is shut down when the test ends."""
    page = browser_context.new_page()
    page.set_default_timeout(30_000)
    try:
        yield page
    finally:
        page.close()
        try:
            jupyter_lab.shutdown_all_kernels()
        except (OSError, urllib.error.URLError):
            pass  # the server fixture's teardown stops whatever is left
