"""Local Sphinx extension of the rowcouple site (see ``docs/conf.py``).

Three jobs, each small:

* **Links.** The notebooks and the Markdown pages link to each other by their
  paths in the repository (``../docs/paper-notes.md`` from a notebook,
  ``../notebooks/06_...ipynb`` from ``docs/``), which is what works in JupyterLab
  and on a code host. In the site the repository's ``docs/X`` is ``X`` and
  ``notebooks/X`` is ``notebooks/X`` (``docs/notebooks`` links to
  ``../notebooks``), and the README is the home page. Every relative link is
  rewritten accordingly when a page is read; a link to a file the site does not
  hold stays as it is (MyST then makes it a download).
* **Widget notebooks.** An ``interact`` output is a widget view; drawing it needs
  the widget manager's script, which would come from a CDN. Its static view is
  shown instead: the images the explorer's output area holds in the notebook's
  stored widget state, after a one-line note that the controls need a kernel.
  Stylesheets that stored HTML outputs link from a CDN (matplotlib's animation
  links Font Awesome 4) are dropped: the theme ships its own icons.
* **API pages.** ``docs/api/`` (generated, not in git) is written from
  ``rowcouple.__all__`` (one autosummary entry, so one page, per name) and from
  the layer packages and the modules found in them at build time.
"""

from __future__ import annotations

import importlib
import importlib.util
import json
import pkgutil
import posixpath
import re
from pathlib import Path

from sphinx.application import Sphinx

DOCS = Path(__file__).resolve().parents[1]
REPO = DOCS.parent

#: the layers, bottom to top (docs/architecture.md); the CLI sits on top.
LAYERS = ("base", "flow", "isolated", "coupling", "response", "pictures", "paper", "teaching")

# --- links ------------------------------------------------------------------

#: a Markdown link or image target, or an HTML href/src attribute
_LINK = re.compile(r"(?P<pre>\]\()(?P<target>[^)\s]+)(?P<post>\))|(?P<apre>(?:href|src)=\")(?P<atarget>[^\"]+)(?P<apost>\")")
_EXTERNAL = re.compile(r"^(?:[a-z][a-z0-9+.-]*:|#|/)", re.IGNORECASE)


def site_path(repo_path: str) -> str | None:
    """The site path of a repository path, or None when the site does not hold it."""
    if repo_path == "README.md":
        return "index.md"
    if repo_path.startswith("docs/"):
        return repo_path[len("docs/"):]
    if repo_path.startswith("notebooks/"):
        return repo_path
    return None


def repo_path_of(site: str) -> str:
    """The repository path of a site source path (the inverse of :func:`site_path`)."""
    if site.startswith("notebooks/"):
        return site
    return "docs/" + site


def rewrite_links(text: str, repo_file: str, site_file: str) -> str:
    """Rewrite the relative links of ``text`` (found in ``repo_file``) for ``site_file``."""
    repo_dir = posixpath.dirname(repo_file)
    site_dir = posixpath.dirname(site_file)

    def mend(target: str) -> str:
        if _EXTERNAL.match(target):
            return target
        path, hash_, anchor = target.partition("#")
        resolved = posixpath.normpath(posixpath.join(repo_dir, path))
        if (REPO / resolved / "index.md").is_file():  # a folder: its index page
            resolved += "/index.md"
        mapped = site_path(resolved)
        if mapped is None or mapped.startswith(".."):
            if (REPO / resolved).is_file():  # a file the site does not hold: a download
                here = posixpath.join("docs", site_dir) if site_dir else "docs"
                return posixpath.relpath(resolved, here) + hash_ + anchor
            return target
        return posixpath.relpath(mapped, site_dir or ".") + hash_ + anchor

    def replace(match: re.Match) -> str:
        if match.group("target") is not None:
            return match.group("pre") + mend(match.group("target")) + match.group("post")
        return match.group("apre") + mend(match.group("atarget")) + match.group("apost")

    return _LINK.sub(replace, text)


# --- widget notebooks ---------------------------------------------------------

_WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
_WIDGET_STATE = "application/vnd.jupyter.widget-state+json"
_CDN_STYLESHEET = re.compile(r"<link[^>]*href=\"https?://[^\"]*\"[^>]*>\s*", re.IGNORECASE)
_DESCRIPTION = re.compile(r"description='([^']*)'")
STATIC_NOTE = (
    "*Static view of an interactive explorer: its controls need a running kernel "
    "(open the notebook in JupyterLab or on Binder, see the home page).*"
)


def _interact_outputs(state: dict, descriptions: list[str]) -> list[dict]:
    """The stored outputs of the ``interact`` box whose controls carry ``descriptions``."""

    def child(ref: str) -> dict:
        return state.get(ref.removeprefix("IPY_MODEL_"), {})

    for model in state.values():
        if model.get("model_name") != "VBoxModel":
            continue
        if "widget-interact" not in model["state"].get("_dom_classes", []):
            continue
        children = [child(ref) for ref in model["state"].get("children", [])]
        labels = [c["state"].get("description") for c in children if "description" in c.get("state", {})]
        if descriptions and labels[: len(descriptions)] == descriptions:
            outputs = [c for c in children if c.get("model_name") == "OutputModel"]
            return [o for out in outputs for o in out["state"].get("outputs", [])]
    return []


