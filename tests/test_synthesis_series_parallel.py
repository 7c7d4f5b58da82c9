"""The smallest series-parallel network for biquadratic (or lower) targets.

Independent references used here:

* the paper's Table 3 (admittances) and Table 4 (R, L, C) (Shen et al., Machines 14, 285, 2026;
  ``shared/paper/tables.json``), related through the motor constant of ``shared/paper/MODEL.md``;
* closed forms derived by hand for each literature row (the derivation is in the row's comment);
* numeric evaluation of the realised tree with numpy (``Network.impedance_at``), never the
  symbolic arithmetic the method itself uses;
* a brute force written here, independent of ``netsynth.synthesis._sp_catalogue``: every
  series-parallel R, L, C network up to a given size, built as binary trees, fitted numerically
  (scipy least squares in log-parameters from several starts) to the target's frequency response;
* Jiang & Smith (IEEE TAC 56(6), 2011): a biquadratic has a series-parallel realisation with two
  reactive elements iff it is regular.
"""

from __future__ import annotations

import functools
import json
import random
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from netsynth import Capacitor, Damper, Immittance, Inductor, Inerter, Resistor, Spring
from netsynth.errors import InvalidValueError, NotPositiveRealError, NotRealisableError
from netsynth.network import Network, parallel, series
from netsynth.positive_real import check_positive_real
from netsynth.synthesis import synthesize
from netsynth.synthesis.core import DeferredSearch
from netsynth.synthesis.series_parallel import PaperFormFit, fit_paper_form, series_parallel

Q = sympy.Rational
TABLES_PATH = Path(__file__).resolve().parents[2] / "shared" / "paper" / "tables.json"

#: Shen et al. 2026, Table 3 (mechanical admittance coefficients, N s/m) and Table 4 (R, C, L)
TABLE3 = {
    "unconstrained": {"A": 666557950, "B": 6707423125, "C": 1157500, "D": 5758600, "E": 57947500},
    "constrained": {"A": 1462516433, "B": 10536883602, "C": 1561700, "D": 9364900, "E": 67470600},
}
TABLE4 = {
    "unconstrained": {"R_ohm": 14.5, "C_F": 0.014, "L_H": 1.5},
    "constrained": {"R_ohm": 5.8, "C_F": 0.025, "L_H": 1.005},
}
#: MODEL.md: k^2 = R A/C with Table 4's R = 14.5 ohm gives k of about 91.4 N/A
MOTOR_CONSTANT = 91.38
W = 1j * np.logspace(-2, 2, 33) + 0.03  # s-plane points off every pole used here


def paper_y(row: str) -> Immittance:
    r = TABLE3[row]
    return Immittance([r["A"], r["B"], 0], [r["C"], r["D"], r["E"]])


def numeric_match(network: Network, z: Immittance, rtol: float = 1e-9) -> bool:
    """The tree's numeric impedance (numpy, tree rule) against the target's."""
    got = network.impedance_at(W)
    want = z(W)
    return bool(np.all(np.abs(got - want) <= rtol * np.abs(want) + 1e-300))


def realises(network: Network, z: Immittance) -> bool:
    """Exact equality for exact element values, else to rtol 1e-9 (float values)."""
    got = network.impedance()
    return got == z if got.is_exact and z.is_exact else got.isclose(z, rtol=1e-9)


def values(network: Network) -> dict[str, list[Any]]:
    out: dict[str, list[Any]] = {}
    for e in network.elements():
        out.setdefault(e.kind, []).append(e.exact_value)
    return out


# --- the paper's Tables 3 and 4 -----------------------------------------------------------------
@pytest.mark.skipif(not TABLES_PATH.exists(), reason="shared/paper/tables.json not beside the repo")
def test_constants_are_the_shared_tables() -> None:
    tables = json.loads(TABLES_PATH.read_text())
    for row in TABLE3:
        assert {k: tables["table3_admittance"][row][k] for k in "ABCDE"} == TABLE3[row]
        assert tables["table4_network"][row] == TABLE4[row]


@pytest.mark.parametrize("row", ["unconstrained", "constrained"])
def test_table3_rows_are_exactly_of_the_paper_form(row: str) -> None:
    # B/A = E/D holds exactly in integers (MODEL.md says "to 4 digits": it is exact)
    r = TABLE3[row]
    assert r["D"] * r["B"] == r["E"] * r["A"]


@pytest.mark.parametrize("row", ["unconstrained", "constrained"])
def test_table3_is_an_inerter_in_series_with_spring_parallel_damper(row: str) -> None:
    # source: SYNTHESIS.md, b = A/D, c = A/C, k = B/C for Y = (A s^2 + B s)/(C s^2 + D s + E)
    r = TABLE3[row]
    res = synthesize(paper_y(row), method="series-parallel", domain="mechanical")
    assert res.verification.exact and res.verified
    assert res.element_count == 3 and res.reactive_count == 2
    v = values(res.network)
    assert v["inerter"] == [Q(r["A"], r["D"])]
    assert v["damper"] == [Q(r["A"], r["C"])]
    assert v["spring"] == [Q(r["B"], r["C"])]
    assert str(res.network).startswith("inerter(")
    assert any("paper's form" in step for step in res.steps)
    assert any("2 elements eliminated" in step for step in res.steps)


def _load_values(network: Network) -> dict[str, float]:
    return {
        {"resistor": "R_ohm", "inductor": "L_H", "capacitor": "C_F"}[e.kind]: float(e.exact_value)
        for e in network.elements()
    }


def test_table3_unconstrained_through_the_motor_matches_table4() -> None:
    # MODEL.md: R, L, C within 5 % of Table 4 with k = 91.38 N/A
    res = synthesize(
        paper_y("unconstrained"), method="series-parallel", motor_constant=MOTOR_CONSTANT
    )
    assert res.load is not None and res.load.element_count == 3
    got = _load_values(res.load)
    for key, want in TABLE4["unconstrained"].items():
        assert got[key] == pytest.approx(want, rel=0.05), key
    # recorded: R = 14.5006 ohm (+0.004 %), C = 0.013862 F (-1.0 %), L = 1.4410 H (-3.9 %)
    assert got["R_ohm"] == pytest.approx(14.50058, rel=1e-5)
    assert got["C_F"] == pytest.approx(0.0138618, rel=1e-5)
    assert got["L_H"] == pytest.approx(1.441012, rel=1e-5)


