"""Hostile and huge input: refused at once, naming the parameter; errors that survive pickling.

The probes of issue 23: 1e5 IBPAs in ``linsub_table`` ran 21.6 s and died of numpy's
MemoryError, ``n_points=640`` asked for 3.3 GB, ``coupled_sweep`` with 1e5 IBPAs or
``modes=2000`` and ``peak_ratio_vs_gap`` with 1e5 gaps ran for minutes; a complex IBPA
array lost its imaginary part, string and boolean arrays were accepted, ``ibpa_deg=1e300``
and object arrays raised errors that did not name the parameter; ``--jobs
99999999999999999999`` and ``demo --allow-large --reduced-frequency 1e6`` ended in
tracebacks.
"""

from __future__ import annotations

import importlib
import inspect
import pickle
import pkgutil
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import rowcouple
from rowcouple import cli
from rowcouple.base import budget, checks
from rowcouple.base.errors import BudgetError, DomainError, InputTypeError
from rowcouple.coupling.sweep import couple_sweep
from rowcouple.flow.configurations import configuration_I
from rowcouple.flow.kinematics import reduce_ibpa_deg
from rowcouple.isolated.cascade import FlatPlateCascade
from rowcouple.isolated.linsub import linsub_table
from rowcouple.response.forced import peak_ratio_vs_gap
from rowcouple.response.stability import coupled_sweep, coupled_sweeps

from refusals import refused

ROTOR = (1 / 1.4, 60.0, 0.8, 1.0)  # configuration I rotor: s/c, stagger, M, lambda


def _refused(call, limit_s=10.0):
    """A ValueError from ``call`` within ``limit_s`` seconds (:func:`refusals.refused`)."""
    return refused(call, limit_s)


# ------------------------------------------------------------------ the budget
@pytest.mark.parametrize("call, parameter", [
    (lambda: linsub_table(*ROTOR, np.linspace(-170.0, 170.0, 10**5)), "ibpa_deg"),
    (lambda: linsub_table(*ROTOR, np.linspace(-170.0, 170.0, 10**6)), "ibpa_deg"),
    (lambda: linsub_table(*ROTOR, 90.0, n_points=640), "n_points"),
    (lambda: FlatPlateCascade(*ROTOR, 90.0, n_points=640), "n_points"),
    (lambda: coupled_sweep(configuration_I(), 1, 1.0, np.linspace(-170.0, 170.0, 10**5)), "betas"),
    (lambda: coupled_sweep(configuration_I(), 1, 1.0, [90.0], modes=2000), "modes"),
    (lambda: coupled_sweeps([configuration_I(0.3)] * 40_000, 1, 1.0, [90.0]), "systems"),
    (lambda: couple_sweep(configuration_I(), 1, 1.0, np.linspace(-170.0, 170.0, 10**5)), "ibpa_deg"),
    (lambda: peak_ratio_vs_gap(np.linspace(0.05, 1.0, 10**5)), "gaps"),
])
def test_huge_work_is_refused_at_once_naming_parameter_estimate_and_limit(call, parameter):
    exc = _refused(call)
    assert isinstance(exc, BudgetError) and isinstance(exc, DomainError)
    assert exc.parameter == parameter and str(exc).startswith(parameter)
    assert exc.estimate > exc.limit and exc.resource in ("time", "memory")
    assert "allow_large" in str(exc)
    assert (f"{exc.limit:g} s" if exc.resource == "time" else "GiB") in str(exc)


def test_allow_large_lifts_the_budget_but_not_the_machines_memory(monkeypatch):
    exc = _refused(lambda: linsub_table(*ROTOR, 90.0, n_points=640, allow_large=True)
                   if budget.memory_available() < 7e9 else
                   (monkeypatch.setattr(budget, "memory_available", lambda: 4e9),
                    linsub_table(*ROTOR, 90.0, n_points=640, allow_large=True)))
    assert exc.resource == "memory" and "even with allow_large=True" in str(exc)
    # the time budget is lifted: the estimate is only checked against the memory
    budget.check_budget("betas", 10**6, seconds=1e4, nbytes=1e6, allow_large=True)
    with budget.lifted():
        budget.check_budget("betas", 10**6, seconds=1e4, nbytes=1e6)
        with pytest.raises(BudgetError, match="cannot be computed here"):
            budget.check_budget("betas", 10**6, seconds=1.0, nbytes=1e30)
    with pytest.raises(BudgetError):
        budget.check_budget("betas", 10**6, seconds=1e4, nbytes=1e6)


