"""Layer 6, pictures: what a reader sees.

* :mod:`~rowcouple.pictures.plotting`: the figures' panels (root loci, ratios);
* :mod:`~rowcouple.pictures.schematic`: the rows drawn to scale;
* :mod:`~rowcouple.pictures.wavefield`: the pressure and vorticity field between rows;
* :mod:`~rowcouple.pictures.widgets` and :mod:`~rowcouple.pictures.linked_explorer`:
  the interactive explorers of the notebooks.

May import every layer below: base, flow, isolated, coupling, response.
"""
