"""Helpers shared by the cascade kernel tests: a table's error against a refined reference."""

import numpy as np

from rowcouple import FlatPlateCascade
from rowcouple.isolated.linsub import table_from_cascade


def relative_error(T, ref):
    """Largest |T - ref| over the largest |ref| (the same entries finite in both)."""
    assert np.array_equal(np.isfinite(T), np.isfinite(ref))
    return float(np.nanmax(np.abs(T - ref)) / np.nanmax(np.abs(ref)))


def refined_reference(args, nodes=200):
    """The LINSUB table of the cascade ``args`` by the reference rule with ``nodes`` per side."""
    cas = FlatPlateCascade(*args, kernel="reference", _defer_build=True)
    cas._reference_nodes = nodes
    cas._build()
    return table_from_cascade(cas)
