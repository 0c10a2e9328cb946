"""``rowcouple figures`` interrupted: killed, Ctrl-C'd, terminated.

The probes of issue 23: killed with SIGKILL after 8 s the run left ``fig9.png`` at 0
bytes under its final name and its workers went on writing, then blocked for ever;
Ctrl-C printed a KeyboardInterrupt traceback while the workers wrote 22 more files.
Each test starts a real run in its own session and stops it early.
"""

from __future__ import annotations

import csv
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

from rowcouple.base import atomic
from rowcouple.paper import data as paper

ROOT = pathlib.Path(__file__).resolve().parents[1]
PNG_END = b"IEND\xaeB`\x82"

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")


def _start(out):
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.Popen([sys.executable, "-m", "rowcouple", "figures", "--out", str(out), "--jobs", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                            start_new_session=True, cwd=ROOT)


def _children(pid):
    found = set()
    for task in pathlib.Path(f"/proc/{pid}/task").glob("*"):
        try:
            found |= {int(c) for c in (task / "children").read_text().split()}
        except OSError:
            pass
    return found


def _alive(pid):
    try:
        state = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state not in ("Z", "X")  # a zombie has died (nobody may have reaped it yet)


def _workers(proc, timeout=60.0):
    """The run's two workers, once both are there."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        kids = _children(proc.pid)
        if len(kids) >= 2:
            return kids
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    raise AssertionError("no workers started")


def _wait_dead(pids, timeout=30.0):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if not any(_alive(p) for p in pids):
            return time.monotonic() - t0
        time.sleep(0.05)
    for p in pids:  # do not leave them behind for the next test
        if _alive(p):
            os.kill(p, signal.SIGKILL)
    raise AssertionError(f"workers {sorted(p for p in pids if _alive(p))} alive {timeout} s after the parent")


def _assert_no_partial_file(out):
    """Every file under a final name is complete; no manifest (the run did not finish)."""
    assert not (out / atomic.MANIFEST).exists()
    for path in out.iterdir():
        if path.name.startswith(atomic.PART_PREFIX):
            continue  # a temporary name: never taken for an output
        if path.suffix == ".png":
            assert path.read_bytes().endswith(PNG_END), path.name
        elif path.suffix == ".csv" and path.stem in paper.COLUMNS:
            with open(path, newline="") as fh:
                rows = list(csv.reader(fh))
            assert tuple(rows[0]) == tuple(paper.COLUMNS[path.stem]) and len(rows) > 1, path.name
            assert path.read_text().endswith("\n"), path.name


def test_sigkill_leaves_no_partial_file_and_no_worker(tmp_path):
    proc = _start(tmp_path)
    workers = _workers(proc)
    # wait until a figure is written, then kill the parent while the others are being written
    for line in proc.stderr:
        if "done:" in line:
            break
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    print(f"workers gone {_wait_dead(workers):.2f} s after SIGKILL")
    before = sorted(os.listdir(tmp_path))
    time.sleep(0.5)
    assert sorted(os.listdir(tmp_path)) == before  # nobody writes any more
    _assert_no_partial_file(tmp_path)
    proc.stdout.close()
    proc.stderr.close()


@pytest.mark.parametrize("how, code", [("ctrl-c", 130), ("sigterm", 143)])
def test_an_interrupted_run_ends_in_one_line_with_its_workers(tmp_path, how, code):
    proc = _start(tmp_path)
    workers = _workers(proc)
    time.sleep(0.5)  # computing
    if how == "ctrl-c":
        os.killpg(proc.pid, signal.SIGINT)  # what a terminal sends to the foreground group
    else:
        os.kill(proc.pid, signal.SIGTERM)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == code, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert err.strip().splitlines()[-1].startswith("rowcouple: interrupted"), err
    _wait_dead(workers, timeout=5.0)  # terminated and waited for by the parent
    _assert_no_partial_file(tmp_path)
    assert not [n for n in os.listdir(tmp_path) if n.startswith(atomic.PART_PREFIX)]


def test_a_worker_ends_when_its_parent_dies(tmp_path):
    """The parent-death watch alone (without the kernel's signal): a grandchild that
    watches its parent ends within the watch interval once the parent is killed."""
    script = (
        "import os, sys, time\n"
        "from rowcouple.base import workers\n"
        "pid = os.fork()\n"
        "if pid == 0:\n"
        "    workers._kernel_death_signal = lambda: None\n"
        "    workers.watch_parent(os.getppid())\n"
        "    time.sleep(120)\n"
        "    os._exit(0)\n"
        "print(pid, flush=True)\n"
        "time.sleep(120)\n"
    )
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=env)
    child = int(proc.stdout.readline())
    time.sleep(0.3)
    assert _alive(child)
    proc.kill()
    proc.wait()
    assert _wait_dead({child}, timeout=5.0) < 5.0
    proc.stdout.close()
