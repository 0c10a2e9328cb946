"""Wall time, memory and silence of ``rowcouple figures``: one mode against ``--modes K``.

Run ``PYTHONPATH=. python benchmarks/bench_figures_modes.py [K] [OUT.csv]`` from the
repository root (default K = 4). It runs, one after the other, in fresh processes,

* ``python -m rowcouple figures --out TMP/one`` (the paper's one-mode model), and
* ``python -m rowcouple figures --out TMP/modesK --modes K``,

and for each measures the wall time, the peak of the whole process tree's resident
memory (the parent and its workers, summed, sampled every 0.1 s from ``/proc``), and
the longest time between two lines on stderr (the figure runner's progress lines).
It prints the ratio of the two wall times. Linux only (``/proc``).
"""

from __future__ import annotations

import csv
import os
import subprocess
import sys
import tempfile
import threading
import time


def _tree_rss(pid):
    """Resident bytes of ``pid`` and all its descendants."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
            children.setdefault(int(fields[1]), []).append(int(entry))
        except (OSError, IndexError):
            continue
    total, todo = 0, [pid]
    while todo:
        p = todo.pop()
        todo += children.get(p, [])
        try:
            with open(f"/proc/{p}/status") as fh:
                for line in fh:
                    if line.startswith("VmRSS:"):
                        total += int(line.split()[1]) * 1024
        except OSError:
            pass
    return total


def run(args):
    """(wall s, peak tree bytes, longest silence on stderr s, exit code) of one command."""
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "rowcouple", "figures", *args], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    peak = [0]
    stop = threading.Event()

    def sample():
        while not stop.is_set():
            peak[0] = max(peak[0], _tree_rss(proc.pid))
            stop.wait(0.1)

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    last, silence = t0, 0.0
    for line in proc.stderr:
        now = time.perf_counter()
        silence = max(silence, now - last)
        last = now
        sys.stderr.write("    | " + line)
    code = proc.wait()
    end = time.perf_counter()
    stop.set()
    sampler.join()
    return end - t0, peak[0], max(silence, end - last), code


def main(order=4, out=None):
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for label, args in (("one mode", ["--out", os.path.join(tmp, "one")]),
                            (f"--modes {order}", ["--out", os.path.join(tmp, f"modes{order}"), "--modes",
                                                  str(order)])):
            print(f"running rowcouple figures {' '.join(args[2:]) or '(one mode)'} ...", file=sys.stderr, flush=True)
            wall, peak, silence, code = run(args)
            rows.append({"run": label, "wall_s": round(wall, 1), "peak_tree_MiB": round(peak / 2**20),
                         "longest_silence_s": round(silence, 1), "exit": code})
    for r in rows:
        print(f"{r['run']:>10s}: {r['wall_s']:7.1f} s wall, process tree peak {r['peak_tree_MiB']:5d} MiB, "
              f"longest silence {r['longest_silence_s']:5.1f} s, exit {r['exit']}")
    print(f"ratio --modes {order} / one mode: {rows[1]['wall_s'] / rows[0]['wall_s']:.1f}")
    if out:
        with open(out, "w", newline="") as fh:
            w = csv.DictWriter(fh, list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    return rows


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 4, sys.argv[2] if len(sys.argv) > 2 else None)
