"""Bad values are refused cleanly: the expression parser and every ``netsynth vehicle`` command.

Each CLI case runs the real command (typer's CliRunner, as tests/test_vehicle_cli.py does) and
checks the exit code (3 invalid input, 8 a size or time budget), that the message names the
value given, that no traceback escaped and that nothing was printed on stdout. The inputs are
refused before any work, so every case returns at once (nothing here asserts a time). Library
cases check the same refusals where a library user meets them, with ``pytest.raises(match=)``,
and that the faster algorithms behind the budgets decide exactly as the ones they replace.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import sympy
from typer.testing import CliRunner

from cli import exit_codes
from cli.main import app
from netsynth import Damper, ParseError, parse_network, s
from netsynth.errors import BudgetExceededError, InvalidValueError
from netsynth.parsing import MAX_NUMBER_BITS, parse_expression

runner = CliRunner()

INVALID, BUDGET = exit_codes.INVALID_INPUT, exit_codes.BUDGET
BIG = "1e400^3*1e400^3*1e400^3*1e400^3"  # 1e4800: past Python's 4300-digit str() limit


def invoke(args: list[str]):
    res = runner.invoke(app, args)
    stderr = res.stderr or ""
    assert "Traceback" not in stderr and "Traceback" not in res.stdout, stderr
    if res.exception is not None:  # CliRunner keeps an escaped exception here
        assert isinstance(res.exception, SystemExit), repr(res.exception)
    return res, stderr


# --- the expression parser through `netsynth check` and `netsynth immittance` --------------------

PARSER_CASES = [
    # (text, what the first line of the message must contain)
    (BIG, "'1e400^3*1e400^3' needs exact numbers beyond 2^4096"),
    ("1e999999999", "number 1e999999999 has a decimal exponent beyond"),
    ("9^9^9^9", "unexpected '^'"),  # ^ does not chain: nothing is computed
    ("10^10^10", "unexpected '^'"),
    ("(10^400)^3", "exponent 400 beyond"),
    ("(3^64)^64", "'(3^64)^64' needs exact numbers"),
    ("(1e400*s + 1)^4", "the power '(1e400*s + 1)^4' needs exact numbers"),
    ("1e400^3/(s + 1e-400^3)", "the quotient"),
    ("(" * 10_000 + "1" + ")" * 10_000, "text of 20001 characters is longer than 20000"),
    ("(" * 150 + "1" + ")" * 150, "nesting deeper than 100"),
    ("1" * 1_000_000, "text of 1000000 characters"),
    ("1\x002", r"unexpected character '\x00'"),
    ("\u0661\u0662", "unexpected character '\u0661'"),
    ("1_000", "unexpected '_000' right after the number '1'"),
    ("0x10", "unexpected 'x10' right after the number '0'"),
    ("1e", "unexpected 'e' right after the number '1'"),
    ("inf", "unknown name 'inf'"),
    ("nan", "unknown name 'nan'"),
    ("", "empty expression"),
    ("1/0", "division by zero"),
]


@pytest.mark.parametrize(("text", "fragment"), PARSER_CASES)
def test_check_refuses_bad_expressions(text: str, fragment: str) -> None:
    res, err = invoke(["check", text])
    assert res.exit_code == INVALID, err
    assert fragment in err.splitlines()[0]
    assert res.stdout == ""


def test_check_accepts_what_fits_the_budget() -> None:
    res, err = invoke(["check", "1/1e-400"])  # 1e400 exactly: 1329 bits
    assert res.exit_code == exit_codes.OK, err
    assert "1e400" in res.stdout
    res, err = invoke(["check", "--", "--1"])  # two unary minus signs: the number 1
    assert res.exit_code == exit_codes.OK, err


NETWORK_CASES = [
    (f"damper({BIG})", "'1e400^3*1e400^3' needs exact numbers"),
    ("damper(1e400^3) + damper(1e400^3 + 1)", "damper(1e400^3 + 1): the network's values"),
    ("transformer(1e300*1e300*1e300*1e200, damper(1))", "transformer(1e300*1e300*1e300*1e200)"),
    ("R(1e1300)", "number 1e1300 has a decimal exponent"),
    ("damper(0x10)", "unexpected 'x10' right after the number '0'"),
    ("damper(1_000)", "unexpected '_000'"),
    ("damper(nan)", "unknown name 'nan'"),
    ("spring(-1)", "element values must be positive, got -1"),
]


@pytest.mark.parametrize(("text", "fragment"), NETWORK_CASES)
def test_immittance_refuses_bad_network_values(text: str, fragment: str) -> None:
    res, err = invoke(["immittance", text])
    assert res.exit_code == INVALID, err
    assert fragment in err.splitlines()[0]
    assert res.stdout == ""


# --- every netsynth vehicle command ---------------------------------------------------------------

VEHICLE_CASES = [
    # rms
    (["rms", "--speed", "nan"], INVALID, "--speed must be a finite number > 0 m/s, got 'nan'"),
    (["rms", "--speed", "inf"], INVALID, "got 'inf'"),
    (["rms", "--speed", "-1"], INVALID, "--speed must be a finite number > 0 m/s, got '-1'"),
    (["rms", "--speed", "0"], INVALID, "got '0'"),
    (["rms", "--speed", "fast"], INVALID, "--speed must be a finite number > 0 m/s, got 'fast'"),
    (["rms", "--speed", "2_0"], INVALID, "got '2_0': not a number"),
    (["rms", "--speed", "\u0662\u0660"], INVALID, "--speed"),
    (["rms", "--road-class", ""], INVALID, "--road-class: unknown ISO 8608 road class ''"),
    (["rms", "--road-class", "Z"], INVALID, "expected one of A, B, C, D, E, F, G, H"),
    (["rms", "--road-gd", "nan"], INVALID, "--road-gd must be a finite number > 0 m^3, got 'nan'"),
    (["rms", "--road-gd", "-1e-4"], INVALID, "got '-1e-4'"),
    (["rms", "--cutoff", "-0.01"], INVALID, "--cutoff must be a finite number >= 0 cycles/m"),
    (["rms", "--cutoff", "inf"], INVALID, "--cutoff"),
    (["rms", "--convention", ""], INVALID, "--convention: unknown road convention ''"),
    (["rms", "--method", ""], INVALID, "--method: unknown RMS method ''"),
    (["rms", "--model", ""], INVALID, "--model must be half or quarter, got ''"),
    (["rms", "--device", ""], INVALID, "--device is empty"),
    (["rms", "--device", "1e400"], INVALID, "--device '1e400' is beyond the floating-point range"),
    (["rms", "--device", "nan"], INVALID, "--device 'nan' is neither network notation"),
    (["rms", "--device", "-5"], INVALID, "got -5.0"),
    (["rms", "--device", BIG], INVALID, "'1e400^3*1e400^3' needs exact numbers"),
    (["rms", "--device", f"damper({BIG})"], INVALID, "'1e400^3*1e400^3' needs exact numbers"),
    (["rms", "--device", "damper(0)"], INVALID, "element values must be positive, got 0"),
    (["rms", "--device", "1e308"], INVALID, "damper coefficient must be at most 1e+09 N s/m"),
    (["rms", "--strut", "1_000"], INVALID, "--strut '1_000'"),
    (["rms", "--set", "ms=nan"], INVALID, "--set ms: 'nan' is not a number"),
    (["rms", "--set", "ms=-1"], INVALID, "half-car parameter ms must be a finite number > 0 kg"),
    (["rms", "--set", "kf=0"], INVALID, "kf must be a finite number > 0 N/m, got 0.0"),
    (["rms", "--model", "quarter", "--set", "kt=inf"], INVALID, "--set kt: 'inf'"),
    # simulate
    (
        ["simulate", "--seed", "-1"],
        INVALID,
        "--seed must be an integer >= 0 (a numpy seed), got -1",
    ),
    (
        ["simulate", "--seed", "one"],
        INVALID,
        "--seed must be an integer >= 0 (a numpy seed), got 'one'",
    ),
    (["simulate", "--seed", "1.5"], INVALID, "got '1.5'"),
    (["simulate", "--duration", "nan"], INVALID, "--duration must be a finite number > 0 s"),
    (["simulate", "--duration", "-10"], INVALID, "got '-10'"),
    (["simulate", "--dt", "0"], INVALID, "--dt must be a finite number > 0 s, got '0'"),
    (["simulate", "--max-steps", "1"], INVALID, "--max-steps must be an integer >= 2, got 1"),
    (["simulate", "--duration", "1e9"], BUDGET, "beyond the budget of 2000000 steps"),
    (["simulate", "--dt", "1e-12"], BUDGET, "raise --max-steps"),
    (["simulate", "--duration", "10", "--max-steps", "5000"], BUDGET, "budget of 5000 steps"),
    (["simulate", "--plot", ""], INVALID, "--plot: the file name is empty"),
    # bump
    (["bump", "--height", "-0.1"], INVALID, "--height must be a finite number > 0 m, got '-0.1'"),
    (["bump", "--height", "nan"], INVALID, "--height"),
    (["bump", "--length", "0"], INVALID, "--length must be a finite number > 0 m, got '0'"),
    (["bump", "--dt", "-1e-3"], INVALID, "--dt must be a finite number > 0 s, got '-1e-3'"),
    (["bump", "--speed", "1e-320"], INVALID, "must be between 0.001 and 1000 m/s"),
    (["bump", "--max-steps", "100"], BUDGET, "budget of 100 steps"),
    # paper
    (["paper", "--seed", "-1"], INVALID, "--seed must be an integer >= 0 (a numpy seed), got -1"),
    (["paper", "--passive-damping", "nan"], INVALID, "--passive-damping must be a finite number"),
    (["paper", "--passive-damping", "0"], INVALID, "got '0'"),
    # optimise
    (["optimise", "--pop", "3"], INVALID, "--pop must be an integer >= 4, got 3"),
    (["optimise", "--pop", "many"], INVALID, "--pop must be an integer >= 4, got 'many'"),
    (["optimise", "--pop", "100000000"], BUDGET, "pop 100000000 x gens 30 = 3000000000"),
    (["optimise", "--gens", "100000000"], BUDGET, "raise --max-evaluations"),
    (["optimise", "--gens", "0"], INVALID, "--gens must be an integer >= 1, got 0"),
    (
        ["optimise", "--seed", "-1"],
        INVALID,
        "--seed must be an integer >= 0 (a numpy seed), got -1",
    ),
    (["optimise", "--crossover", "2"], INVALID, "--crossover must be a probability in [0, 1]"),
    (["optimise", "--crossover", "nan"], INVALID, "got 'nan'"),
    (["optimise", "--mutation", "-0.5"], INVALID, "--mutation must be a probability in [0, 1]"),
    (["optimise", "--speed", "inf"], INVALID, "--speed must be a finite number > 0 m/s"),
    (["optimise", "--motor-constant", "0"], INVALID, "--motor-constant must be a finite number"),
    (["optimise", "--passive-damping", "-1"], INVALID, "--passive-damping must be a finite"),
    (["optimise", "--max-seconds", "0"], INVALID, "--max-seconds must be a finite number > 0 s"),
    (["optimise", "--max-seconds", "nan"], INVALID, "got 'nan'"),
    (["optimise", "--max-evaluations", "0"], INVALID, "--max-evaluations must be an integer"),
    (["optimise", "--max-memory", "1"], BUDGET, "beyond the memory budget of 1 MiB (--max-memory)"),
    (["optimise", "--case", ""], INVALID, "unknown case ''"),
    (["optimise", "--space", ""], INVALID, "unknown design space ''"),
    (["optimise", "--knee-rule", ""], INVALID, "unknown knee rule ''"),
    # sensitivity (its option checks are in the library)
    (
        ["sensitivity", "--param", "R", "--points", "1"],
        INVALID,
        "--points must be an integer >= 2, got 1",
    ),
    (
        ["sensitivity", "--param", "R", "--R", "nan"],
        INVALID,
        "--R must be a finite number > 0 ohm, got 'nan'",
    ),
]


@pytest.mark.parametrize(
    ("args", "code", "fragment"), VEHICLE_CASES, ids=[" ".join(c[0]) for c in VEHICLE_CASES]
)
def test_vehicle_commands_refuse_bad_values(args: list[str], code: int, fragment: str) -> None:
    res, err = invoke(["vehicle", *args, "--json"] if args[0] != "simulate" else ["vehicle", *args])
    assert res.exit_code == code, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err  # one line: the option, the value, what was expected
    assert fragment in lines[0]
    assert res.stdout == ""


def test_the_number_of_cases_is_what_the_brief_asks() -> None:
    assert len(PARSER_CASES) + len(NETWORK_CASES) + len(VEHICLE_CASES) >= 60


# --- library: the same refusals where a library user meets them -----------------------------------


@pytest.mark.parametrize(
    ("text", "match"),
    [
        (BIG, r"the product '1e400\^3\*1e400\^3' needs exact numbers beyond 2\^4096"),
        ("(1e400*s + 1)^3 * (1e400*s + 1)", "the product"),
        # the common denominator's constant term is 49! 10^1470, about 2^5090
        ("+".join(f"1/(s+{k}e30)" for k in range(1, 50)), "the sum"),
        ("1" + "0" * 999 + "e400", "needs exact numbers beyond"),  # 1400 digits
        ("12e", "right after the number '12'"),
    ],
)
def test_parse_expression_refuses_numbers_beyond_the_budget(text: str, match: str) -> None:
    with pytest.raises(ParseError, match=match):
        parse_expression(text, variable=s)


def test_budget_is_checked_before_the_number_is_built() -> None:
    err = pytest.raises(ParseError, parse_expression, BIG, variable=s).value
    assert err.position == 7  # the first '*' whose product would pass 2^4096
    # at the limit: 2^4096 is accepted, twice it is not
    assert parse_expression("(2^64)^64", variable=s) == sympy.Integer(2) ** 4096
    assert parse_expression("1/(2^64)^64", variable=s) == sympy.Rational(1, 2**4096)
    with pytest.raises(ParseError, match="the product '\\(2\\^64\\)\\^64\\*2'") as info:
        parse_expression("(2^64)^64*2", variable=s)
    assert info.value.position == 9  # the '*'


def test_a_degree_256_polynomial_with_decimals_fits_the_budget() -> None:
    # 257 coefficients of six decimals: the exact common denominator is 1e6, not 1e6^257
    terms = [f"0.{k:06d}*" + "*".join(["s^64"] * (k // 64) + [f"s^{k % 64}"]) for k in range(257)]
    expr = parse_expression("+".join(terms), variable=s)
    assert sympy.Poly(expr, s).degree() == 256


def test_network_budget_counts_every_value() -> None:
    assert str(parse_network("damper(1e400^3)")) == "damper(1e1200)"
    with pytest.raises(ParseError, match=f"beyond 2\\^{MAX_NUMBER_BITS} in its immittance"):
        parse_network("damper(1e400^3) | spring(1e400^3 + 7)")


@pytest.mark.parametrize("value", [10**1300, sympy.Rational(1, 10**1300), sympy.Integer(3) ** 3000])
def test_element_values_beyond_the_budget_are_refused(value) -> None:
    with pytest.raises(
        InvalidValueError, match="damper value must be a number of at most 2\\^4096"
    ):
        Damper(value)


def test_road_and_simulate_refuse_seeds_and_sizes() -> None:
    from vehicle import Road, half_car, simulate

    with pytest.raises(
        InvalidValueError, match="seed must be an integer >= 0 \\(a numpy seed\\), got -1"
    ):
        Road().realise(10.0, 0.1, -1)
    with pytest.raises(BudgetExceededError, match="beyond the budget of 1000 \\(max_samples"):
        Road().realise(1000.0, 0.1, 1, max_samples=1000)
    car = half_car(1000.0)
    with pytest.raises(InvalidValueError, match="seed must be an integer >= 0"):
        simulate(car, Road(), 20.0, duration=1.0, seed=-3)
    with pytest.raises(BudgetExceededError, match="beyond the budget of 100 steps"):
        simulate(car, Road(), 20.0, duration=1.0, seed=1, max_steps=100)
    with pytest.raises(InvalidValueError, match="shorter than one time step"):
        simulate(car, Road(), 20.0, duration=1e-6, seed=1)


def test_paper_reproduction_refuses_a_negative_seed_before_any_work() -> None:
    from vehicle.paper import reproduce

    with pytest.raises(InvalidValueError, match="seed must be an integer >= 0"):
        reproduce(seed=-1)


def test_rms_refuses_a_model_that_overflows() -> None:
    from vehicle import AdmittanceBatch, Road, half_car, rms

    with pytest.raises(InvalidValueError, match="damper coefficient must be at most"):
        rms(half_car(1e308), Road(), 20.0)  # a number is refused by name before any model
    # coefficient arrays go straight to the model: its overflow is refused, or marked
    huge = AdmittanceBatch(np.array([[1e308], [1000.0]]), np.ones((2, 1)))
    with pytest.raises(InvalidValueError, match="overflows floating point"):
        rms(half_car(huge), Road(), 20.0)
    r = rms(half_car(huge), Road(), 20.0, on_unstable="inf")
    assert math.isinf(r.body_acc[0]) and math.isfinite(r.body_acc[1])


# --- optimise: budgets, progress, stopping ----------------------------------------------------


def test_optimise_budgets_are_refused_before_any_work() -> None:
    from vehicle.optimise import BYTES_PER_DESIGN, memory_estimate, optimise

    with pytest.raises(BudgetExceededError, match=r"pop 100 x gens 10001 = 1000100 evaluations"):
        optimise(pop=100, gens=10_001)
    with pytest.raises(BudgetExceededError, match="beyond the memory budget of 100 MiB"):
        optimise(pop=10**5, gens=2, max_memory=100 * 2**20)
    assert memory_estimate(1000) - memory_estimate(0) == 1000 * BYTES_PER_DESIGN
    with pytest.raises(InvalidValueError, match="max_seconds must be a finite number > 0 s"):
        optimise(pop=8, gens=2, max_seconds=-1)
    with pytest.raises(InvalidValueError, match="progress must be a bool or a callable"):
        optimise(pop=8, gens=2, progress="yes")  # type: ignore[arg-type]


def test_optimise_reports_each_generation_and_stops_on_its_time_budget() -> None:
    from vehicle.optimise import OptimisationProgress, optimise

    seen: list[OptimisationProgress] = []
    r = optimise(pop=8, gens=4, seed=3, progress=seen.append, synthesis_method=None)
    assert [p.generation for p in seen] == [1, 2, 3, 4]
    assert [p.evaluations for p in seen] == [8, 16, 24, 32]
    assert all(p.generations == 4 and p.best_body_acc > 0 for p in seen)
    assert "generation 4/4: 32 evaluations" in seen[-1].line()
    assert r.stopped is None and r.generations_run == 4
    short = optimise(pop=8, gens=50, seed=3, max_seconds=1e-9, synthesis_method=None)
    assert short.stopped == "max_seconds" and short.generations_run == 1
    assert short.evaluations == 8 and "stopped after 1 of 50 generations" in short.notes[0]
    assert short.to_dict()["stopped"] == "max_seconds"


def test_optimise_keeps_the_population_when_interrupted() -> None:
    from vehicle.optimise import optimise

    def interrupt(info) -> None:
        if info.generation == 3:
            raise KeyboardInterrupt

    r = optimise(pop=8, gens=20, seed=5, progress=interrupt, synthesis_method=None)
    assert r.stopped == "interrupted" and r.generations_run == 3 and r.evaluations == 24
    assert r.n_front >= 1 and np.all(np.isfinite(r.F))


def test_cli_prints_what_it_kept_and_exits_130_on_ctrl_c(monkeypatch) -> None:
    import vehicle.optimise as opt

    def update(self, info) -> None:
        if info.generation == 2:
            raise KeyboardInterrupt

    monkeypatch.setattr(opt._Reporter, "update", update)
    res = runner.invoke(
        app, ["vehicle", "optimise", "--pop", "8", "--gens", "9", "--json", "--progress"]
    )
    assert res.exit_code == exit_codes.INTERRUPTED, res.stderr
    data = json.loads(res.stdout)
    assert data["stopped"] == "interrupted" and data["generations_run"] == 2
    assert "stopped after 2 of 9 generations (Ctrl-C)" in res.stderr


def test_cli_max_seconds_stops_and_says_so() -> None:
    res = runner.invoke(
        app,
        ["vehicle", "optimise", "--pop", "8", "--gens", "40", "--max-seconds", "1e-9", "--json"],
    )
    assert res.exit_code == exit_codes.OK, res.stderr
    data = json.loads(res.stdout)
    assert data["stopped"] == "max_seconds" and data["generations_run"] == 1
    assert "--max-seconds reached" in res.stderr and "--max-seconds = 1e-09 s" in data["notes"][0]


def test_progress_lines_go_to_stderr_only() -> None:
    res = runner.invoke(
        app, ["vehicle", "optimise", "--pop", "8", "--gens", "3", "--progress", "--json"]
    )
    assert res.exit_code == exit_codes.OK, res.stderr
    lines = [ln for ln in res.stderr.splitlines() if "NSGA-II generation" in ln]
    assert len(lines) == 3 and lines[-1].endswith("s") and "3/3" in lines[-1]
    json.loads(res.stdout)  # stdout is the JSON document alone


def test_sorted_duplicate_elimination_decides_as_pymoos() -> None:
    from pymoo.core.duplicate import DefaultDuplicateElimination
    from pymoo.core.population import Population

    from vehicle.optimise import near_duplicates

    ref = DefaultDuplicateElimination()  # epsilon 1e-16, all-pairs distances
    rng = np.random.default_rng(0)
    for trial in range(150):
        n, m, d = int(rng.integers(1, 40)), int(rng.integers(1, 40)), int(rng.integers(1, 5))
        if trial % 3 == 0:  # exact copies, values closer than 1e-16 and tiny values
            X = rng.choice([0.0, 1.0, 1e-20, -1e-20, 2e-17, 0.5], size=(n, d))
        else:
            X = np.round(rng.normal(size=(n, d)), int(rng.integers(0, 3)))
        if trial % 5 == 0:
            X[int(rng.integers(0, n))] = np.nan
        shift = rng.choice([0.0, 0.0, 1e-17, 1e-15], size=(m, 1))
        O = X[rng.integers(0, n, size=m)] + shift
        P, Q = Population.new(X=X), Population.new(X=O)
        assert np.array_equal(ref._do(P, None, np.full(n, False)), near_duplicates(X, None))
        assert np.array_equal(ref._do(P, Q, np.full(n, False)), near_duplicates(X, O))


def test_unique_rows_is_numpy_unique_by_rows() -> None:
    """unique_rows replaces numpy.unique(axis=0), whose structured-dtype comparison turns a
    Ctrl-C's KeyboardInterrupt into a TypeError (issue 16: a Ctrl-C in `search run` exited 1)."""
    from vehicle.design.pareto import unique_rows

    rng = np.random.default_rng(2)
    for trial in range(300):
        n, d = int(rng.integers(1, 50)), int(rng.integers(1, 5))
        Y = rng.choice([0.0, -0.0, 1.0, -1.0, 0.5, 1e-300], size=(n, d))
        if trial % 2:
            Y = np.round(rng.normal(size=(n, d)), int(rng.integers(0, 2)))
        U, first, inverse = unique_rows(Y)
        U2, first2, inverse2 = np.unique(Y, axis=0, return_index=True, return_inverse=True)
        assert np.array_equal(U, U2)
        assert np.array_equal(first, first2)
        assert np.array_equal(inverse, inverse2.reshape(-1))
        assert np.array_equal(U[inverse], Y)
    assert unique_rows(np.zeros((0, 3)))[0].shape == (0, 3)


