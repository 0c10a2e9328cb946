"""rowcouple: blade-row interaction effects on flutter and forced response.

A teaching package that reproduces D. H. Buffum (1995): isolated flat-plate
cascade coefficients (Whitehead's LINSUB method, :mod:`rowcouple.cascade`),
combined through the acoustic and vorticity waves that travel between rows
into influence coefficients, then into the aeroelastic equations of several
flexible rows.
"""

from .cascade import FlatPlateCascade
from .linsub import linsub_table, resonant_ibpa_deg

__all__ = ["FlatPlateCascade", "linsub_table", "resonant_ibpa_deg"]
__version__ = "0.1.0"
