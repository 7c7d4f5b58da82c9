"""Bicubic impedances on every R, L, C network of at most five elements (issue 17).

The decision (:mod:`netsynth.synthesis.catalogue._bicubic`) is checked against networks of
every configuration class that can give a bicubic (random rational values -> impedance ->
decision / ``synthesize`` -> the same impedance exactly, with that many elements or fewer),
against brute force (:func:`~netsynth.synthesis._sp_catalogue.fit_shape` on every shape of at
most five elements, without the decision's filter or its quick exclusions), and on bicubics that
need six or more elements (impedances of six-element networks with generic values, and random
positive-real bicubics), which ``auto`` still realises with its other methods.
"""

from __future__ import annotations

import itertools
import random

import pytest
import sympy

from netsynth import Immittance
from netsynth.positive_real import check_positive_real
from netsynth.synthesis import _sp_catalogue as cat
from netsynth.synthesis import synthesize
from netsynth.synthesis.bridge import bridge_network
from netsynth.synthesis.catalogue._bicubic import (
    _excluded,
    candidates,
    decide_bicubic,
    target_orders,
)

R = sympy.Rational


def _values(shape: object, rng: random.Random) -> list[sympy.Rational]:
    return [R(rng.randint(1, 9), rng.randint(1, 9)) for _ in cat.leaf_kinds(shape)]


def _bicubic_of(shape: object, rng: random.Random) -> Immittance:
    """The impedance of ``shape`` with random rational values, redrawn until it has degree 3."""
    for _ in range(20):
        z = cat.build(shape, _values(shape, rng)).impedance().cancel()
        if z.degree == 3:
            return z
    raise AssertionError(f"{cat.shape_text(shape)} gave no bicubic in 20 draws")


def _structural_degree_three() -> list[object]:
    """The candidates of four and five elements whose structural degree is three: every
    configuration class of four or five elements that gives a bicubic at generic values."""
    return [k for k in candidates() if k.orders[2] == 3 and k.elements >= 4]


def _sample(items: list[object], size: int, seed: int) -> list[object]:
    return random.Random(seed).sample(items, size)


def test_candidates_are_every_network_of_at_most_five_elements_with_three_reactive():
    cands = candidates()
    assert len(cands) == 453
    assert [k.rank for k in cands] == sorted(k.rank for k in cands)
    # every series-parallel shape of at most five elements with structural degree >= 3 is one,
    # and no shape with fewer than three reactive elements has degree 3 (degree <= reactive)
    sp = {k.shape for k in cands if not k.bridge}
    for n in range(1, 6):
        for sh in cat.shapes(n):
            reactive = n - cat.leaf_kinds(sh).count("R")
            degree = cat.shape_orders(sh)[2]
            assert degree <= reactive
            assert (sh in sp) == (degree >= 3)
    # the bridges: every kind assignment of structural degree >= 3, up to the symmetries
    bridges = {k.shape for k in cands if k.bridge}
    for arms in itertools.product("RLC", repeat=5):
        degree = cat.shape_orders(cat._bridge(arms))[2]
        assert degree <= sum(a != "R" for a in arms)
        assert (cat._bridge(arms) in bridges) == (degree >= 3)
    assert all(k.elements == 5 for k in cands if k.bridge)


def test_the_brief_bridges_take_five_elements_where_auto_took_seven():
    """The three bridges of the brief: ``auto`` gave 7 elements (partial fractions), one after
    24 s; now the bridge itself, decided minimal, and verified exactly."""
    for kinds in (("C", "R", "L", "R", "C"), ("L", "R", "C", "R", "L"), ("C", "L", "R", "R", "C")):
        z = bridge_network(kinds, (R(1), R(2), R(3), R(1, 2), R(2))).impedance()
        res = synthesize(z, domain="electrical")
        assert res.verification.passed and res.verification.exact
        assert res.network.impedance().cancel() == z.cancel()
        assert res.method == "bridge"
        assert res.network.element_count == 5 and res.network.reactive_count == 3
        assert res.steps[0].startswith("bicubic catalogue:")
        assert "fewest elements" in res.steps[0]
        pf = synthesize(z, domain="electrical", method="partial-fraction")
        assert res.network.element_count <= pf.network.element_count


