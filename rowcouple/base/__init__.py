"""Layer 1, base: what every other layer leans on and that knows no physics.

* :mod:`~rowcouple.base.errors`: the package's exceptions;
* :mod:`~rowcouple.base.checks`: input validation (a number, a range, a name);
* :mod:`~rowcouple.base.domain`: the supported domain (Mach, reduced frequency,
  pitch, collocation points, modes, kernel size) and its one check;
* :mod:`~rowcouple.base.threads`: one BLAS thread around many small solves.

Imports nothing of the package.
"""
