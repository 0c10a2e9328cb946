"""Sphinx configuration of the rowcouple site.

Build it from the repository root with::

    python -m pip install -e ".[docs]"
    python -m sphinx -W --keep-going -b html docs docs/_build/html

The notebooks are pages as they are stored (myst-nb, never executed here); the
site works from disk with no network: MathJax is a local copy (the
``sphinx-mathjax-offline`` package) and nothing is loaded from a CDN. The local
extensions in ``docs/_ext`` map the repository's relative links onto the site,
write the API pages from ``rowcouple.__all__`` and the layer packages, and give
the widget notebooks their static views (``docs/_ext/rowcouple_site.py``).
"""

from __future__ import annotations

import importlib.metadata
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
REPO = DOCS.parent
sys.path.insert(0, str(DOCS / "_ext"))

import rowcouple  # noqa: E402  (the installed package, documented as it is)
import warnings  # noqa: E402

from sphinx.deprecation import RemovedInSphinx11Warning  # noqa: E402

# The test suite builds the site with deprecation warnings as errors. Sphinx 9's
# *pending* removals (two majors ahead) are still called by myst-parser's include
# directive and sphinx-book-theme's transforms (``env.app``, ``SphinxTransform.app``):
# that category alone is let through; Sphinx's next-major removals
# (RemovedInSphinx10Warning, a DeprecationWarning) still fail the build.
warnings.filterwarnings("ignore", category=RemovedInSphinx11Warning)

project = "rowcouple"
author = "the rowcouple developers"
copyright = "the rowcouple developers"
release = version = importlib.metadata.version("rowcouple")

extensions = [
    "myst_nb",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "sphinx-mathjax-offline",  # MathJax 3 copied into _static/mathjax: no CDN
    "rowcouple_site",
]

# docs/notebooks is a symbolic link to ../notebooks: the notebooks stay where
# JupyterLab and nbval find them and are pages of the site as well.
exclude_patterns = [
    "_build",
    "_ext",
    "**/.ipynb_checkpoints",
    "notebooks/conftest.py",
    "Thumbs.db",
    ".DS_Store",
]
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
root_doc = "index"

# --- MyST and myst-nb ---------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_heading_anchors = 3
nb_execution_mode = "off"  # the stored outputs, as the notebooks' tests left them
nb_ipywidgets_js = {}  # the widget manager would come from a CDN; static views instead
nb_merge_streams = True

# --- API: autodoc, autosummary, numpydoc --------------------------------------
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
autodoc_typehints = "none"  # the numpydoc sections carry the types
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

# --- HTML ---------------------------------------------------------------------
html_theme = "sphinx_book_theme"
html_title = "rowcouple"
html_static_path = []
html_theme_options = {
    "show_toc_level": 2,
    "navigation_with_keys": False,
    "use_download_button": True,
    "home_page_in_toc": True,
}
html_context = {"default_mode": "auto"}  # light or dark as the reader's system prefers
html_show_sourcelink = False
# The search summaries are fetched page by page, which a browser refuses for a site
# opened from disk (file://): results are listed without them.
html_show_search_summary = False
