"""Layer 6, pictures: what a reader sees.

* :mod:`~rowcouple.pictures.plotting`: the figures' panels (root loci, ratios);
* :mod:`~rowcouple.pictures.schematic`: the rows drawn to scale;
* :mod:`~rowcouple.pictures.wavefield`: the pressure and vorticity field between rows;
* :mod:`~rowcouple.pictures.widgets` and :mod:`~rowcouple.pictures.linked_explorer`:
  the interactive explorers of the notebooks; :mod:`~rowcouple.pictures.explorer_data`
  the numbers behind them;
* :mod:`~rowcouple.pictures.published`: the values the paper publishes, one registry
  that the figures, the claims and the tests read;
* :mod:`~rowcouple.pictures.palette`: one colour per row role (rotor, stator) and
  the colours of what the figures mark (unstable, the paper's values).

May import every layer below: base, flow, isolated, coupling, response.
"""
