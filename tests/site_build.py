"""Build the site once per test session (tests/test_site.py, tests/browser/test_site_offline.py).

The command is the README's: ``python -m sphinx -W --keep-going -b html docs <out>``,
run with this interpreter from the repository root, fresh (``-E``: autodoc does not
notice a changed docstring otherwise). The site goes to ``test-artifacts/site/html``
(git-ignored), where it can be opened after the run. ``ROWCOUPLE_SITE_REUSE=1``
reuses a site already there instead (for work on the tests, never in CI).
"""

from __future__ import annotations

import functools
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
SITE_DIR = REPO_ROOT / "test-artifacts" / "site"


@dataclass(frozen=True)
class BuiltSite:
    html: Path
    returncode: int
    output: str
    seconds: float


@functools.lru_cache(maxsize=1)
def build_site() -> BuiltSite:
    try:
        import myst_nb  # noqa: F401
        import sphinx  # noqa: F401
    except ImportError as exc:  # pragma: no cover - the test extra brings them
        raise RuntimeError(f"the site needs the docs extra: python3 -m pip install '.[test]' ({exc})") from exc
    html = SITE_DIR / "html"
    if os.environ.get("ROWCOUPLE_SITE_REUSE") and (html / "index.html").is_file():
        # a developer's shortcut while working on the tests themselves: never in CI
        log = (SITE_DIR / "build.log").read_text() if (SITE_DIR / "build.log").is_file() else ""
        return BuiltSite(html=html, returncode=0, output=log, seconds=0.0)
    shutil.rmtree(SITE_DIR, ignore_errors=True)
    start = time.perf_counter()
    # Deprecation warnings are errors in the build as in the rest of the suite
    # (docs/conf.py names the one pending removal of Sphinx it lets through).
    env = dict(os.environ)
    env.setdefault("PYTHONWARNINGS", "error::DeprecationWarning,error::PendingDeprecationWarning")
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-E", "-q", "-b", "html",
         "-d", str(SITE_DIR / "doctrees"), "docs", str(html)],
        cwd=REPO_ROOT, env=env, capture_output=True, text=True, timeout=1800,
    )
    seconds = time.perf_counter() - start
    (SITE_DIR / "build.log").write_text(proc.stdout + proc.stderr)
    return BuiltSite(html=html, returncode=proc.returncode, output=proc.stdout + proc.stderr, seconds=seconds)
