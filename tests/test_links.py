"""Every relative link of every notebook and Markdown file resolves in the repository.

JupyterLab launched as the README says (``jupyter lab --ServerApp.root_dir=.
notebooks/00_Index.ipynb``) serves the repository root, so a link works there when
its target exists and does not leave the repository; the site maps the same links
onto its pages (``docs/_ext/rowcouple_site.py``; ``tests/test_site.py`` checks the
built site's links).
"""

from __future__ import annotations

import json
import posixpath
import re
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
_SKIP_DIRS = {".git", "build", "dist", "test-artifacts", "_build", "api", "node_modules", ".ipynb_checkpoints"}
_LINK = re.compile(r"\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)|(?:href|src)=\"([^\"]+)\"")
_EXTERNAL = re.compile(r"^(?:[a-z][a-z0-9+.-]*:|#)", re.IGNORECASE)
_FENCE = re.compile(r"```.*?```|`[^`\n]*`", re.S)


def _files() -> list[Path]:
    found = []
    for path in sorted(REPO_ROOT.rglob("*")):
        rel = path.relative_to(REPO_ROOT)
        if any(part in _SKIP_DIRS or part.startswith(".venv") for part in rel.parts[:-1]):
            continue
        if rel.parts[:2] == ("docs", "notebooks"):  # the site's link to ../notebooks
            continue
        if path.suffix in {".md", ".ipynb"} and path.is_file():
            found.append(path)
    return found


def _markdown(path: Path) -> str:
    if path.suffix == ".ipynb":
        notebook = json.loads(path.read_text(encoding="utf-8"))
        return "\n".join("".join(cell["source"]) for cell in notebook["cells"] if cell["cell_type"] == "markdown")
    return path.read_text(encoding="utf-8")


FILES = _files()


def test_there_are_notebooks_and_markdown_files():
    kinds = {p.suffix for p in FILES}
    assert kinds == {".md", ".ipynb"}
    assert len([p for p in FILES if p.suffix == ".ipynb"]) >= 13


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.relative_to(REPO_ROOT).as_posix())
def test_every_relative_link_resolves(path):
    here = path.relative_to(REPO_ROOT).parent.as_posix()
    broken = []
    for match in _LINK.finditer(_FENCE.sub("", _markdown(path))):
        target = match.group(1) or match.group(2)
        if _EXTERNAL.match(target):
            continue
        if target.startswith("/"):
            broken.append(f"{target} (absolute: breaks in JupyterLab and the site)")
            continue
        relative = target.split("#")[0].split("?")[0]
        resolved = posixpath.normpath(posixpath.join(here, relative))
        if resolved.startswith(".."):
            broken.append(f"{target} (leaves the repository)")
        elif not (REPO_ROOT / resolved).exists():
            broken.append(f"{target} (no {resolved})")
    assert not broken, "\n".join(broken)