def test_the_cli_names_the_option_for_a_computation_that_cannot_fit(capsys):
    assert cli.main(["demo", "--allow-large", "--reduced-frequency", "1e6"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("rowcouple: error: --reduced-frequency: ")
    assert "even with --allow-large" in err


def test_a_long_table_is_chunked_to_the_same_numbers(monkeypatch):
    betas = np.linspace(-170.0, 170.0, 11) + 0.123
    whole = linsub_table(*ROTOR, betas)
    one_bytes = budget.ibpa_cost(24, 11)[1]
    monkeypatch.setattr(budget, "CHUNK_BYTES", 3.5 * one_bytes)
    assert len(budget.chunks(11, one_bytes)) == 4
    chunked = linsub_table(*ROTOR, betas)
    np.testing.assert_allclose(chunked, whole, rtol=1e-13, atol=1e-15)
    assert chunked.shape == (11, 5, 5)


def test_ordinary_work_is_inside_the_budget():
    # the README's and the notebooks' sizes: hundreds of IBPAs, a full default cascade
    assert budget.table_cost(2000, 24, 11)[0] < budget.MAX_SECONDS
    assert budget.sweep_cost(181)[0] < budget.MAX_SECONDS
    assert budget.sweep_cost(9, modes=2)[0] < budget.MAX_SECONDS
    assert budget.sweep_cost(72, n_systems=51)[0] < budget.MAX_SECONDS  # notebook 06's Fig. 6 gap study
    assert budget.gap_cost(21, modes=3)[0] < budget.MAX_SECONDS          # notebook 12's Fig. 10 at K = 3
    assert budget.cascade_cost(320, 236)[1] < budget.MAX_BYTES  # the documented largest default case


@given(n=st.integers(0, 3000), each=st.floats(1.0, 1e9), limit=st.floats(1.0, 1e10))
def test_chunks_cover_the_range_once_in_order_within_the_limit(n, each, limit):
    parts = budget.chunks(n, each, limit)
    assert [i for s in parts for i in range(s.start, s.stop)] == list(range(n))
    assert all(s.stop - s.start == 1 or (s.stop - s.start) * each <= limit for s in parts)


@given(seconds=st.floats(0, 1e6), nbytes=st.floats(0, 1e12), shrink=st.floats(0, 1))
def test_a_smaller_computation_is_never_refused_where_a_larger_one_passes(seconds, nbytes, shrink):
    try:
        budget.check_budget("x", 1, seconds=seconds, nbytes=nbytes)
    except BudgetError as exc:
        assert exc.estimate > exc.limit
        return
    budget.check_budget("x", 1, seconds=seconds * shrink, nbytes=nbytes * shrink)


# ---------------------------------------------------------------- no coercion
BAD_ARRAYS = {
    "complex": np.array([90.0 + 1.0j, 80.0]),
    "string": np.array(["90", "80"]),
    "boolean": np.array([True, False]),
    "object": np.array([90.0, None], dtype=object),
    "object bool": np.array([90.0, True], dtype=object),
}


@pytest.mark.parametrize("kind", BAD_ARRAYS)
@pytest.mark.parametrize("call, parameter", [
    (lambda a: linsub_table(*ROTOR, a), "ibpa_deg"),
    (lambda a: FlatPlateCascade.batch(*ROTOR, a), "ibpa_deg"),
    (lambda a: coupled_sweep(configuration_I(), 1, 1.0, a), "betas"),
    (lambda a: peak_ratio_vs_gap(np.abs(a) if a.dtype.kind == "c" else a), "gaps"),
    (lambda a: reduce_ibpa_deg(a), "ibpa_deg"),
])
def test_arrays_are_refused_like_their_scalars_naming_the_parameter(kind, call, parameter):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no ComplexWarning: refused, not converted
        if kind == "complex" and parameter == "gaps":
            array = BAD_ARRAYS[kind] / 100.0  # complex gaps
            exc = _refused(lambda: peak_ratio_vs_gap(array))
        else:
            exc = _refused(lambda: call(BAD_ARRAYS[kind]))
    assert isinstance(exc, InputTypeError) and exc.parameter == parameter
    assert parameter in str(exc)


@given(hnp.arrays(st.sampled_from([np.complex128, np.bool_, np.str_, np.bytes_]), hnp.array_shapes(max_dims=2)))
@settings(max_examples=60)
def test_numeric_array_refuses_every_non_real_dtype(value):
    with pytest.raises(InputTypeError, match="^angle must be"):
        checks.numeric_array("angle", value)


@given(hnp.arrays(np.float64, hnp.array_shapes(max_dims=2), elements=st.floats(-1e6, 1e6)))
def test_numeric_array_keeps_real_arrays_bit_for_bit(value):
    np.testing.assert_array_equal(checks.numeric_array("angle", value), value)


@given(st.floats(-checks.MAX_PHASE_TURNS * 360.0, checks.MAX_PHASE_TURNS * 360.0))
def test_every_supported_phase_reduces_into_the_half_open_interval(beta):
    red, r = (float(np.ravel(x)[0]) for x in reduce_ibpa_deg(beta))
    assert -180.0 < red <= 180.0
    assert abs(red + 360.0 * r - beta) <= 1e-8  # the reduction is exact to far below 1e-7 deg


@given(st.floats(checks.MAX_PHASE_TURNS * 360.0, 1e308, exclude_min=True), st.sampled_from([1.0, -1.0]))
def test_a_phase_beyond_the_supported_turns_is_refused_naming_it(beta, sign):
    exc = _refused(lambda: linsub_table(*ROTOR, sign * beta))
    assert isinstance(exc, DomainError) and exc.parameter == "ibpa_deg" and str(exc).startswith("ibpa_deg")


@pytest.mark.parametrize("name, position", [("space_chord", 0), ("stagger_deg", 1), ("mach", 2),
                                            ("reduced_frequency", 3), ("ibpa_deg", 4)])
@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -1e300, 1e300, "1", True, None, 1j])
def test_every_numeric_error_of_linsub_table_names_its_parameter(name, position, bad):
    args = [*ROTOR, 90.0]
    args[position] = bad
    if name == "stagger_deg" and bad == -1e300:
        args[position] = -90.0
    try:
        linsub_table(*args)
    except ValueError as exc:
        assert name in str(exc), (name, bad, str(exc))
    else:  # only a huge negative... nothing else may pass
        raise AssertionError(f"{name} = {bad!r} accepted")