def test_table3_constrained_through_the_motor_is_recorded_not_table4() -> None:
    # The constrained row of Table 4 does not follow from its Table 3 row with the same motor
    # constant (MODEL.md). What the exact realisation gives, recorded: R = 8.917 ohm (Table 4:
    # 5.8, +54 %), C = 0.01870 F (0.025, -25 %), L = 1.2376 H (1.005, +23 %).
    r = TABLE3["constrained"]
    res = synthesize(
        paper_y("constrained"), method="series-parallel", motor_constant=MOTOR_CONSTANT
    )
    got = _load_values(res.load)  # type: ignore[arg-type]
    k2 = MOTOR_CONSTANT**2
    assert got["R_ohm"] == pytest.approx(k2 * r["C"] / r["A"], rel=1e-9)
    assert got["C_F"] == pytest.approx(r["A"] / r["D"] / k2, rel=1e-9)
    assert got["L_H"] == pytest.approx(k2 * r["C"] / r["B"], rel=1e-9)
    dev = {k: got[k] / TABLE4["constrained"][k] - 1 for k in got}
    assert dev["R_ohm"] == pytest.approx(0.537, abs=0.01)
    assert dev["C_F"] == pytest.approx(-0.252, abs=0.01)
    assert dev["L_H"] == pytest.approx(0.231, abs=0.01)
    # and no single motor constant reconciles the row: K^2 = R c from R, K^2 = b/C from C
    k2_from_r = TABLE4["constrained"]["R_ohm"] * r["A"] / r["C"]
    k2_from_c = (r["A"] / r["D"]) / TABLE4["constrained"]["C_F"]
    assert abs(k2_from_r / k2_from_c - 1) > 0.1


def test_fit_paper_form_on_the_exact_rows_has_zero_mismatch() -> None:
    fit = fit_paper_form(paper_y("unconstrained"), motor_constant=MOTOR_CONSTANT)
    assert isinstance(fit, PaperFormFit)
    assert fit.consistency == 0.0 and fit.rel_error == 0.0
    assert fit.inertance == Q(666557950, 5758600)
    lv = fit.load_values()
    assert lv is not None and lv["R_ohm"] == pytest.approx(14.50058, rel=1e-5)
    assert json.loads(json.dumps(fit.to_dict()))["load_values"]["L_H"] == pytest.approx(1.441012)


def rounded_row(row: str, digits: int) -> dict[str, int]:
    return {k: int(float(f"{v:.{digits - 1}e}")) for k, v in TABLE3[row].items()}


def test_rounded_table3_is_not_even_positive_real() -> None:
    # rounded to 4 significant digits, D B < E A: the remainder after the series inerter has a
    # negative resistance at s = 0, so no passive network realises the rounded row at all
    r = rounded_row("unconstrained", 4)
    assert r["D"] * r["B"] < r["E"] * r["A"]
    y = Immittance([r["A"], r["B"], 0], [r["C"], r["D"], r["E"]])
    with pytest.raises(NotPositiveRealError, match="not positive-real"):
        synthesize(y, method="series-parallel")
    # ... while the tolerance-based fit still gives the three-element strut and says how far off
    fit = fit_paper_form(y, rtol=1e-3)
    assert 0 < fit.consistency < 1e-3 and 0 < fit.rel_error < 1e-3
    assert fit.network.element_count == 3


def test_a_consistent_rounding_needs_four_exact_elements_or_the_fit() -> None:
    # perturb E upwards so that D B > E A: positive-real, B/A != E/D; the exact method needs a
    # fourth element (a small series resistance in the spring-damper branch), the fit gives three
    r = dict(TABLE3["unconstrained"])
    r["E"] = r["E"] - 5  # E/D slightly below B/A
    y = Immittance([r["A"], r["B"], 0], [r["C"], r["D"], r["E"]])
    res = synthesize(y, method="series-parallel", domain="mechanical")
    assert res.verified and res.verification.exact
    assert res.element_count == 4 and res.reactive_count == 2
    assert any("B/A != E/D" in step for step in res.steps)
    assert any("3 elements eliminated" in step for step in res.steps)
    fit = fit_paper_form(y)
    assert fit.network.element_count == 3
    assert fit.consistency == pytest.approx(5 / r["E"], rel=1e-3)
    with pytest.raises(NotRealisableError, match="differ by"):
        fit_paper_form(y, rtol=1e-9)


def test_fit_paper_form_bad_input() -> None:
    with pytest.raises(NotRealisableError, match="not of the form"):
        fit_paper_form(Immittance([1, 2, 3], [1, 2, 3, 4]))
    with pytest.raises(NotRealisableError, match="must all be positive"):
        fit_paper_form(Immittance([1, -2, 0], [1, 2, 3]))
    with pytest.raises(InvalidValueError, match="rtol"):
        fit_paper_form(paper_y("unconstrained"), rtol=-1)


# --- degree 0 and 1: closed forms ---------------------------------------------------------------
LOW_DEGREE = [
    # (Z text, expected network, source/derivation)
    ("7", "R(7)", "a constant"),
    ("2*s", "L(2)", "Z = L s"),
    ("1/(4*s)", "C(4)", "Z = 1/(C s)"),
    ("3 + 2*s", "R(3) + L(2)", "pole at inf, Z(0) = R"),
    ("3 + 1/(2*s)", "R(3) + C(2)", "pole at 0, Z(inf) = R"),
    ("6/(3*s + 2)", "R(3) | C(0.5)", "R/(R C s + 1): R = Z(0) = 3, R C = 3/2"),
    ("6*s/(3*s + 2)", "R(2) | L(3)", "R L s/(L s + R): R = Z(inf) = 2, R/L = 2/3"),
    # Z(0) = 2 < Z(inf) = 3: R1 = Z(0) = 2, R2 = 1, pole -R2/L = -1/2 -> L = 2
    ("(3*s + 1)/(s + 1/2)", "R(2) + (R(1) | L(2))", "R1 = Z(0), R2 = Z(inf) - Z(0)"),
    # Z(0) = 5 > Z(inf) = 3: R1 = 3, R2 = 2, pole -1/(R2 C) = -1 -> C = 1/2
    ("(3*s + 5)/(s + 1)", "R(3) + (R(2) | C(0.5))", "R1 = Z(inf), R2 = Z(0) - Z(inf)"),
]


