"""Fixtures shared by the test files: one run of ``rowcouple figures`` per variant.

``figure_run(variant)`` runs :func:`rowcouple.figures.generate` once per test
session and variant into a temporary directory and returns its
:class:`~rowcouple.figures.Run` (files, figure data, claims). The claims tests
and the gallery tests read the same run instead of each computing the figures
again; tests that use it are marked ``slow``.

``fig2_table`` is Fig. 2's data (the rotor-stator noise over 143 Mach numbers, the
costliest figure), computed once per session: the noise tests read it, and every
figure run of a variant with the default noise options reuses it.

Tests that execute notebooks in Jupyter kernels (``tests/test_assignments.py``, under
otter) are marked ``notebooks``; with ``browser`` they are what the unit tests leave
out (``-m "not browser and not notebooks"``).
"""

import pytest

from rowcouple import figures, paper


@pytest.fixture(scope="session")
def fig2_table():
    return paper.fig2()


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
    """Every test that needs a figure run (directly or through a fixture) is ``slow``."""
    for item in items:
        if "figure_run" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.slow)