# -------------------------------------------------------------------- pickling
def _package_exceptions():
    found = {}
    for info in pkgutil.walk_packages(rowcouple.__path__, "rowcouple."):
        if info.name.startswith("rowcouple._moved") or info.name.endswith("__main__"):
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            module = importlib.import_module(info.name)
        for obj in vars(module).values():
            if inspect.isclass(obj) and issubclass(obj, BaseException) and obj.__module__.startswith("rowcouple"):
                found[f"{obj.__module__}.{obj.__qualname__}"] = obj
    return found


EXCEPTIONS = _package_exceptions()


def _instance(cls):
    args, kwargs = [], {}
    for k, p in enumerate(list(inspect.signature(cls.__init__).parameters.values())[1:]):
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD) or p.default is not p.empty:
            if k == 0 and p.kind == p.VAR_POSITIONAL:
                args.append("the message")
            continue
        if p.kind == p.KEYWORD_ONLY:
            kwargs[p.name] = [1.0]
        else:
            args.append("the message" if not args else 2)
    return cls(*args, **kwargs)


def test_the_package_has_its_exception_classes():
    names = {name.rsplit(".", 1)[1] for name in EXCEPTIONS}
    assert {"InputTypeError", "DomainError", "ResonanceError", "BudgetError", "ConvergenceError",
            "CommandError", "Interrupted", "NoWorkers"} <= names


@pytest.mark.parametrize("name", sorted(EXCEPTIONS))
def test_every_exception_class_survives_pickling(name):
    exc = _instance(EXCEPTIONS[name])
    back = pickle.loads(pickle.dumps(exc))
    assert type(back) is type(exc) and back.args == exc.args and str(back) == str(exc)
    assert repr(vars(back)) == repr(vars(exc))


# ------------------------------------------------------------------------ CLI
@pytest.mark.parametrize("argv, words", [
    (["figures", "--jobs", "99999999999999999999"], ["--jobs", "1..64"]),
    (["figures", "--jobs", "1e3"], ["--jobs"]),
    (["figures", "--modes", "99999999999999999999"], ["--modes"]),
    (["figures", "--check"], ["--check"]),
    (["figures", "--no-such-option"], ["no-such-option"]),
    (["demo", "--ibpa", "1e300"], ["--ibpa", "ibpa_deg"]),
    (["demo", "--ibpa", "nan"], ["--ibpa"]),
    (["demo", "--ibpa", "ninety"], ["--ibpa"]),
    (["demo", "--mach", "1.5"], ["--mach"]),
    (["demo", "--mach", "inf"], ["--mach"]),
    (["demo", "--space-chord", "0"], ["--space-chord"]),
    (["demo", "--space-chord", "1e-9"], ["--space-chord"]),
    (["demo", "--stagger", "90"], ["--stagger"]),
    (["demo", "--reduced-frequency", "-1"], ["--reduced-frequency"]),
    (["demo", "--reduced-frequency", "1e6"], ["--reduced-frequency", "--allow-large"]),
    (["demo", "--allow-large", "--reduced-frequency", "1e6"], ["--reduced-frequency", "memory"]),
    (["demo", "--ibpa", "146.35873591537027"], []),  # near the resonance: computes or is refused
    (["nosuchcommand"], ["nosuchcommand"]),
])
def test_every_bad_argument_is_one_line_and_exit_code_2(argv, words, capsys):
    try:
        code = cli.main(argv)
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    if code == 0 and not words:
        return
    assert code == 2, (argv, out, err)
    assert err.count("\n") == 1 and err.startswith("rowcouple"), err
    assert "Traceback" not in err
    for w in words:
        assert w in err, (w, err)
