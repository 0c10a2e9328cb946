"""The notebooks' exercises assess: no stored output shows an answer, no two ask the same, none can be guessed.

For every checked exercise ``NN.k`` the reference answer (computed privately by
:mod:`rowcouple.teaching.exercises`) is looked for in every stored output of notebook NN:
a printed number that rounds to the reference (or to its negative, or, for a ratio, to
its distance from 1) at the precision it is printed with, with at least three significant
digits; a list of integers printed as a list. The exercises of notebook 11 are checked the
same way through what their checkers compare.
"""

from __future__ import annotations

import html
import json
import re
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
NUMBER = re.compile(r"(?<![\w.])[-+\u2212]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def _notebook(nn):
    (path,) = NOTEBOOKS.glob(f"{nn}_*.ipynb")
    return json.loads(path.read_text(encoding="utf-8"))


def stored_outputs(nb):
    """``[(cell index, text)]`` of every stored output (images left out, HTML tags stripped)."""
    out = []
    for i, cell in enumerate(nb["cells"]):
        for o in cell.get("outputs", []) if cell["cell_type"] == "code" else []:
            if o["output_type"] == "stream":
                text = "".join(o["text"])
            elif o["output_type"] == "error":
                text = "\n".join(o.get("traceback", []))
            else:
                data = o.get("data", {})
                text = "\n".join("".join(data[m]) for m in ("text/plain", "text/html", "text/markdown",
                                                              "text/latex") if m in data)
            out.append((i, html.unescape(re.sub(r"<[^>]+>", " ", text))))
    return out


def _significant(token):
    mantissa = token.lstrip("+-\u2212").lower().split("e")[0].replace(".", "")
    return len(mantissa.lstrip("0"))


def _decimals(token):
    mantissa, _, exponent = token.lower().partition("e")
    return (len(mantissa.split(".")[1]) if "." in mantissa else 0) - (int(exponent) if exponent else 0)


def _scalars(ref):
    """The real numbers an answer is made of (lists and sets of integers are looked for as lists)."""
    if isinstance(ref, (bool, np.bool_, set, list)):
        return []
    if isinstance(ref, tuple):
        return [x for part in ref for x in _scalars(part)]
    z = complex(ref)
    return [x for x in (z.real, z.imag) if x != 0]


def numbers_shown(value, texts, min_significant=3, ratio=False):
    """The printed numbers of ``texts`` that show ``value`` (or -value; for a ratio also value - 1)."""
    targets = [abs(value)] + ([abs(value - 1)] if ratio and abs(value - 1) > 1e-3 else [])
    found = []
    for cell, text in texts:
        for token in NUMBER.findall(text):
            if _significant(token) < min_significant:
                continue
            x = abs(float(token.replace("\u2212", "-")))
            tol = 0.5000001 * 10.0 ** -_decimals(token)
            if any(abs(x - t) <= tol for t in targets):
                found.append((cell, token))
    return found


def lists_shown(ref, texts):
    if not isinstance(ref, list):
        return []
    pattern = re.compile(r"[\[(]\s*" + r"\s*,\s*".join(str(v) for v in sorted(ref)) + r"\s*,?\s*[\])]")
    return [(cell, m.group()) for cell, text in texts for m in pattern.finditer(text)]


def _keys():
    from rowcouple.teaching.exercises import exercise_keys
    return exercise_keys()


@pytest.mark.parametrize("key", _keys())
def test_no_stored_output_shows_the_answer(key):
    from rowcouple.teaching.exercises import _EXERCISES, _reference
    texts = stored_outputs(_notebook(key[:2]))
    for name, ref in zip(_EXERCISES[key].names, _reference(key)):
        shown = [hit for v in _scalars(ref) for hit in numbers_shown(v, texts, ratio="ratio" in name)]
        shown += lists_shown(ref, texts)
        assert not shown, f"exercise {key}: the stored outputs show its answer {ref!r} at (cell, text) {shown}"


def test_notebook_11_outputs_do_not_show_its_answers():
    """Exercise 1 asks for one row of the scan that the notebook's table leaves out; exercise 2
    for two phases that no cell prints."""
    from rowcouple.coupling.reference_points import ReferencePoints
    from rowcouple.flow.configurations import I_ROTOR, configuration_I
    from rowcouple.flow.kinematics import wave_kinematics
    nb = _notebook("11")
    texts = stored_outputs(nb)
    code = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    slots = re.search(r"check_scan_row\(.*slots=(\[[^\]]*\])", code).group(1)
    label = ReferencePoints(**{s: "TE" for s in json.loads(slots.replace("'", '"'))}).label
    row = re.compile(re.escape(label) + r"(?![,\w])")              # not the start of a longer label
    assert not [c for c, t in texts if row.search(t)], f"the stored scan table shows the row {label!r}"
    rotor = configuration_I()[I_ROTOR]
    kin = wave_kinematics(configuration_I(), I_ROTOR, 1.0, ibpa_deg_j=90.0)
    for v in (np.degrees(float(np.ravel(kin.m)[0]) * rotor.chord * np.sin(rotor.stagger)),
              np.degrees(float(np.real(np.ravel(kin.k_down)[0])) * rotor.chord * np.cos(rotor.stagger))):
        assert not numbers_shown(v, texts), f"notebook 11 prints the phase {v:.2f} of exercise 2"


def test_the_detector_finds_a_printed_answer():
    texts = [(0, "m = 2.1991 per chord\n  stator 1   2.3236   84.00\nL = 4.19e-04, cut on: [1, 2, 3]")]
    assert numbers_shown(2.323591, texts) and numbers_shown(-83.9999, texts)
    assert numbers_shown(0.000419, texts) and not numbers_shown(0.0419, texts)
    assert numbers_shown(1.021991, [(0, "change +0.0220")], ratio=True)  # a ratio shown as its distance from 1
    assert lists_shown([3, 1, 2], texts) and not lists_shown([1, 2], texts)
    assert not numbers_shown(84.0, [(0, "84")])                         # two digits are no evidence


def test_exercises_differ_and_cannot_be_guessed():
    """No True/False answers; no two exercises with the same answer or the same hint."""
    from rowcouple.teaching import exercises
    seen, hints = {}, {}
    for key in _keys():
        ex = exercises._EXERCISES[key]
        assert ex.kind != "bools", f"{key}: a True/False answer can be guessed"
        ref = repr(exercises._reference(key))
        assert ref not in seen, f"exercises {seen.get(ref)} and {key} have the same answer"
        assert ex.hint not in hints, f"exercises {hints.get(ex.hint)} and {key} have the same hint"
        seen[ref], hints[ex.hint] = key, key
    for key in _keys():
        for other in _keys():
            if key < other and key[:2] != other[:2]:
                assert _EXERCISE_TEXT(key) != _EXERCISE_TEXT(other)


def _EXERCISE_TEXT(key):
    nb = _notebook(key[:2])
    heads = [c for c in nb["cells"] if c["cell_type"] == "markdown" and "### Exercise" in "".join(c["source"])]
    k = int(key[3:]) - 1
    return "".join(heads[k]["source"]).split("\n", 1)[-1] if k < len(heads) else ""


def test_no_public_function_returns_an_answer():
    import rowcouple as rc
    from rowcouple.teaching import exercises
    assert not hasattr(exercises, "exercise_reference") and "exercise_reference" not in dir(rc)
    assert all(not name.startswith("_") for name in exercises.__all__)
    assert "_reference" not in exercises.__all__


def _wrong(ref):
    if isinstance(ref, set):
        return set(list(ref)[1:]) | {(9, 9)}
    if isinstance(ref, list):
        return ref + [99]
    if isinstance(ref, tuple):
        return tuple(-np.asarray(ref))
    return -ref


@pytest.mark.parametrize("key", _keys())
def test_the_checker_marks_without_revealing(key, capsys):
    """The reference passes; a wrong answer gets 'Not yet.' and no digits of the reference; no
    answer gets the hint."""
    from rowcouple.teaching.exercises import _reference, check_exercise
    refs = _reference(key)
    assert check_exercise(key, *refs)
    capsys.readouterr()
    assert not check_exercise(key, *[_wrong(r) for r in refs])
    out = capsys.readouterr().out
    assert out.startswith("Not yet."), out
    for value in [v for r in refs for v in _scalars(r)]:
        digits = f"{abs(value):.4g}".replace("e", "")[:5]
        assert len(digits.strip("0.")) < 2 or digits not in out, f"{key}: the message shows {digits}: {out}"
    assert not check_exercise(key, *[None] * len(refs))
    assert capsys.readouterr().out.startswith("Not answered yet. Hint:")