def _unique_with_axis(source: str) -> list[int]:
    """Lines of the calls ``np.unique(..., axis=...)`` / ``numpy.unique(..., axis=...)`` in
    ``source`` (read from its syntax tree, so an ``axis=`` of another call inside the arguments
    does not count)."""
    import ast

    return [
        node.lineno
        for node in ast.walk(ast.parse(source))
        if isinstance(node, ast.Call)
        and isinstance(node.func, ast.Attribute)
        and node.func.attr == "unique"
        and isinstance(node.func.value, ast.Name)
        and node.func.value.id in ("np", "numpy")
        and any(k.arg == "axis" for k in node.keywords)
    ]


def test_no_row_unique_through_structured_dtypes() -> None:
    """numpy.unique(..., axis=...) compares rows as a structured dtype and turns any exception
    in that comparison, KeyboardInterrupt included, into TypeError; the package uses
    unique_rows instead."""
    from pathlib import Path

    assert _unique_with_axis("a = np.unique(\n  Y, axis=0)\nb = np.unique(np.any(M, axis=0))") == [
        1
    ]
    root = Path(__file__).resolve().parents[1]
    found = [
        f"{path.relative_to(root)}:{line}"
        for package in ("netsynth", "vehicle", "cli")
        for path in sorted((root / package).rglob("*.py"))
        for line in _unique_with_axis(path.read_text())
    ]
    assert not found, found