@pytest.mark.parametrize(("text", "expected", "why"), LOW_DEGREE)
def test_low_degree_closed_forms(text: str, expected: str, why: str) -> None:
    z = Immittance.parse(text)
    real = series_parallel(z)
    assert str(real.network) == expected, why
    assert real.network.impedance() == z
    assert any("verified" in step for step in real.steps)


# --- biquadratics with values derived by hand ----------------------------------------------------
BIQUADRATIC = [
    # RC impedance with a pole at 0 (Foster's preamble): Z = (s^2 + 4 s + 3)/(s^2 + 2 s)
    # = 3/(2 s) + (s + 5/2)/(s + 2): residue 3/2 at 0 -> C1 = 2/3; the rest has
    # Z(0) = 5/4 > Z(inf) = 1: R1 = 1, R2 = 1/4, pole -1/(R2 C2) = -2 -> C2 = 2.
    ("(s^2 + 4*s + 3)/(s^2 + 2*s)", "C(2/3) + R(1) + (R(0.25) | C(2))", 4, "hand: Foster/Cauer"),
    # RL impedance (zeros -1/3, -2; poles -1, -4), regular with min Re 1/Z at inf: remove
    # G = Y(inf) = 1/3 -> R1 = 3; Z' = 1/(Y - 1/3) has a pole at inf: L1 = 9/8; first-order rest.
    (
        "(3*s^2 + 7*s + 2)/(s^2 + 5*s + 4)",
        "R(3) | (L(1.125) + (R(1.21875) | (R(13/11) + L(169/88))))",
        5,
        "hand: regular construction",
    ),
    # Jiang & Smith (2011) five-element quartet (R1 | L1) + (C1 | (R2 + L2)) with R1 = 1, L1 = 1/2,
    # C1 = 1/10, R2 = 10, L2 = 5/2: a double pole at -2 shared by both branches; non-regular.
    (
        "(s^2 + 12*s + 40)/(s^2 + 4*s + 4)",
        "(R(1) | L(0.5)) + (C(0.1) | (R(10) + L(2.5)))",
        5,
        "hand: Z = s/(s + 2) + 10 (s + 4)/(s + 2)^2",
    ),  # fmt: skip
    # six elements, family Q1: R0 + (R1 | L1) + (C1 | (R2 + L2)) with poles -1, -3/2 (d = 1:
    # e = 5/2, f = 3/2); R0 = (e (b - a q) - c)/p^2 with p = 1 (the inductor's pole), q = 3/2
    (
        "(22*s^2 + 163*s + 315)/(10*s^2 + 25*s + 15)",
        "R(1) + (R(1.2) | L(1.2)) + (C(1/12) | (R(20) + L(8)))",
        6,
        "hand: family Q1 closed form",
    ),  # fmt: skip
    # six elements, family Q2: R0 | ((R1 | L1) + (C1 | (R2 + L2))), from the dual of
    # R0 + ((R1 + C1) | (L1 + (R2 | C2))); R0 solves a cubic (here rational, R0 = 1)
    (
        "(5*s^2 + 11*s + 10)/(30*s^2 + 36*s + 14)",
        "R(1) | ((R(0.2) | L(0.25)) + (C(2.5) | (R(2.5) + L(2.5))))",
        6,
        "hand: family Q2",
    ),  # fmt: skip
]


@pytest.mark.parametrize(("text", "expected", "count", "source"), BIQUADRATIC)
def test_biquadratic_examples(text: str, expected: str, count: int, source: str) -> None:
    z = Immittance.parse(text)
    real = series_parallel(z)
    assert str(real.network) == expected, source
    assert real.network.element_count == count
    assert real.network.impedance() == z  # exact rational values
    assert numeric_match(real.network, z)


def test_the_regular_construction_gives_exact_rationals() -> None:
    real = series_parallel(Immittance.parse("(3*s^2 + 7*s + 2)/(s^2 + 5*s + 4)"))
    assert all(e.exact_value.is_Rational for e in real.network.elements())


def test_steps_explain_the_elimination() -> None:
    real = series_parallel(Immittance.parse("(22*s^2 + 163*s + 315)/(10*s^2 + 25*s + 15)"))
    text = "\n".join(real.steps)
    assert "NOT regular" in text
    assert "upper bound 6 elements" in text
    for n in (2, 3, 4, 5):
        assert f"{n} elements eliminated" in text
    assert "Jiang & Smith 2011" in text
    assert "verified" in real.steps[-1]


def test_irrational_values_as_floats_or_exact_square_roots() -> None:
    # family Q1 with poles (25 +- sqrt(65))/20: the values live in Q(sqrt(65))
    z = Immittance.parse("(22*s^2 + 157*s + 315)/(10*s^2 + 25*s + 14)")
    as_float = series_parallel(z)
    assert all(isinstance(e.value, float) for e in as_float.network.elements())
    assert as_float.network.impedance().isclose(z, rtol=1e-12)
    assert "rtol" in as_float.steps[-1]
    res = synthesize(z, method="series-parallel", domain="electrical")
    assert res.verified and not res.verification.exact


@pytest.mark.slow
def test_irrational_values_exact_when_asked() -> None:
    z = Immittance.parse("(22*s^2 + 157*s + 315)/(10*s^2 + 25*s + 14)")
    exact = series_parallel(z, irrational="exact")
    vals = [e.exact_value for e in exact.network.elements()]
    assert any(v.has(sympy.sqrt(65)) for v in vals)
    assert exact.network.impedance() == z  # exact equality in Q(sqrt(65))
    assert "exactly" in exact.steps[-1]


def test_float_targets_give_float_values() -> None:
    z = Immittance([3.0, 7.0, 2.0], [1.0, 5.0, 4.0])
    real = series_parallel(z)
    assert all(isinstance(e.value, float) for e in real.network.elements())
    assert real.network.element_count == 5
    assert numeric_match(real.network, z)


# --- Jiang & Smith: regular iff two reactive elements suffice ------------------------------------
def random_biquadratics(seed: int, count: int) -> list[Immittance]:
    rng = random.Random(seed)
    out: list[Immittance] = []
    while len(out) < count:
        co = [Fraction(rng.randint(1, 40), rng.randint(1, 8)) for _ in range(6)]
        z = Immittance([Q(c.numerator, c.denominator) for c in co[:3]],
                       [Q(c.numerator, c.denominator) for c in co[3:]])  # fmt: skip
        if z.cancel().degree == 2 and check_positive_real(z).positive_real:
            out.append(z)
    return out


