"""rowcouple: blade-row interaction effects on flutter and forced response.

A teaching package that reproduces D. H. Buffum (1995): isolated flat-plate
cascade coefficients (Whitehead's LINSUB method, :mod:`rowcouple.isolated.cascade`),
combined through the acoustic and vorticity waves that travel between rows
into influence coefficients, then into the aeroelastic equations of several
flexible rows.

The entry points a user needs are importable from here (all but the cascade
names load their module on first use, so ``import rowcouple`` stays fast):

* rows and systems: :class:`BladeRow`, :class:`RowSystem`,
  :func:`configuration_I`, :func:`configuration_II`, :func:`kaji_okazaki_pair` and
  their row indices (``I_ROTOR``, ``II_STATOR``, ``PAIR_STATOR``, ...);
* the isolated cascade: :class:`FlatPlateCascade`, :func:`linsub_table`,
  :func:`resonant_ibpa_deg`;
* coupled rows: :func:`couple`, :func:`coupled_sweep` (every IBPA at once),
  :func:`wave_kinematics`, :func:`reduce_ibpa_deg`;
* flutter: :func:`nc_roots`, :func:`ac_roots`, :func:`dc_roots`, :func:`stability_sweep`;
* forced response: :func:`wake_excitation`, :func:`forced_response`, :func:`peak_ratio`;
* errors: :class:`ResonanceError`, :class:`DomainError`, :class:`InputTypeError`.

Examples
--------
>>> import rowcouple as rc
>>> nc = rc.nc_roots(rc.configuration_I(), rc.I_ROTOR, 1.0, [0.0, 90.0])
>>> bool(nc.stable.all())
True
"""

from . import _moved
from .isolated.cascade import FlatPlateCascade
from .isolated.linsub import linsub_table, resonant_ibpa_deg

_moved.install()  # the old flat module paths (rowcouple.cascade, ...) still import, with a warning

_LAZY = {
    "BladeRow": "flow.rows",
    "RowSystem": "flow.rows",
    "configuration_I": "flow.configurations",
    "configuration_II": "flow.configurations",
    "kaji_okazaki_pair": "flow.configurations",
    **{name: "flow.configurations" for name in ("I_STATOR_1", "I_ROTOR", "I_STATOR_2", "II_ROTOR_1",
                                                "II_STATOR", "II_ROTOR_3", "PAIR_ROTOR", "PAIR_STATOR")},
    "couple": "coupling.system",
    "coupled_sweep": "response.stability",
    "wave_kinematics": "flow.kinematics",
    "reduce_ibpa_deg": "flow.kinematics",
    "nc_roots": "response.stability",
    "ac_roots": "response.stability",
    "dc_roots": "response.stability",
    "stability_sweep": "response.stability",
    "wake_excitation": "response.forced",
    "forced_response": "response.forced",
    "peak_ratio": "response.forced",
    "ResonanceError": "base.errors",
    "DomainError": "base.errors",
    "InputTypeError": "base.errors",
}

__all__ = ["FlatPlateCascade", "linsub_table", "resonant_ibpa_deg", *_LAZY]
__version__ = "0.1.0"


def __getattr__(name):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
