"""The old flat module paths, kept importable while users move to the layers.

Until version 0.2 every module sat at the top of the package
(``rowcouple.cascade``, ``rowcouple.stability``, ...). They now live in layer
subpackages (``docs/architecture.md``). An old path still imports: it is
answered by a small stand-in module that warns once, with a
:class:`DeprecationWarning` naming the new home, and then hands out the very
objects of that home (``rowcouple.cascade.FlatPlateCascade is
rowcouple.isolated.cascade.FlatPlateCascade``). Assigning to a stand-in does not
patch the new module: patch the new home.

Three old names are now the layers themselves (``rowcouple.coupling``,
``rowcouple.isolated``, ``rowcouple.paper``); those packages answer the old
module's names the same way (:func:`forward`).

Examples
--------
>>> import sys, warnings
>>> _ = sys.modules.pop("rowcouple.linsub", None)  # as in a session that never imported it
>>> with warnings.catch_warnings(record=True) as caught:
...     warnings.simplefilter("always")
...     from rowcouple.linsub import linsub_table
>>> import rowcouple.isolated.linsub
>>> linsub_table is rowcouple.isolated.linsub.linsub_table
True
>>> print(caught[0].message)
rowcouple.linsub moved to rowcouple.isolated.linsub; import it from there
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import types
import warnings

#: old module -> its new home(s), searched in order for a name.
MOVED: dict[str, tuple[str, ...]] = {
    "_checks": ("base.checks",),
    "_threads": ("base.threads",),
    "errors": ("base.errors",),
    "domain": ("base.domain",),
    "modes": ("flow.modes",),
    "rows": ("flow.rows",),
    "configurations": ("flow.configurations",),
    "kinematics": ("flow.kinematics",),
    "lattice": ("flow.lattice",),
    "cascade": ("isolated.cascade", "isolated.kernel", "isolated.batched"),
    "linsub": ("isolated.linsub",),
    "sweep": ("coupling.sweep", "coupling.scattering"),
    "tandem": ("coupling.tandem", "coupling.tandem_kernels"),
    "variants": ("coupling.reference_points",),
    "aeroelastic": ("response.structure", "response.eigenproblem", "response.amplitudes"),
    "stability": ("response.stability", "response.roots"),
    "forced": ("response.forced",),
    "noise": ("response.noise", "response.noise_waves"),
    "plotting": ("pictures.plotting",),
    "schematic": ("pictures.schematic",),
    "wavefield": ("pictures.wavefield",),
    "widgets": ("pictures.widgets",),
    "linked_explorer": ("pictures.linked_explorer",),
    "reconstruction": ("paper.reconstruction",),
    "figures": ("paper.figures",),
    "exercises": ("teaching.exercises", "teaching.feedback", "teaching.draws"),
}

#: old modules whose name is now a layer package: old module -> its new home(s).
BECAME_PACKAGES: dict[str, tuple[str, ...]] = {
    "coupling": ("coupling.system", "coupling.scattering"),
    "isolated": ("isolated.interface",),
    "paper": ("paper.data", "paper.verdicts"),
}

_ROOT = __name__.rpartition(".")[0]


def _message(old: str, homes: tuple[str, ...]) -> str:
    where = f"{_ROOT}.{homes[0]}"
    if len(homes) > 1:
        where += " (with parts in " + ", ".join(f"{_ROOT}.{home}" for home in homes[1:]) + ")"
    return f"{_ROOT}.{old} moved to {where}; import it from there"


def _home_of(old: str, homes: tuple[str, ...], name: str):
    """``(value, home)``: the first of ``homes`` that has ``name``, and its object."""
    for home in homes:
        module = importlib.import_module(f"{_ROOT}.{home}")
        if hasattr(module, name):
            return getattr(module, name), home
    raise AttributeError(f"module {_ROOT}.{old!r} (now {', '.join(homes)}) has no attribute {name!r}")


def _lookup(old: str, homes: tuple[str, ...], name: str):
    return _home_of(old, homes, name)[0]


class _StandIn(types.ModuleType):
    """An old module path: every attribute is read from the new home(s)."""

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        return _lookup(self._old, self._homes, name)

    def __dir__(self):
        names = set()
        for home in self._homes:
            names |= set(dir(importlib.import_module(f"{_ROOT}.{home}")))
        return sorted(names)


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Answers ``import rowcouple.<old>`` for the old paths of :data:`MOVED`."""

    def find_spec(self, fullname, path=None, target=None):
        package, _, old = fullname.rpartition(".")
        if package != _ROOT or old not in MOVED:
            return None
        return importlib.machinery.ModuleSpec(fullname, self)

    def create_module(self, spec):
        old = spec.name.rpartition(".")[2]
        module = _StandIn(spec.name, f"Moved: {_message(old, MOVED[old])}.")
        module._old, module._homes = old, MOVED[old]
        return module

    def exec_module(self, module):
        for home in module._homes:  # the new home must import; fail here, not later
            importlib.import_module(f"{_ROOT}.{home}")
        warnings.warn(_message(module._old, module._homes), DeprecationWarning, stacklevel=2)  # importlib frames are skipped


def forward(old: str, name: str):
    """A name of an old module that is now a layer package (see :data:`BECAME_PACKAGES`).

    Called by that package's ``__getattr__`` for a name it does not export itself:
    warns like an old module path, then returns the new home's object.
    """
    value, home = _home_of(old, BECAME_PACKAGES[old], name)
    warnings.warn(f"{_ROOT}.{old}.{name} moved to {_ROOT}.{home}; import it from there",
                  DeprecationWarning, stacklevel=3)
    return value


def install() -> None:
    """Put the finder on :data:`sys.meta_path` (once)."""
    if not any(isinstance(f, _Finder) for f in sys.meta_path):
        sys.meta_path.append(_Finder())