def test_regular_iff_two_reactive_elements() -> None:
    regular = irregular = 0
    for z in random_biquadratics(1, 14):
        rep = check_positive_real(z)
        if rep.regular:
            regular += 1
            real = series_parallel(z)
            assert real.network.reactive_count == 2
            assert real.network.element_count <= 5
        else:
            irregular += 1
            try:
                real = series_parallel(z, exhaustive=False)
            except NotRealisableError as exc:
                assert "non-regular" in str(exc) and "bott-duffin" in str(exc)
            else:
                assert real.network.reactive_count >= 3
                assert real.network.element_count >= 5
    assert regular and irregular


def test_non_regular_examples_from_the_families_use_three_reactive_elements() -> None:
    for text in (
        "(s^2 + 12*s + 40)/(s^2 + 4*s + 4)",
        "(22*s^2 + 163*s + 315)/(10*s^2 + 25*s + 15)",
        "(5*s^2 + 11*s + 10)/(30*s^2 + 36*s + 14)",
    ):
        z = Immittance.parse(text)
        assert check_positive_real(z).regular is False
        assert series_parallel(z).network.reactive_count == 3


@pytest.mark.parametrize("exhaustive", [True, False])
def test_minimum_function_gets_the_bott_duffin_network(exhaustive: bool) -> None:
    """(s^2 + s + 1)/(s^2 + s + 4): b e = (sqrt(a f) - sqrt(c d))^2, Re Z(j sqrt 2) = 0. Hughes &
    Smith (2014): a series-parallel realisation needs six reactive elements, which Bott-Duffin's
    network has, so it is returned at once (no six-element search, quick or not). Its values are
    those of the network recorded in dft_interpolation's test suite (the same multiset as in
    test_synthesis_bott_duffin_reference.py: C 2, 3, 2/3 F; L 1/6, 1/2, 3/4 H; R 1/4, 1 ohm)."""
    z = Immittance.parse("(s^2 + s + 1)/(s^2 + s + 4)")
    res = series_parallel(z, exhaustive=exhaustive)
    net = res.network
    assert net.is_series_parallel and (net.element_count, net.reactive_count) == (8, 6)
    values = sorted((e.kind, e.exact_value) for e in net.elements())
    assert values == sorted(
        [("capacitor", Q(2)), ("capacitor", Q(3)), ("capacitor", Q("2/3"))]
        + [("inductor", Q("1/6")), ("inductor", Q("1/2")), ("inductor", Q("3/4"))]
        + [("resistor", Q("1/4")), ("resistor", Q(1))]
    )
    jw = 1j * np.logspace(-2, 2, 9)
    assert np.allclose(net.impedance_at(jw), (jw**2 + jw + 1) / (jw**2 + jw + 4), rtol=1e-12)
    assert any("Hughes & Smith" in step and "six reactive" in step for step in res.steps)
    assert res.steps[-1].startswith("result (Bott-Duffin network; six reactive elements")
    assert "not proved the fewest" in res.steps[-1]
    assert not any(step.startswith("6 elements") for step in res.steps)  # nothing searched


def test_quick_variant_defers_the_six_element_search_and_names_the_methods_that_apply() -> None:
    # non-regular, not a minimum function, outside the closed forms: only the search can decide
    with pytest.raises(DeferredSearch, match="non-regular") as info:
        series_parallel(Immittance.parse("(7*s^2 + 9*s + 2)/(4*s^2 + s + 4)"), exhaustive=False)
    assert "was not run" in str(info.value) and info.value.floor == (0, 6, 3)
    assert "bott-duffin" in str(info.value) and "'bridge'" in str(info.value)


def test_float_target_is_not_searched_exhaustively() -> None:
    # a non-regular biquadratic outside the six-element closed forms, with float coefficients:
    # no six-element search, but the seven-element family fits the floats' exact values
    z = Immittance([7.0, 9.0, 2.0], [4.0, 1.0, 4.0])
    assert check_positive_real(z).regular is False
    res = series_parallel(z)
    assert (res.network.element_count, res.network.reactive_count) == (7, 4)
    assert any("6 elements not searched" in step for step in res.steps)
    assert any("six elements were not excluded" in step for step in res.steps)
    assert res.network.impedance().isclose(z, rtol=1e-9)
    # a float minimum function: Hughes & Smith's bound needs no exact search; Bott-Duffin's network
    m = Immittance([1.0, 2.0, 1.0], [1.0, 2.0, 9.0])
    net = series_parallel(m).network
    assert net.is_series_parallel and (net.element_count, net.reactive_count) == (8, 6)
    jw = 1j * np.logspace(-2, 2, 9)
    assert np.allclose(net.impedance_at(jw), (jw + 1) ** 2 / (jw**2 + 2 * jw + 9), rtol=1e-9)