def static_notebook(source: str) -> str:
    """The notebook JSON ``source`` with widget views replaced by their static views."""
    notebook = json.loads(source)
    widgets = notebook.get("metadata", {}).pop("widgets", None)
    state = (widgets or {}).get(_WIDGET_STATE, {}).get("state", {})
    for cell in notebook.get("cells", []):
        outputs = []
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            if _WIDGET_VIEW in data:
                plain = "".join(data.get("text/plain", ""))
                outputs.append({"output_type": "display_data", "metadata": {},
                                "data": {"text/markdown": STATIC_NOTE}})
                outputs.extend(_interact_outputs(state, _DESCRIPTION.findall(plain)))
                continue
            if "text/html" in data:
                html = data["text/html"]
                html = "".join(html) if isinstance(html, list) else html
                data["text/html"] = _CDN_STYLESHEET.sub("", html)
            outputs.append(output)
        if "outputs" in cell:
            cell["outputs"] = outputs
        if cell.get("cell_type") == "markdown":
            pass
    return json.dumps(notebook)


def _rewrite_notebook_links(source: str, repo_file: str, site_file: str) -> str:
    notebook = json.loads(source)
    for cell in notebook.get("cells", []):
        if cell.get("cell_type") == "markdown":
            text = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
            cell["source"] = rewrite_links(text, repo_file, site_file)
    return json.dumps(notebook)


def on_source_read(app: Sphinx, docname: str, source: list[str]) -> None:
    path = Path(app.env.doc2path(docname))
    site_file = path.relative_to(app.srcdir).as_posix()
    repo_file = repo_path_of(site_file)
    if path.suffix == ".ipynb":
        source[0] = _rewrite_notebook_links(static_notebook(source[0]), repo_file, site_file)
    elif path.suffix == ".md":
        source[0] = rewrite_links(source[0], repo_file, site_file)


def on_include_read(app: Sphinx, relative_path: Path, parent_docname: str, content: list[str]) -> None:
    included = (app.srcdir / relative_path).resolve()
    try:
        repo_file = included.relative_to(REPO).as_posix()
    except ValueError:
        return
    if included.suffix == ".md":
        parent = Path(app.env.doc2path(parent_docname)).relative_to(app.srcdir).as_posix()
        content[0] = rewrite_links(content[0], repo_file, parent)


# --- display math ---------------------------------------------------------------

_ENVIRONMENT = re.compile(r"\\begin\{(\w+\*?)\}(?:(?!\\begin\{).)*?\\end\{\1\}", re.S)


def _line_break_outside_environments(tex: str) -> bool:
    previous = None
    while previous != tex:  # innermost environments first
        previous, tex = tex, _ENVIRONMENT.sub("", tex)
    return "\\\\" in tex


def on_doctree_read(app: Sphinx, doctree) -> None:
    """Keep Sphinx from wrapping a display formula in ``split`` for a ``\\\\`` of its ``cases``.

    Sphinx's MathJax output puts any display formula that contains ``\\\\`` inside
    ``\\begin{split}``; a line break that belongs to an environment of its own
    (``cases``, ``pmatrix``, ...) needs no such wrapper, and a ``\\tag`` inside one
    is a MathJax error. Such formulas are written out as they stand, in ``\\[ \\]``.
    """
    from docutils import nodes

    for node in doctree.findall(nodes.math_block):
        tex = node.astext()
        if node.get("nowrap") or "\\\\" not in tex or _line_break_outside_environments(tex):
            continue
        if "\n\n" in tex.strip():
            continue  # several formulas: Sphinx's own handling
        node["nowrap"] = True
        node.children = [nodes.Text("\\[" + tex.strip() + "\\]")]


# --- API pages ----------------------------------------------------------------

def _title(text: str, char: str) -> str:
    return f"{text}\n{char * len(text)}\n"


def _modules(package: str) -> list[str]:
    module = importlib.import_module(package)
    return sorted(
        info.name for info in pkgutil.iter_modules(module.__path__, package + ".")
        if not info.name.rpartition(".")[2].startswith("_")
    )


def write_api(out: Path) -> None:
    """Write the API pages into ``out`` (only files whose text changed are touched)."""
    import rowcouple

    pages: dict[str, str] = {}
    layers = [f"rowcouple.{name}" for name in LAYERS if importlib.util.find_spec(f"rowcouple.{name}")]
    pages["index.rst"] = "\n".join([
        _title("API reference", "="),
        "Generated from the numpydoc docstrings of the installed package. The first page",
        "lists every name of ``rowcouple.__all__``, each with a page of its own; then one",
        "page per layer of the package (:doc:`../architecture`), bottom to top, with every",
        "module found in it.",
        "",
        ".. toctree::",
        "   :maxdepth: 1",
        "",
        "   names",
        *[f"   {layer}" for layer in layers],
        "   rowcouple.cli",
        "",
    ])
    pages["names.rst"] = "\n".join([
        _title("The names of rowcouple", "="),
        "Everything ``import rowcouple as rc`` hands out (``rowcouple.__all__``), in its order.",
        "",
        ".. currentmodule:: rowcouple",
        "",
        ".. autosummary::",
        "   :toctree: generated",
        "   :nosignatures:",
        "",
        *[f"   {name}" for name in rowcouple.__all__],
        "",
    ])
    for layer in layers:
        lines = [
            _title(f"``{layer}``", "="),
            f".. automodule:: {layer}",
            "   :no-members:",
            "",
        ]
        for module in _modules(layer):
            lines += [_title(f"``{module}``", "-"), f".. automodule:: {module}", ""]
        pages[f"{layer}.rst"] = "\n".join(lines)
    pages["rowcouple.cli.rst"] = "\n".join([_title("``rowcouple.cli``", "="), ".. automodule:: rowcouple.cli", ""])

    out.mkdir(parents=True, exist_ok=True)
    for name, text in pages.items():
        path = out / name
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
    for stale in out.glob("*.rst"):
        if stale.name not in pages:
            stale.unlink()


def setup(app: Sphinx) -> dict:
    write_api(Path(app.srcdir) / "api")
    app.connect("source-read", on_source_read)
    app.connect("include-read", on_include_read)
    app.connect("doctree-read", on_doctree_read)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
