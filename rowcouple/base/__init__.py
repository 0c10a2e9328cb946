"""Layer 1, base: what every other layer leans on and that knows no physics.

* :mod:`~rowcouple.base.errors`: the package's exceptions;
* :mod:`~rowcouple.base.checks`: input validation (a number, a range, a name);
* :mod:`~rowcouple.base.domain`: the supported domain (Mach, reduced frequency,
  pitch, collocation points, modes, kernel size) and its one check;
* :mod:`~rowcouple.base.threads`: one BLAS thread around many small solves;
* :mod:`~rowcouple.base.budget`: the work budget (time and memory estimated from
  the inputs, refused beyond 10 s / 2 GiB before any work; long sweeps chunked);
* :mod:`~rowcouple.base.atomic`: outputs written whole or not at all, never through
  a link, and a manifest written last;
* :mod:`~rowcouple.base.workers`: worker processes that die with their parent,
  and SIGTERM/SIGHUP taken like Ctrl-C.

Imports nothing of the package.
"""