def test_fast_front_equals_all_pairs_dominance() -> None:
    from vehicle.optimise import _non_dominated

    def pairs(F: np.ndarray) -> np.ndarray:
        le = np.all(F[:, None, :] <= F[None, :, :], axis=2)
        lt = np.any(F[:, None, :] < F[None, :, :], axis=2)
        return ~np.any(le & lt, axis=0)

    rng = np.random.default_rng(1)
    for trial in range(200):
        n = int(rng.integers(1, 60))
        F = rng.integers(0, 6, size=(n, 2)).astype(float) if trial % 2 else rng.normal(size=(n, 2))
        assert np.array_equal(_non_dominated(F), pairs(F))
        F3 = rng.integers(0, 4, size=(n, 3)).astype(float)
        assert np.array_equal(_non_dominated(F3, chunk=7), pairs(F3))


def test_chunked_evaluation_gives_the_same_run(monkeypatch) -> None:
    import vehicle.optimise as opt

    whole = opt.optimise(pop=12, gens=3, seed=4, synthesis_method=None)
    monkeypatch.setattr(opt, "EVALUATION_CHUNK", 5)
    chunked = opt.optimise(pop=12, gens=3, seed=4, synthesis_method=None)
    assert np.array_equal(whole.X, chunked.X) and np.array_equal(whole.F, chunked.F)


