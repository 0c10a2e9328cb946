"""Write one_mode_reference.npz: the single-mode couple() outputs before the coupled-mode model.

Run once, at the commit that precedes the coupled-mode model (issue 11), from the
repository root: ``PYTHONPATH=. python3 tests/data/make_one_mode_reference.py``.
tests/test_coupled_modes.py checks that ``modes=None`` still gives these numbers.
"""
import itertools
import pathlib

import numpy as np

from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair
from rowcouple.coupling.system import couple
from rowcouple.response.forced import wake_excitation


def cases():
    for cfg, betas in (("I", (-60.0, 0.0, 45.0, 90.0, 150.0, 170.0)), ("II", (-90.0, 10.0, 60.0, 120.0))):
        system = configuration_I() if cfg == "I" else configuration_II()
        for b, dec, var in itertools.product(betas, (False, True), ("faithful", "paper")):
            yield f"{cfg}|ibpa={b}|dec={dec}|{var}", system, dict(j=1, reduced_frequency=1.0, ibpa_deg=b,
                                                                  include_decaying=dec, reference_points=var)
    for sol in (1.45, 1.5, 1.55):
        system = configuration_II(0.3, sol)
        for dec in (False, True):
            ex = wake_excitation(system, include_decaying=dec)
            yield (f"forced|sol={sol}|dec={dec}", system,
                   dict(j=1, reduced_frequency=ex.reduced_frequency, m=ex.coupling_wavenumber,
                        include_decaying=dec))
    for M, g in ((0.3, 0.25), (0.5, 1.0), (0.7, 0.5)):
        yield f"KO|M={M}|g={g}", kaji_okazaki_pair(M, g), dict(j=1, reduced_frequency=2 * np.pi, m=0.0)


def main():
    out = {}
    for key, system, kw in cases():
        j = kw.pop("j")
        lam = kw.pop("reduced_frequency")
        cs = couple(system, j, lam, **kw)
        for name in ("C", "CG", "incoming", "leaving_upstream", "leaving_downstream"):
            out[f"{key}|{name}"] = np.asarray(getattr(cs, name))
    np.savez_compressed(pathlib.Path(__file__).with_name("one_mode_reference.npz"), **out)
    print(len(out) // 5, "cases")


if __name__ == "__main__":
    main()
