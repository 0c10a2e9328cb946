"""Fixtures shared by the test files: one run of ``rowcouple figures`` per variant.

``figure_run(variant)`` runs :func:`rowcouple.paper.figures.generate` once per test
session and variant into a temporary directory and returns its
:class:`~rowcouple.paper.figures.Run` (files, figure data, claims). The claims tests
and the gallery tests read the same run instead of each computing the figures
again; tests that use it are marked ``slow``.

``fig2_table`` is Fig. 2's data (the rotor-stator noise over 143 Mach numbers, the
costliest figure), computed once per session: the noise tests read it, and every
figure run of a variant with the default noise options reuses it. When the collected
tests need it, it is computed in a forked worker process from the end of collection
on, while the first tests run (the same code, so the same numbers; without fork, in
the test process when first asked for).

Tests that execute notebooks in Jupyter kernels (``tests/test_assignments.py``, under
otter) are marked ``notebooks``; with ``browser`` they are what the unit tests leave
out (``-m "not browser and not notebooks"``).
"""

import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor

import pytest

# Before the package (and numpy) is imported: the notebooks' kernels inherit this
# process's environment, so deprecation warnings are errors inside the notebooks too
# (pytest's ``filterwarnings`` reaches only the pytest process itself); BLAS threads
# only add overhead on the package's small matrices, so one per process. The notebooks
# run alone (``pytest notebooks``) get the same from notebooks/conftest.py.
os.environ.setdefault("PYTHONWARNINGS", "error::DeprecationWarning,error::PendingDeprecationWarning")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

from rowcouple.paper import figures
from rowcouple.paper import data as paper

_FIG2 = {}


def _start_fig2():
    if "fork" not in multiprocessing.get_all_start_methods():
        return
    pool = ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("fork"))
    _FIG2.update(pool=pool, future=pool.submit(paper.fig2))


@pytest.fixture(scope="session")
def fig2_table():
    future = _FIG2.get("future")
    return future.result() if future is not None else paper.fig2()


def pytest_sessionfinish(session, exitstatus):
    pool = _FIG2.pop("pool", None)
    if pool is not None:
        pool.shutdown(cancel_futures=True)


@pytest.fixture(scope="session")
def figure_run(tmp_path_factory, fig2_table):
    runs = {}

    def get(variant="faithful"):
        if variant not in runs:
            out = tmp_path_factory.mktemp(f"figures-{variant}")
            # Fig. 2 (rotor-stator noise) depends only on a variant's noise options (none
            # for the reconstruction): reuse the session's table when they agree
            same_noise = paper.VARIANTS[paper._variant(variant)].get("noise") == \
                paper.VARIANTS["faithful"].get("noise")
            reuse = {"fig2": fig2_table} if same_noise else None
            runs[variant] = figures.generate(out, verbose=False, variant=variant, reuse=reuse)
        return runs[variant]

    return get


def pytest_collection_modifyitems(config, items):
    """Every test that needs a figure run (directly or through a fixture) is ``slow``;
    the browser end-to-end test runs last, after the unit and notebook tests."""
    for item in items:
        if "figure_run" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.slow)
    items.sort(key=lambda item: item.get_closest_marker("browser") is not None)


# The conftest files are plugins, not modules with docstring examples: keep
# --doctest-modules from importing them a second time as test modules (two files
# named conftest.py in folders without __init__.py would clash).
collect_ignore = ["conftest.py", "browser/conftest.py"]


@pytest.hookimpl(trylast=True)
def pytest_collection_finish(session):
    """Start Fig. 2's worker once the selection (``-m``, ``-k``) is final."""
    if not session.config.getoption("collectonly", False) and any(
            {"fig2_table", "figure_run"} & set(getattr(item, "fixturenames", ())) for item in session.items):
        _start_fig2()