@pytest.mark.parametrize("seed", [0, 1])
def test_every_class_sampled_round_trip_through_synthesize(seed):
    """Random rational values on sampled four- and five-element classes -> synthesize -> the
    same impedance, exactly, with at most that many elements (that many reactive ones at
    most when the element count ties)."""
    rng = random.Random(100 + seed)
    picks = _sample(_structural_degree_three(), 6, seed)
    for k in picks:
        z = _bicubic_of(k.shape, rng)
        res = synthesize(z, domain="electrical")
        assert res.verification.passed and res.verification.exact
        assert res.network.impedance().cancel() == z
        got = (res.network.element_count, res.network.reactive_count)
        assert got <= (k.elements, k.reactive), (cat.shape_text(k.shape), str(res.network))
        assert res.method in ("series-parallel", "bridge")


@pytest.mark.slow
def test_every_class_round_trip_through_the_decision():
    """Every four- and five-element class of structural degree three (274 shapes): the
    decision finds a network of the same rank or better, proved minimal, whose impedance is
    the target exactly (the quick exclusions keep the source network: the sampled test below)."""
    rng = random.Random(5)
    for k in _structural_degree_three():
        z = _bicubic_of(k.shape, rng)
        d = decide_bicubic(z)
        assert d is not None and d.decided and d.candidate is not None, d and d.summary
        assert d.candidate.rank[:2] <= k.rank[:2]
        assert d.network().impedance().cancel() == z


def test_quick_exclusions_keep_the_source_network_on_sampled_classes():
    rng = random.Random(7)
    for k in _sample(_structural_degree_three(), 40, 3):
        z = _bicubic_of(k.shape, rng)
        assert _excluded(k.shape, list(z.num_coeffs), list(z.den_coeffs)) is None


def test_special_cases_poles_and_zeros_at_zero_infinity_and_on_the_axis():
    """A pole at infinity (series inductor), a pole at zero (series capacitor), a pole on the
    imaginary axis (series LC tank) and a zero there (a series LC branch in parallel): each
    realised by a network of the class it came from (or smaller), proved minimal."""
    shapes = [
        ("S", ("L", ("P", ("C", ("S", ("L", "R")))))),  # a pole at infinity
        ("S", ("C", ("P", ("L", ("S", ("C", "R")))))),  # a pole at zero
        ("S", ("R", ("P", ("C", "L")), ("P", ("C", "R")))),  # poles at +-j w
        ("P", ("R", ("S", ("C", "L")), ("S", ("L", "R")))),  # zeros at +-j w
    ]
    rng = random.Random(11)
    for sh in shapes:
        sh = _canon(sh)
        assert sh in cat.shapes(len(cat.leaf_kinds(sh)))
        z = _bicubic_of(sh, rng)
        d = decide_bicubic(z)
        assert d is not None and d.decided and d.candidate is not None
        n = len(cat.leaf_kinds(sh))
        assert d.candidate.elements <= n
        assert d.network().impedance().cancel() == z
        assert target_orders(z) == cat.shape_orders(sh)[:2]


def _canon(shape: object) -> object:
    """The canonical form of a hand-written shape (children sorted as the catalogue sorts)."""
    if isinstance(shape, str):
        return shape
    op, kids = shape
    return (op, tuple(sorted((_canon(c) for c in kids), key=cat._sort_key)))


def _six_element_targets(count: int, seed: int) -> list[Immittance]:
    """Impedances of six-element series-parallel networks with three reactive elements,
    finite and non-zero at 0 and inf, with random values: generic bicubics, codimension 2
    for every five-element class."""
    six = [sh for sh in cat.shapes(6) if cat.shape_orders(sh) == (0, 0, 3)]
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        z = _bicubic_of(rng.choice(six), rng)
        if decide_bicubic(z).candidate is None:  # type: ignore[union-attr]
            out.append(z)
    return out


def test_bicubics_that_need_six_elements_are_proved_so_and_still_realised():
    for z in _six_element_targets(2, 21):
        d = decide_bicubic(z)
        assert d is not None and d.candidate is None and d.decided
        assert d.summary.startswith("bicubic catalogue: no ") and "(proved:" in d.summary
        res = synthesize(z, domain="electrical")
        assert res.verification.passed and res.verification.exact
        assert res.network.element_count >= 6
        assert res.steps[0] == d.summary


def _random_pr_bicubics(count: int, seed: int) -> list[Immittance]:
    """Positive-real bicubics with random integer coefficients 1..9 (generic coefficients)."""
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        cs = [rng.randint(1, 9) for _ in range(8)]
        z = Immittance(cs[:4], cs[4:]).cancel()
        if z.degree == 3 and check_positive_real(z).positive_real:
            out.append(z)
    return out