# --- sensitivity: chunks and budget ---------------------------------------------------------------


def test_element_sweep_budget_and_chunks(monkeypatch) -> None:
    import vehicle.sensitivity as sens

    with pytest.raises(
        BudgetExceededError, match="100000000 sweep points exceed the budget of 1000000"
    ):
        sens.element_sweep("R", points=100_000_000)
    with pytest.raises(BudgetExceededError, match="50 sweep values exceed the budget of 10 points"):
        sens.element_sweep("R", np.linspace(1, 50, 50), max_points=10)
    with pytest.raises(InvalidValueError, match="points must be an integer >= 2, got 1"):
        sens.element_sweep("R", points=1)
    whole = sens.element_sweep("L", points=9, span=(0.3, 2.8))
    done: list[tuple[int, int]] = []
    monkeypatch.setattr(sens, "SWEEP_CHUNK", 4)
    chunked = sens.element_sweep(
        "L", points=9, span=(0.3, 2.8), progress=lambda a, b: done.append((a, b))
    )
    assert done == [(4, 10), (8, 10), (10, 10)]  # nine points and the design itself
    for name in whole.indices:
        assert np.array_equal(whole.indices[name], chunked.indices[name])


def test_simulate_reports_progress_in_blocks_with_the_same_result(monkeypatch) -> None:
    import vehicle.response as resp
    from vehicle import Road, half_car

    car = half_car(1000.0)
    plain = resp.simulate(car, Road(), 20.0, duration=1.0, seed=2)
    monkeypatch.setattr(resp, "PROGRESS_STEPS", 300)
    seen: list[tuple[int, int]] = []
    blocks = resp.simulate(
        car, Road(), 20.0, duration=1.0, seed=2, progress=lambda a, b: seen.append((a, b))
    )
    total = plain.t.size - 1
    assert seen == [(300, total), (600, total), (900, total), (total, total)]
    for name in car.output_names:
        assert np.array_equal(plain.outputs[name], blocks.outputs[name])


def test_simulate_cli_reports_long_runs_on_stderr(monkeypatch) -> None:
    import vehicle.response as resp

    monkeypatch.setattr(resp, "PROGRESS_STEPS", 400)
    res = runner.invoke(app, ["vehicle", "simulate", "--duration", "1", "--json"])
    assert res.exit_code == exit_codes.OK, res.stderr
    assert "simulate: 400/" in res.stderr and "(100%)" in res.stderr
    json.loads(res.stdout)
