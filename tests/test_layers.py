"""The package in layers (docs/architecture.md): the order holds, the old paths still work.

* ``lint-imports`` keeps the contracts of ``pyproject.toml``: a module imports only
  from the layers below its own, and the isolated row knows nothing of the coupling.
* Every name of ``rowcouple.__all__`` imports from ``rowcouple``.
* Every module path of the flat layout before 0.2 (``rowcouple.cascade``, ...) still
  imports, warns with a :class:`DeprecationWarning` that names the new home, and hands
  out the objects of the new home; ``tests/data/old_module_names.json`` lists the public
  names each old module had.
* The figures are those of the flat layout, to the last printed digit
  (``tests/data/main_figures``: the CSVs ``rowcouple figures`` wrote before the move).
"""

import csv
import importlib
import json
import pathlib
import subprocess
import sys
import warnings

import pytest

import rowcouple
from rowcouple import _moved

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATA = pathlib.Path(__file__).with_name("data")
OLD_NAMES = json.loads((DATA / "old_module_names.json").read_text())
LAYERS = ("base", "flow", "isolated", "coupling", "response", "pictures", "paper", "teaching")


def test_the_layer_contracts_hold():
    lint = pathlib.Path(sys.executable).with_name("lint-imports")
    assert lint.exists(), "import-linter is part of the test extra: pip install '.[test]'"
    done = subprocess.run([str(lint), "--config", str(ROOT / "pyproject.toml")], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "0 broken" in done.stdout, done.stdout


def test_the_top_of_the_package_is_the_layers_and_at_most_five_modules():
    top = pathlib.Path(rowcouple.__file__).parent
    modules = sorted(p.name for p in top.glob("*.py") if p.name not in ("__init__.py", "__main__.py"))
    assert len(modules) <= 5, modules
    packages = sorted(p.name for p in top.iterdir() if (p / "__init__.py").exists())
    assert packages == sorted(LAYERS)


@pytest.mark.parametrize("name", rowcouple.__all__)
def test_every_public_name_imports_from_the_top(name):
    namespace = {}
    exec(f"from rowcouple import {name}", namespace)
    assert namespace[name] is getattr(rowcouple, name)


def _fresh(old):
    """Forget an old path's stand-in, so that importing it runs (and warns) again."""
    sys.modules.pop(f"rowcouple.{old}", None)
    if old in _moved.MOVED and hasattr(rowcouple, old):
        delattr(rowcouple, old)


@pytest.mark.parametrize("old", sorted(_moved.MOVED))
def test_an_old_module_path_warns_and_gives_the_same_objects(old):
    assert old in OLD_NAMES
    homes = [f"rowcouple.{home}" for home in _moved.MOVED[old]]
    _fresh(old)
    with pytest.warns(DeprecationWarning, match=rf"rowcouple\.{old} moved to .*{homes[0]}") as caught:
        exec(compile(f"import rowcouple.{old}", __file__, "exec"), {})  # as a user's file would
    module = sys.modules[f"rowcouple.{old}"]
    assert all(w.filename == __file__ for w in caught), [w.filename for w in caught]
    new = [importlib.import_module(home) for home in homes]
    for name in OLD_NAMES[old]:
        with warnings.catch_warnings():
            # a name renamed since (rowcouple.variants.Variant) warns once more, naming its new name
            warnings.simplefilter("ignore", DeprecationWarning)
            value = getattr(module, name)
            assert any(getattr(home, name, object()) is value for home in new), (old, name)
    # `from rowcouple.<old> import name` works as well
    name = OLD_NAMES[old][0]
    namespace = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        exec(f"from rowcouple.{old} import {name}", namespace)
    assert namespace[name] is getattr(module, name)


@pytest.mark.parametrize("old", sorted(_moved.BECAME_PACKAGES))
def test_an_old_module_that_is_now_a_layer_still_serves_its_names(old):
    package = importlib.import_module(f"rowcouple.{old}")
    homes = [importlib.import_module(f"rowcouple.{home}") for home in _moved.BECAME_PACKAGES[old]]
    for name in OLD_NAMES[old]:
        with pytest.warns(DeprecationWarning, match=rf"rowcouple\.{old}\.{name} moved to"):
            value = getattr(package, name)
        assert any(getattr(home, name, object()) is value for home in homes), (old, name)
    with pytest.raises(AttributeError):
        getattr(package, "no_such_name")


def test_no_module_of_the_package_imports_an_old_path():
    offenders = []
    olds = set(_moved.MOVED)
    for path in sorted(pathlib.Path(rowcouple.__file__).parent.rglob("*.py")):
        if path.name == "_moved.py":  # its docstring shows an old path in use
            continue
        text = path.read_text()
        for old in olds:
            if f"from rowcouple.{old} import" in text or f"import rowcouple.{old}\n" in text:
                offenders.append((path.name, old))
    assert not offenders


# --- the figures of the flat layout, to the last printed digit ---------------------------

def _rows(path):
    with open(path, newline="") as fh:
        return list(csv.reader(fh))


def _last_digit_apart(a, b):
    """True when two printed numbers differ by at most one unit of their last digit."""
    try:
        x, y = float(a), float(b)
    except ValueError:
        return False
    decimals = len(a.split(".")[1].split("e")[0]) if "." in a else 0
    exponent = int(a.lower().split("e")[1]) if "e" in a.lower() else 0
    return abs(x - y) <= 1.000001 * 10.0 ** (exponent - decimals)


@pytest.mark.parametrize("variant", ["faithful", "paper"])
def test_the_figures_are_those_of_the_flat_layout(variant, figure_run):
    """Byte for byte on the machine that wrote the reference (checked at the move).

    Another CPU's BLAS kernel may round a sharp peak's last digit the other way (Fig. 10's
    DC peaks are conditioned so that 1e-15 in the couplings moves them by 1e-11): such a
    flip of one unit in the tenth digit is allowed, at most twice per file; anything else
    fails.
    """
    regenerated = pathlib.Path(figure_run(variant).written[0]).parent
    reference = DATA / "main_figures" / variant
    names = sorted(p.name for p in reference.glob("*.csv"))
    assert len(names) == 12
    for name in names:
        want, got = _rows(reference / name), _rows(regenerated / name)
        assert len(got) == len(want) and got[0] == want[0], name
        flips = []
        for w, g in zip(want[1:], got[1:]):
            if w == g:
                continue
            assert len(w) == len(g), (name, w, g)
            for a, b in zip(w, g):
                if a != b:
                    assert _last_digit_apart(a, b), (name, w, g)
                    flips.append((a, b))
        assert len(flips) <= 2, (name, flips)


def test_no_module_is_over_600_lines():
    """A module holds one idea, small enough to read in one sitting (docs/architecture.md)."""
    long = {}
    for path in sorted(pathlib.Path(rowcouple.__file__).parent.rglob("*.py")):
        lines = len(path.read_text().splitlines())
        if lines > 600:
            long[str(path.relative_to(ROOT))] = lines
    assert not long, long