@pytest.mark.slow
def test_six_element_search_proves_seven_elements_are_needed() -> None:
    """(7 s^2 + 9 s + 2)/(4 s^2 + s + 4): non-regular, not a minimum function, outside the closed
    forms. Every six-element shape is decided exactly, and the seven-element four-reactive family
    realises it, so seven elements is the series-parallel minimum. The proof is checked here
    against an independent numerical search over its three-reactive shapes (least squares from
    two starts each, in log-parameters): none comes near a fit (the closest is about 3e-3); the
    seven-element network by complex evaluation of its own tree and by its limits at 0 and inf."""
    from scipy.optimize import least_squares

    from netsynth.rational import s
    from netsynth.synthesis import _sp_catalogue as cat

    z = Immittance.parse("(7*s^2 + 9*s + 2)/(4*s^2 + s + 4)")
    res = series_parallel(z)
    net = res.network
    assert (net.element_count, net.reactive_count) == (7, 4)
    six = next(step for step in res.steps if step.startswith("6 elements eliminated"))
    # 200 of the 360 candidate shapes never share a root of P and Q at positive values (the
    # degree-drop data, tests/test_degree_drops.py); the other 160 are fitted exactly
    assert "200 of them are excluded without a fit" in six and "160 fitted" in six
    assert any("seven is the fewest elements" in step for step in res.steps)
    # (C1 | R1) + (L1 | (R2 + (C2 | (L2 + R3)))): R1 = Z(0) = 1/2 and R2 = Z(inf) = 7/4
    resistors = [e.exact_value for e in net.elements() if e.kind == "resistor"]
    assert Q("1/2") in resistors and Q("7/4") in resistors
    w = np.logspace(-2, 2, 9)
    want = (7 * (1j * w) ** 2 + 9j * w + 2) / (4 * (1j * w) ** 2 + 1j * w + 4)
    assert np.allclose(net.impedance_at(1j * w), want, rtol=1e-9)
    # the independent check, on the three-reactive shapes of the search (the closest family)
    num, den = sympy.Poly([7, 9, 2], s), sympy.Poly([4, 1, 4], s)
    rng = np.random.default_rng(6)
    best = np.inf
    checked = 0
    for sh in cat.shapes(6):
        # the filter reads the kinds and shape_orders (powers of s only, equal to the symbolic
        # impedance's orders by test_shape_orders) before any impedance is built: the same
        # shapes as filtering on shape_polys, without building 2202 symbolic impedances (~100 s)
        kinds = cat.leaf_kinds(sh)
        if len(kinds) - kinds.count("R") != 3 or "L" not in kinds or "C" not in kinds:
            continue
        if cat.shape_orders(sh)[:2] != (0, 0):
            continue
        info_ = cat.shape_polys(sh)
        assert (info_.order_at_zero, info_.order_at_infinity, info_.reactive) == (0, 0, 3)
        checked += 1
        residual_poly = info_.P * den - info_.Q * num
        f = sympy.lambdify(info_.params, residual_poly.all_coeffs(), modules="numpy")
        sizes = [*(info_.P * den).all_coeffs(), *(info_.Q * num).all_coeffs()]
        norm = sympy.lambdify(info_.params, sizes, modules="numpy")

        def res(u: Any, f: Any = f, norm: Any = norm) -> Any:
            x = np.exp(u)  # element values between e^-12 and e^12
            return np.array(f(*x), float) / np.linalg.norm(np.array(norm(*x), float))

        for _ in range(2):
            start = rng.normal(0, 1.5, len(info_.params))
            fit = least_squares(res, start, bounds=(-12, 12), xtol=1e-14)
            best = min(best, float(np.linalg.norm(fit.fun)))
    assert checked == 220  # every three-reactive six-element shape with Z(0), Z(inf) finite
    assert best > 1e-6  # no six-element network comes within a relative 1e-6 of the target


@pytest.mark.slow
def test_six_element_search_finds_what_the_closed_forms_find() -> None:
    """The exhaustive search and the closed forms are derived independently: on a target of a
    closed form, the search must find a six-element network too (exactly equal to Z)."""
    from netsynth.synthesis.series_parallel import _network, _shape_tree, _six_element_scan

    z = Immittance.parse("(22*s^2 + 163*s + 315)/(10*s^2 + 25*s + 15)")
    closed = series_parallel(z)
    assert closed.network.element_count == 6
    steps: list[str] = []
    found, undecided = _six_element_scan(z.numerator, z.denominator, steps)
    assert found is not None and undecided == []
    shape, fit = found
    net = _network(_shape_tree(shape, fit.values), "exact")
    assert net.element_count == 6 and net.reactive_count == 3
    assert net.impedance() == z


# --- round trips ---------------------------------------------------------------------------------
VALUES = [Q(v) for v in ("1/4", "1/3", "1/2", "2/3", "1", "3/2", "2", "3", "5", "8")]


def _random_network(draw: Any, max_elements: int = 5, max_reactive: int = 2) -> Network:
    kinds = ["R", "L", "C"]

    def build(n: int, reactive_left: int) -> tuple[Network, int]:
        if n == 1:
            k = draw(st.sampled_from(kinds if reactive_left else ["R"]))
            v = draw(st.sampled_from(VALUES))
            el = {"R": Resistor, "L": Inductor, "C": Capacitor}[k](v)
            return el, reactive_left - (k != "R")
        left = draw(st.integers(1, n - 1))
        a, reactive_left = build(left, reactive_left)
        b, reactive_left = build(n - left, reactive_left)
        op = draw(st.sampled_from([series, parallel]))
        return op(a, b), reactive_left

    n = draw(st.integers(1, max_elements))
    return build(n, max_reactive)[0]


@st.composite
def small_networks(draw: Any) -> Network:
    return _random_network(draw)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_networks())
def test_round_trip_never_larger(network: Network) -> None:
    z = network.impedance()
    real = series_parallel(z)
    assert realises(real.network, z)
    assert real.network.element_count <= network.element_count
    assert real.network.reactive_count <= network.reactive_count
    assert real.network.is_series_parallel and not real.network.two_ports()


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_networks())
def test_round_trip_mechanical_through_synthesize(network: Network) -> None:
    from netsynth.analogy import to_mechanical

    y = to_mechanical(network).admittance()
    res = synthesize(y, method="series-parallel", domain="mechanical")
    assert res.verified
    assert res.element_count <= network.element_count
    assert {e.kind for e in res.network.elements()} <= {"spring", "damper", "inerter"}


# --- minimality against an independent brute force -----------------------------------------------
@functools.cache
def bf_shapes(n: int) -> tuple[Any, ...]:
    """Every series-parallel R, L, C network with ``n`` elements, from binary trees, deduplicated
    by a flattened sorted form, without two like elements directly in series or parallel."""

    def canon(t: Any) -> Any:
        if isinstance(t, str):
            return t
        kids: list[Any] = []
        for c in t[1:]:
            c = canon(c)
            kids.extend(c[1:] if not isinstance(c, str) and c[0] == t[0] else [c])
        return (t[0], *sorted(kids, key=str))

    def reducible(t: Any) -> bool:
        if isinstance(t, str):
            return False
        leaves = [c for c in t[1:] if isinstance(c, str)]
        return len(leaves) != len(set(leaves)) or any(reducible(c) for c in t[1:])

    @functools.cache
    def gen(k: int) -> frozenset[Any]:
        if k == 1:
            return frozenset("RLC")
        out = set()
        for i in range(1, k):
            for a in gen(i):
                for b in gen(k - i):
                    for op in "SP":
                        out.add(canon((op, a, b)))
        return frozenset(out)

    return tuple(sorted((t for t in gen(n) if not reducible(t)), key=str))


def bf_kinds(t: Any) -> list[str]:
    return [t] if isinstance(t, str) else [k for c in t[1:] for k in bf_kinds(c)]