def test_random_pr_bicubics_are_decided():
    for z in _random_pr_bicubics(3, 4):
        d = decide_bicubic(z)
        assert d is not None and d.decided
        if d.candidate is not None:
            assert d.network().impedance().cancel() == z


def _brute_force(z: Immittance) -> tuple[int, int] | None:
    """The best (elements, reactive) over every shape of at most five elements with three or
    more reactive elements, each fitted by fit_shape: no order filter, no quick exclusion."""
    num, den = list(z.num_coeffs), list(z.den_coeffs)
    best = None
    for k in candidates():
        if best is not None and k.rank[:2] >= best:
            continue
        fit = cat.fit_shape(k.shape, num, den)
        assert fit.decided or fit.values is not None
        if fit.values is not None:
            best = k.rank[:2]
    return best


@pytest.mark.slow
def test_decision_agrees_with_brute_force_fits():
    """Against fit_shape on all 453 shapes (not only those the filter keeps): a bridge target,
    two five-element series-parallel targets, and a target that needs six elements."""
    rng = random.Random(31)
    five = [k for k in _structural_degree_three() if k.elements == 5 and k.orders[:2] == (0, 0)]
    targets = [
        bridge_network(("C", "R", "L", "R", "C"), (R(1), R(2), R(3), R(1, 2), R(2))).impedance(),
        *(_bicubic_of(k.shape, rng) for k in _sample(five, 2, 9)),
        *_six_element_targets(1, 22),
    ]
    for z in targets:
        d = decide_bicubic(z)
        assert d is not None and d.decided
        got = None if d.candidate is None else d.candidate.rank[:2]
        assert got == _brute_force(z)


def test_not_a_bicubic_or_not_exact_is_left_alone():
    assert decide_bicubic(Immittance([1, 2, 3], [1, 1, 1])) is None
    assert decide_bicubic(Immittance([1.5, 2, 3, 1], [1, 1, 1, 1])) is None


def test_auto_without_bridges_claims_series_parallel_networks_only():
    """With ``bridge`` out of ``auto``'s pool the bridges are not fitted, and the steps say that
    no *series-parallel* network of at most five elements realises the bridge's impedance."""
    z = bridge_network(("C", "R", "L", "R", "C"), (R(1), R(2), R(3), R(1, 2), R(2))).impedance()
    d = decide_bicubic(z, bridges=False)
    assert d is not None and d.candidate is None and d.decided
    res = synthesize(z, domain="electrical", methods=["series-parallel", "partial-fraction"])
    assert res.verification.passed and res.method == "partial-fraction"
    assert res.network.element_count >= 6
    assert res.steps[0] == d.summary
    assert "no series-parallel R, L, C network of at most five elements" in d.summary


def test_the_series_parallel_and_bridge_methods_take_bicubics_too():
    """``method="series-parallel"`` and ``method="bridge"`` on an exact bicubic answer from the
    same decision, restricted to their class: a five-element series-parallel network is found by
    the series-parallel method and refused (with the proof) by the bridge method, and a
    five-element bridge the other way round; the CLI exits 5 (not realisable) on a refusal."""
    import json

    from typer.testing import CliRunner

    from cli.main import app
    from netsynth.errors import NotRealisableError
    from netsynth.notation import parse_network

    sp = parse_network("(R(1) | C(1)) + (L(1) | (R(2) + C(2)))").impedance()
    br = bridge_network(("C", "L", "R", "R", "C"), [R(3, 2), 2, R(1, 3), 5, 1]).impedance()
    got = synthesize(sp, method="series-parallel", domain="electrical")
    assert got.network.is_series_parallel and got.network.element_count == 5
    assert got.network.impedance() == sp
    got = synthesize(br, method="bridge", domain="electrical")
    assert not got.network.is_series_parallel and got.network.element_count == 5
    assert got.network.impedance() == br
    with pytest.raises(NotRealisableError, match="no bridge R, L, C network of at most five"):
        synthesize(sp, method="bridge", domain="electrical")
    with pytest.raises(NotRealisableError, match="no series-parallel R, L, C network of at most"):
        synthesize(br, method="series-parallel", domain="electrical")
    runner = CliRunner()
    res = runner.invoke(app, ["synth", str(br), "--method", "series-parallel", "--json"])
    assert res.exit_code == 5, res.output
    res = runner.invoke(app, ["synth", str(br), "--method", "bridge", "--json"])
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["element_count"] == 5
