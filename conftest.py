"""Test-session settings shared by the unit tests and the notebooks run by nbval.

* The notebooks' kernels inherit this environment, so deprecation warnings are
  errors inside the notebooks too (pytest's ``filterwarnings`` reaches only the
  pytest process itself).
* BLAS threads only add overhead on the package's small matrices; one thread per
  process keeps the run fast on a 2-core machine (kernels inherit it as well).
"""

import os

os.environ.setdefault("PYTHONWARNINGS", "error::DeprecationWarning,error::PendingDeprecationWarning")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")


def pytest_collection_modifyitems(session, config, items):
    """Run the browser end-to-end test last, after the unit and notebook tests."""
    items.sort(key=lambda item: item.get_closest_marker("browser") is not None)


# The conftest files are plugins, not modules with docstring examples: keep
# --doctest-modules from importing them a second time as test modules (two files
# named conftest.py in folders without __init__.py would clash).
collect_ignore = ["tests/conftest.py", "tests/browser/conftest.py"]