@functools.cache
def bf_compile(t: Any) -> Any:
    """``f(values, s)``: the impedance of shape ``t`` (numpy, tree rule), values in leaf order."""
    counter = iter(range(10**6))

    def walk(u: Any) -> Any:
        if isinstance(u, str):
            i = next(counter)
            if u == "R":
                return lambda v, sv: v[i] + 0 * sv
            if u == "L":
                return lambda v, sv: v[i] * sv
            return lambda v, sv: 1 / (v[i] * sv)
        parts = [walk(c) for c in u[1:]]
        if u[0] == "S":
            return lambda v, sv: sum(p(v, sv) for p in parts)
        return lambda v, sv: 1 / sum(1 / p(v, sv) for p in parts)

    return walk(t)


def bf_impedance(t: Any, vals: Any, sv: Any) -> Any:
    return bf_compile(t)(vals, sv)


def bf_fit(t: Any, z: Immittance, starts: int = 8, seed: int = 0) -> float:
    """Smallest relative mismatch of shape ``t`` to ``z`` (max over frequencies) found by
    Levenberg-Marquardt least squares in log-parameters, from ``starts`` random starts scattered
    around the target's own impedance level and frequency."""
    from scipy.optimize import least_squares

    c = z.cancel()
    coeffs = [abs(float(x)) for x in (*c.num_coeffs, *c.den_coeffs) if x != 0]
    w0 = (max(coeffs) / min(coeffs)) ** 0.25
    sv = 1j * np.logspace(-2, 2, 11) * w0
    zt = z(sv)
    level = float(np.exp(np.mean(np.log(np.abs(zt)))))
    scale = {"R": level, "L": level / w0, "C": 1 / (level * w0)}
    centre = np.log([scale[k] for k in bf_kinds(t)])
    rng = np.random.default_rng(seed)

    def res(u: Any) -> Any:
        with np.errstate(all="ignore"):
            zz = bf_impedance(t, np.exp(np.clip(u, -40, 40)), sv)
            r = (zz - zt) / np.abs(zt)
            out = np.concatenate([r.real, r.imag])
        return np.where(np.isfinite(out), out, 1e6)

    best = np.inf
    for _ in range(starts):
        u0 = centre + rng.normal(0, 1.5, len(centre))
        sol = least_squares(res, u0, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15,
                            max_nfev=150 * (len(centre) + 1))  # fmt: skip
        best = min(best, float(np.max(np.abs(sol.fun))))
        if best < 1e-10:
            break
    return best


def bf_orders(fn: Any) -> tuple[int, int]:
    """Orders of ``fn(s)`` at ``s = 0`` and ``s = inf`` (-1, 0 or 1) from numeric slopes."""
    with np.errstate(all="ignore"):
        lo = np.log10(abs(fn(1e-7j)) / abs(fn(1e-6j)))
        hi = np.log10(abs(fn(1e7j)) / abs(fn(1e6j)))
    return int(-np.round(lo)), int(np.round(hi))


def bf_shape_orders(t: Any) -> tuple[int, int]:
    probe = np.ones(len(bf_kinds(t)))
    return bf_orders(lambda sv: complex(bf_impedance(t, probe, np.array([sv]))[0]))


def bf_candidates(z: Immittance, n: int) -> list[Any]:
    """The brute force's own pre-selection: ``n``-element shapes with two or more reactive
    elements and the target's orders at 0 and inf (a degree-2 target needs both)."""
    want = bf_orders(lambda sv: complex(z(sv)))
    return [
        t
        for t in bf_shapes(n)
        if sum(k != "R" for k in bf_kinds(t)) >= 2 and bf_shape_orders(t) == want
    ]


def as_bf_shape(network: Network) -> Any:
    from netsynth.network import Parallel, Series

    if isinstance(network, (Series, Parallel)):
        kids = sorted((as_bf_shape(p) for p in network.parts), key=str)
        return ("S" if isinstance(network, Series) else "P", *kids)
    return {"resistor": "R", "inductor": "L", "capacitor": "C"}[network.kind]  # type: ignore[attr-defined]


def bf_build(t: Any, vals: list[Any]) -> Network:
    it = iter(vals)

    def walk(u: Any) -> Network:
        if isinstance(u, str):
            return {"R": Resistor, "L": Inductor, "C": Capacitor}[u](next(it))
        parts = [walk(c) for c in u[1:]]
        return series(*parts) if u[0] == "S" else parallel(*parts)

    return walk(t)


def bf_targets(seed: int) -> list[Immittance]:
    rng = random.Random(seed)
    out: list[Immittance] = []
    for n in (3, 4, 5):
        while True:
            shape = rng.choice([t for t in bf_shapes(n) if 2 == sum(k != "R" for k in bf_kinds(t))])
            z = bf_build(shape, [rng.choice(VALUES) for _ in bf_kinds(shape)]).impedance().cancel()
            if z.degree == 2 and series_parallel(z).network.element_count == n:
                out.append(z)
                break
    return out


@pytest.mark.slow
def test_minimality_against_brute_force() -> None:
    for z in bf_targets(3):
        real = series_parallel(z)
        n = real.network.element_count
        # positive control: the brute force fits the returned network's shape
        assert bf_fit(as_bf_shape(real.network), z, starts=30) < 1e-8
        # and no smaller series-parallel network fits
        for m in range(2, n):
            for t in bf_candidates(z, m):
                assert bf_fit(t, z) > 1e-7, (z, t)


@pytest.mark.slow
def test_six_element_result_no_five_element_network_fits() -> None:
    # a non-regular target of family Q1 (six elements): no five-element series-parallel network
    # fits it (shapes with two reactive elements get fewer starts: Jiang & Smith rule them out)
    z = Immittance.parse("(22*s^2 + 163*s + 315)/(10*s^2 + 25*s + 15)")
    real = series_parallel(z)
    assert real.network.element_count == 6
    assert bf_fit(as_bf_shape(real.network), z, starts=30) < 1e-8
    candidates = bf_candidates(z, 5)
    assert len(candidates) > 80
    for t in candidates:
        reactive = sum(k != "R" for k in bf_kinds(t))
        assert bf_fit(t, z, starts=2 if reactive == 2 else 4) > 1e-7, t


