"""Write a few frames of the wave-field animation as PNG files (for the docs).

The animation of notebook 04 plays in the notebook (HTML/JavaScript); this script
saves three of its frames, one third of a period apart, so the field's motion can be
seen without running a kernel::

    python3 tools/draw_wave_frames.py [OUT_DIR]     # default docs/figures/frames

Case: configuration I, rotor torsion at beta_2 = 90 deg, Re(omega_bar_2) = 1 (the
gallery's wave field), in the rotor's frame and in the absolute frame.
"""

import pathlib
import sys
import warnings

from rowcouple.flow.configurations import configuration_I
from rowcouple.pictures.wavefield import GALLERY_CASE, animate_field, wave_field

N_FRAMES = 24
SHOWN = (0, 8, 16)


def main(out_dir="docs/figures/frames"):
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    field = wave_field(configuration_I(), **GALLERY_CASE)
    written = []
    for frame, tag in ((1, "rotor-frame"), ("absolute", "absolute-frame")):
        anim = animate_field(field, frame=frame, n_frames=N_FRAMES, dpi=90)
        for k in SHOWN:
            anim._func(k)                      # draw frame k of the animation
            path = out / f"wavefield-{tag}-{k:02d}.png"
            anim._fig.savefig(path, dpi=90)
            written.append(path)
        with warnings.catch_warnings():  # frames were drawn by hand, not by an animation writer
            warnings.simplefilter("ignore", UserWarning)
            del anim
    for path in written:
        print(path)


if __name__ == "__main__":
    main(*sys.argv[1:2])
