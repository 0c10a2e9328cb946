"""The notebooks as tests (nbval): each runs in a fresh Jupyter kernel, which inherits
this process's environment. Deprecation warnings are errors inside the notebooks too,
and one BLAS thread per kernel keeps a 2-core machine fast."""

import os

os.environ.setdefault("PYTHONWARNINGS", "error::DeprecationWarning,error::PendingDeprecationWarning")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

# a plugin, not a module with docstring examples (see tests/conftest.py)
collect_ignore = ["conftest.py"]