def test_catalogue_counts_and_a_continuum_of_solutions() -> None:
    from netsynth.synthesis import _sp_catalogue as cat

    # Ladenheim's convention (Morelli & Smith 2019): no two like elements in series or parallel
    assert [len(cat.shapes(n)) for n in range(1, 6)] == [3, 6, 20, 90, 432]
    assert [sum(cat.shape_polys(t).reactive <= 2 for t in cat.shapes(n)) for n in range(1, 6)] == [
        3, 6, 16, 38, 68,
    ]  # fmt: skip
    # R1 + (R2 | (L1 + R3)) has four values for a three-parameter family: a continuum of fits,
    # pinned to rationals
    shape = next(t for t in cat.shapes(4) if cat.shape_text(t) == "R1 + (R2 | (L1 + R3))")
    z = Immittance([3, 2], [1, 1])
    fit = cat.fit_shape(shape, list(z.numerator.all_coeffs()), list(z.denominator.all_coeffs()))
    assert fit.values is not None and "continuum" in fit.reason
    assert cat.build(shape, fit.values).impedance() == z


def test_catalogue_shapes_are_the_brute_force_and_search_networks() -> None:
    from netsynth.search import ELECTRICAL_KINDS, count_networks, topology_of
    from netsynth.synthesis import _sp_catalogue as cat

    counts = count_networks(5, ELECTRICAL_KINDS)
    for n in range(1, 6):
        shapes = cat.shapes(n)
        nets = [cat.build(t, [1] * n) for t in shapes]
        assert all(net.element_count == n for net in nets)
        # the same networks as this file's brute force (binary trees, flattened, sorted), once each
        bf = [as_bf_shape(net) for net in nets]
        assert len(set(bf)) == len(bf) == len(bf_shapes(n)) and set(bf) == set(bf_shapes(n))
        # and as netsynth.search's canonical forms
        texts = {topology_of(net, ELECTRICAL_KINDS).text for net in nets}
        assert len(texts) == len(shapes) == counts[n]
        # canonical: siblings in catalogue order, and shape_text tells the shapes apart
        # (series_parallel._eliminate orders its candidates by that text)
        assert all(t == _recanonical(t) for t in shapes)
        assert len({cat.shape_text(t) for t in shapes}) == len(shapes)
    assert cat.shapes(4) is cat.shapes(4)  # cached


def _recanonical(t: Any) -> Any:
    from netsynth.synthesis import _sp_catalogue as cat

    if isinstance(t, str):
        return t
    return (t[0], tuple(sorted((_recanonical(c) for c in t[1]), key=cat._sort_key)))


# --- bad input ------------------------------------------------------------------------------------
def test_degree_three_target_is_refused() -> None:
    """An exact RC bicubic needs more than five elements (Foster's seven): the bicubic decision
    proves it and the method refuses; a float bicubic is refused outright."""
    with pytest.raises(NotRealisableError, match="no series-parallel R, L, C network of at most"):
        synthesize(Immittance.parse("(s + 1)*(s + 3)*(s + 5)/((s + 2)*(s + 4)*(s + 6))"),
                   method="series-parallel", domain="electrical")  # fmt: skip
    with pytest.raises(NotRealisableError, match="handles biquadratic .* degree 3"):
        synthesize(Immittance([1.0, 9.0, 23.0, 15.0], [1.0, 12.0, 44.0, 48.0]),
                   method="series-parallel", domain="electrical")  # fmt: skip


def test_non_positive_real_target_is_refused() -> None:
    with pytest.raises(NotPositiveRealError, match="not positive-real"):
        synthesize(Immittance.parse("(s - 1)/(s + 2)"), method="series-parallel")
    with pytest.raises(NotPositiveRealError, match="not positive-real"):
        series_parallel(Immittance.parse("(s^2 + 0.1*s + 4)/(s^2 + 0.1*s + 1)"))


def test_bad_arguments() -> None:
    with pytest.raises(InvalidValueError, match="irrational"):
        series_parallel(Immittance.parse("s + 1"), irrational="sometimes")
    with pytest.raises(InvalidValueError, match="free parameters"):
        series_parallel(Immittance.parse("k*s + 1", symbols=["k"]))
    with pytest.raises(NotRealisableError, match="short circuit"):
        series_parallel(Immittance([0]))


def test_doctests() -> None:
    import doctest

    from netsynth.synthesis import series_parallel as module

    assert doctest.testmod(module, optionflags=doctest.ELLIPSIS).failed == 0


def test_mechanical_domain_elements() -> None:
    # Z = 1/Y for Y = inerter 2 + (spring 4 | damper 5): kinds map back by force-current
    y = (Inerter(2) + (Spring(4) | Damper(5))).admittance()
    res = synthesize(y, method="series-parallel")
    assert res.element_count == 3
    assert sorted(e.kind for e in res.network.elements()) == ["damper", "inerter", "spring"]
    assert res.network.admittance() == y


@pytest.mark.parametrize(
    ("coeffs", "orientation"),
    [
        ((7, 9, 2, 4, 1, 4), "(C1 | R1) + (L1 | (R2 + (C2 | (L2 + R3))))"),
        ((7, 5, 3, 7, 3, 2), "(L1 + R1) | (C1 + (R2 | (L2 + (C2 | R3)))) (dual)"),
    ],
)
def test_seven_element_family_fits_exactly(coeffs, orientation) -> None:
    """The seven-element family on its own (no six-element search): the orientation that fits,
    the values exact (a quartic's root among them, kept as a float), and the network equal to
    Z by complex evaluation of its own tree."""
    from netsynth.rational import s
    from netsynth.synthesis.series_parallel import _network, _seven_element_family, _shape_tree

    num, den = sympy.Poly(coeffs[:3], s), sympy.Poly(coeffs[3:], s)
    steps: list[str] = []
    found = _seven_element_family(num, den, steps)
    assert found is not None and steps[-1].startswith(f"7 elements: {orientation} fits")
    net = _network(_shape_tree(*found), "float")
    assert (net.element_count, net.reactive_count) == (7, 4)
    w = np.logspace(-2, 2, 9)
    jw = 1j * w
    a, b, c, d, e, f = coeffs
    want = (a * jw**2 + b * jw + c) / (d * jw**2 + e * jw + f)
    assert np.allclose(net.impedance_at(jw), want, rtol=1e-9)


def test_seven_element_family_cannot_realise_a_minimum_function() -> None:
    """Hughes & Smith (IEEE TAC 59(7), 2014): a series-parallel realisation of a biquadratic
    minimum function needs six reactive elements, so the four-reactive family must fail on
    (s^2 + 2 s + 1)/(s^2 + 2 s + 9) (Re Z(j sqrt 3) = 0), in every orientation, exactly."""
    from netsynth.rational import s
    from netsynth.synthesis.series_parallel import _seven_element_family

    assert check_positive_real(Immittance([1, 2, 1], [1, 2, 9])).minimum_function
    steps: list[str] = []
    assert _seven_element_family(sympy.Poly([1, 2, 1], s), sympy.Poly([1, 2, 9], s), steps) is None
    assert steps[-1].startswith("7 elements: the four-reactive family does not fit")
    assert steps[-1].count("no ") >= 4  # each orientation excluded by an exact reason


# --- near-degenerate coefficients: 60-digit closed forms keep their digits ------------------------
#: a float-noise constant (a zero of Z at s = -7.4e-17) on a barely positive-real, non-regular
#: target (b e just above a f, so Re Z(jw) dips to about 0 near w = 1.85e-4 rad/s); the family Q5
#: once "fitted" it with L2 = 2.9e16 H and a network off by a factor of 1e15 (VerificationError)
NEAR_ZERO_CONSTANT = (
    "(s^2 + 1.1197487239890063*s + 8.293881374804972e-17)"
    "/(0.08824737250876917*s^2 + 1.1156445183783124*s + 1.249241531927044)"
)


def test_sixty_digit_quadratic_roots_keep_their_digits_at_the_global_precision() -> None:
    """Roots of ``x^2 - (10^20 + sqrt 2) x + 1``, about ``10^20`` and ``10^-20``, with mpmath at its
    default 15 digits: each satisfies the equation to 50 digits, checked in 120-digit arithmetic
    here (negating ``B`` at the global precision once left the small root with no correct digit)."""
    import mpmath

    from netsynth.synthesis.series_parallel import _Q, _quadratic_roots

    assert mpmath.mp.dps == 15
    big, small = sorted(_quadratic_roots(_Q(1), -(_Q(10**20) + _Q(0, 1, 2)), _Q(1)),
                        key=lambda r: -abs(float(r)))  # fmt: skip
    with mpmath.workdps(120):
        b = 10**20 + mpmath.sqrt(2)
        for root in (big.x, small.x):
            assert abs(root * root - b * root + 1) <= mpmath.mpf(10) ** -50 * b * abs(root)
        assert abs(small.x * big.x - 1) < mpmath.mpf(10) ** -50  # the product of the roots


def test_near_zero_constant_gets_no_false_closed_form() -> None:
    """The reproduction above: no six-element closed form realises it, so the quick variant
    defers to the exhaustive search instead of raising VerificationError. Q5's candidate (dual of
    the frequency-inverse, poles 0.893 and 1.35e16) came from a small root of its L2 quadratic
    computed with 15 correct digits of 60 and then cancelled to nothing; the roots, 1.1156445 and
    3.83e-35 for that pole order (6.5e-18 and 1.49e15 for the other), each leave a negative
    resistor (R3 = -4.8e-9 ohm at L2 = 6.5e-18 H, the nearest miss)."""
    z = Immittance.parse(NEAR_ZERO_CONSTANT)
    report = check_positive_real(z)
    assert report.positive_real and not report.regular and not report.minimum_function
    with pytest.raises(DeferredSearch, match="non-regular") as info:
        series_parallel(z, exhaustive=False)
    assert info.value.floor == (0, 6, 3)


#: targets with one coefficient 1e-17 to 1e-10 of the others, non-regular (b e just above
#: a f - c d), from a scan of 73 such targets (as floats and as exact decimal text), in which Q5
#: produced a network that failed verification for 45 (for these rows: every float target and
#: the text of rows 2 and 3); none does now
NEAR_DEGENERATE = [
    # c = 4e-17 relative, and its dual (f small)
    (1.6529721859241537, 0.7967034109262846, 4.266272691477137e-17,
     3.272125641547276, 0.4085596190043367, 0.19691852657386377),
    (3.272125641547276, 0.4085596190043367, 0.19691852657386377,
     1.6529721859241537, 0.7967034109262846, 4.266272691477137e-17),
    # c = 2e-14 relative, frequency-inverted (a small) and dual of that (d small)
    (1.89352485098452e-14, 1.8933678364923696, 3.212621671184611,
     0.21264174840440656, 0.3608054261179496, 2.761335105262311),
    (0.21264174840440656, 0.3608054261179496, 2.761335105262311,
     1.89352485098452e-14, 1.8933678364923696, 3.212621671184611),
    # c = 1e-10 relative, frequency-inverted (a small)
    (4.0324525455061473e-10, 2.166581913063544, 3.4179798672498403,
     1.8690215767356257, 2.9485312243628115, 1.6050284933651182),
]  # fmt: skip


@pytest.mark.parametrize("coeffs", NEAR_DEGENERATE)
@pytest.mark.parametrize("kind", ["float", "text"])
def test_near_degenerate_targets_get_no_false_closed_form(
    coeffs: tuple[float, ...], kind: str
) -> None:
    """No closed form applies (the quick variant defers) instead of a VerificationError."""
    if kind == "float":
        z = Immittance(list(coeffs[:3]), list(coeffs[3:]))
    else:
        z = Immittance.parse(
            "({!r}*s^2 + {!r}*s + {!r})/({!r}*s^2 + {!r}*s + {!r})".format(*coeffs)
        )
    report = check_positive_real(z)
    assert report.positive_real and not report.regular
    with pytest.raises(DeferredSearch) as info:
        series_parallel(z, exhaustive=False)
    assert info.value.floor == (0, 6, 3)


@pytest.mark.slow
def test_near_degenerate_float_target_gets_a_verified_network() -> None:
    """The full method on the first float target above (about 30 s: the seven-element family
    fitted exactly to the floats' binary values; the other rows behave alike, measured): the
    result verifies, by numpy evaluation of its own tree too, with three or more reactive
    elements, as Jiang & Smith (2011) require for a non-regular biquadratic."""
    coeffs = NEAR_DEGENERATE[0]
    z = Immittance(list(coeffs[:3]), list(coeffs[3:]))
    res = series_parallel(z)
    assert res.network.is_series_parallel and res.network.reactive_count >= 3
    assert realises(res.network, z) and numeric_match(res.network, z)
    assert "verified" in res.steps[-1]
