"""Five-element Wheatstone bridges for biquadratic impedances (``method="bridge"``).

Independent references used here:

* the bridge (s^2 + s + 1)/(s^2 + s + 4) = R 1/2 (1-a), L 1/2 (1-b), L 1/2 (a-0), R 1/2 (b-0),
  C 1 (a-b), verified exactly by another engineer;
* the symmetric bridge family L (1-a), R (1-b), R (a-0), L (b-0), C = 1/E (a-b), whose impedance
  (derived here by hand from the bridge formula) is
  ``(2 L R s^2 + L E s + R E)/(L s^2 + R s + 2 E)``: a minimum function on the boundary
  ``b e = (sqrt(a f) - sqrt(c d))^2`` (``a f = 4 L R E``, ``c d = L R E``, ``b e = L R E``);
* numpy nodal evaluation of the realised graph (``Network.admittance_at``), not the symbolic
  nodal analysis;
* random bridges with two reactive elements and rational values (the round trip).
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Sequence
from fractions import Fraction

import numpy as np
import pytest
import sympy

from netsynth import Immittance
from netsynth.errors import NotRealisableError
from netsynth.network import Network
from netsynth.synthesis import synthesize
from netsynth.synthesis.bridge import bridge, bridge_classes, bridge_network, bridge_quick

Q = sympy.Rational
W = np.logspace(-2, 2, 41)


def numeric_check(network: Network, z: Immittance, rtol: float = 1e-7) -> None:
    """The network's admittance by numpy nodal analysis against 1/z(jw)."""
    got = network.admittance_at(1j * W)
    want = 1.0 / np.asarray(z(1j * W), dtype=complex)
    assert np.allclose(got, want, rtol=rtol, atol=0)


def min_function(L: sympy.Expr, R: sympy.Expr, E: sympy.Expr) -> Immittance:
    return Immittance([2 * L * R, L * E, R * E], [L, R, 2 * E])


def test_symmetric_family_is_on_the_minimum_boundary() -> None:
    for L, R, E in [(Q(1, 2), Q(1, 2), 1), (1, 4, 1), (2, 1, 2)]:
        z = min_function(Q(L), Q(R), Q(E))
        a, b, c = (z.numerator.all_coeffs() + [0, 0, 0])[:3]
        d, e, f = (z.denominator.all_coeffs() + [0, 0, 0])[:3]
        assert sympy.simplify(b * e - (sympy.sqrt(a * f) - sympy.sqrt(c * d)) ** 2) == 0


def test_known_minimum_function_exactly() -> None:
    z = Immittance([1, 1, 1], [1, 1, 4])
    res = synthesize(z, "bridge", domain="electrical")
    assert res.verified and res.verification.exact
    assert res.element_count == 5 and res.transformers == 0
    assert res.network.impedance() == z
    values = sorted(str(e.exact_value) for e in res.network.elements())
    assert values == ["1", "1/2", "1/2", "1/2", "1/2"]
    numeric_check(res.network, z)
    # the known bridge itself, built here, has the same impedance (independent check)
    known = bridge_network(("R", "L", "L", "R", "C"), [Q(1, 2), Q(1, 2), Q(1, 2), Q(1, 2), 1])
    assert known.impedance() == z


def test_auto_now_prefers_the_bridge() -> None:
    z = Immittance([1, 1, 1], [1, 1, 4])
    res = synthesize(z, "auto", domain="electrical")
    assert res.method == "bridge"
    assert res.element_count <= 5 and res.transformers == 0
    numeric_check(res.network, z)


@pytest.mark.slow
@pytest.mark.parametrize(
    "L, R, E",
    [(2, 2, 4), (1, 2, 3), (Q(1, 2), Q(1, 2), 4), (3, 1, 1)],
)
def test_minimum_functions_on_the_boundary(L: int, R: int, E: int) -> None:
    z = min_function(Q(L), Q(R), Q(E))
    real = bridge(z)
    net = real.network
    assert net.element_count == 5 and net.reactive_count == 3
    assert net.impedance() == z  # exact rational values
    numeric_check(net, z)
    # and the dual (1/Z, also a minimum function) by the dual bridge
    zd = z.reciprocal()
    netd = bridge(zd).network
    assert netd.element_count == 5 and netd.impedance() == zd
    numeric_check(netd, zd)


def test_regular_target_still_series_parallel_under_auto() -> None:
    z = Immittance([3, 5], [1, 1]).cancel()  # first order: bridge does not apply
    assert synthesize(z, "auto", domain="electrical").method == "series-parallel"
    z2 = Immittance([1, 3, 1], [1, 1, 1])  # regular biquadratic
    res = synthesize(z2, "auto", domain="electrical")
    assert res.method == "series-parallel" and res.element_count <= 4
    names = [c[0] for c in res.candidates]
    # a five-element bridge cannot beat four elements, so auto does not try it (floor (0, 5, 2))
    assert "bridge" not in names
    assert synthesize(z2, "bridge", domain="electrical").element_count == 5  # though one exists


@pytest.mark.slow
def test_random_round_trip() -> None:
    rng = random.Random(20110601)
    done = 0
    while done < 6:
        kinds = rng.choice(bridge_classes(2))
        values = [Q(rng.randint(1, 9), rng.randint(1, 4)) for _ in range(5)]
        z = bridge_network(kinds, values).impedance()
        if z.degree != 2:
            continue
        res = synthesize(z, "bridge", domain="electrical")
        assert res.verified
        assert res.element_count == 5 and res.reactive_count == 2
        numeric_check(res.network, z, rtol=1e-6)
        done += 1


def test_bad_input() -> None:
    rc3 = Immittance([1, 12, 44, 48], [1, 9, 23, 15])  # (s+2)(s+4)(s+6)/((s+1)(s+3)(s+5))
    # an exact bicubic is decided over the five-element bridges (none realises this RC one)
    with pytest.raises(NotRealisableError, match="no bridge R, L, C network of at most five"):
        bridge(rc3)
    with pytest.raises(NotRealisableError, match="biquadratic .* has degree 3"):
        bridge(Immittance([1.0, 12.0, 44.0, 48.0], [1.0, 9.0, 23.0, 15.0]))  # floats: refused
    with pytest.raises(NotRealisableError, match="degree 1"):
        bridge(Immittance([3, 5], [1, 1]))
    # a minimum function no bridge was found for: test_no_bridge_is_proved_for_an_exact_target


def test_classes() -> None:
    # kind assignments up to the bridge's four symmetries, counted by Burnside's lemma: with r
    # reactive arms, (|fixed by identity| + 3 |fixed by each involution|) / 4, where each
    # involution swaps two pairs of arms and fixes the diagonal
    for r, expected in ((2, 13), (3, 26), (4, 23)):
        fixed = 0
        for perm in ((0, 1, 2, 3, 4), (1, 0, 3, 2, 4), (2, 3, 0, 1, 4), (3, 2, 1, 0, 4)):
            for kinds in itertools.product("RLC", repeat=5):
                if sum(k != "R" for k in kinds) == r and all(
                    kinds[perm[i]] == kinds[i] for i in range(5)
                ):
                    fixed += 1
        assert fixed % 4 == 0 and fixed // 4 == expected == len(bridge_classes(r))


def test_search_without_the_closed_form(monkeypatch: pytest.MonkeyPatch) -> None:
    """The numerical search (made exact) finds the known bridge on its own."""
    from netsynth.synthesis import bridge as bridge_module

    monkeypatch.setattr(bridge_module, "_symmetric_minimum_bridge", lambda nc, dc: None)
    for z in (Immittance([1, 1, 1], [1, 1, 4]), min_function(Q(1), Q(2), Q(3)).reciprocal()):
        real = bridge_module.bridge(z)
        assert real.network.element_count == 5 and real.network.impedance() == z
        assert any("fit exactly with rational values" in step for step in real.steps)
        assert any("proved that none fits" in step for step in real.steps)  # two reactive
        numeric_check(real.network, z)


def test_float_target_and_mechanical_domain() -> None:
    zf = Immittance([1.0, 1.0, 1.0], [1.0, 1.0, 4.0])
    res = synthesize(zf, "bridge", domain="electrical")
    assert res.verified and not res.verification.exact and res.element_count == 5
    numeric_check(res.network, zf, rtol=1e-6)
    # mechanical admittance (s^2 + s + 4)/(s^2 + s + 1): springs, dampers and an inerter
    mech = synthesize(Immittance([1, 1, 4], [1, 1, 1]), "auto")
    assert mech.method == "bridge" and mech.verification.exact
    assert sorted(e.kind for e in mech.network.elements()) == [
        "damper",
        "damper",
        "inerter",
        "spring",
        "spring",
    ]


def test_no_bridge_is_proved_for_an_exact_target() -> None:
    z = Immittance([1, 2, 1], [1, 2, 9])  # a minimum function: b e = (sqrt(a f) - sqrt(c d))^2
    with pytest.raises(NotRealisableError, match="proved by an exact Groebner-basis decision") as e:
        bridge(z)
    assert "bott-duffin" in str(e.value)  # and the message names the method that does apply
    # a float target is searched numerically only, and the message says so
    with pytest.raises(NotRealisableError, match="not a proof"):
        bridge(Immittance([1.0, 2.0, 1.0], [1.0, 2.0, 9.0]))


@pytest.mark.slow
def test_proof_agrees_with_an_independent_numerical_search() -> None:
    """No class fits (s^2 + 2 s + 1)/(s^2 + 2 s + 9) in a multi-start search written here: scipy's
    least squares (MINPACK's Levenberg-Marquardt) on the relative error of the bridge formula at
    three frequencies, evaluated with numpy. Where a trial point makes the bridge formula's
    denominator vanish (an arm pair at resonance), the residual is a large finite number: such a
    point is no fit, and MINPACK needs finite values."""
    from scipy.optimize import least_squares

    rng = np.random.default_rng(5)
    for r in (2, 3, 4):
        for kinds in bridge_classes(r):

            def coeffs(u: np.ndarray, kinds: tuple[str, ...] = kinds) -> np.ndarray:
                x = np.exp(np.clip(u, -30.0, 30.0))
                w = np.array([0.3, 1.0, 3.0]) * 1j
                zs = [
                    x[i] if k == "R" else x[i] * w if k == "L" else x[i] / w
                    for i, k in enumerate(kinds)
                ]
                z1, z2, z3, z4, z5 = zs
                num = z1 * z2 * (z3 + z4) + z3 * z4 * (z1 + z2) + z5 * (z1 + z3) * (z2 + z4)
                den = (z1 + z2) * (z3 + z4) + z5 * (z1 + z2 + z3 + z4)
                want = (w**2 + 2 * w + 1) / (w**2 + 2 * w + 9)
                with np.errstate(divide="ignore", invalid="ignore"):
                    rel = num / den / want - 1.0
                out = np.concatenate([rel.real, rel.imag])
                return np.where(np.isfinite(out), out, 1e6)

            best = min(
                np.max(np.abs(least_squares(coeffs, rng.normal(0, 1.5, 5), method="lm").fun))
                for _ in range(12)
            )
            assert best > 1e-6, (kinds, best)


def test_exact_rational_values_preferred_to_floats() -> None:
    # built from C 1/7 (1-a), R 8/5 (1-b), R 2 (a-0), R 6 (b-0), C 1 (a-b); the numerical search
    # lands on another (irrational) point of this class, the exact decision finds the rational one
    z = Immittance([96, 944, 266], [64, 328, 35])
    known = bridge_network(("C", "R", "R", "R", "C"), [7, Q(8, 5), 2, 6, 1])
    assert known.impedance() == z
    net = bridge(z).network
    assert all(e.exact_value.is_Rational for e in net.elements())
    assert net.impedance() == z


@pytest.mark.slow
def test_non_regular_bridge_impedances_are_found() -> None:
    """Bridges with rational values whose impedance is a non-regular biquadratic (Jiang & Smith
    2011: no series-parallel network with two reactive elements realises it) are found again.
    With this seed, about one random bridge in twenty is non-regular."""
    from netsynth.positive_real import check_positive_real

    rng = random.Random(7)
    found = 0
    for _ in range(400):
        kinds = rng.choice(bridge_classes(rng.choice((2, 3))))
        values = [Q(rng.randint(1, 20), rng.randint(1, 20)) for _ in range(5)]
        z = bridge_network(kinds, values).impedance().cancel()
        coeffs = z.numerator.all_coeffs() + z.denominator.all_coeffs()
        if z.degree != 2 or len(coeffs) != 6 or 0 in coeffs:
            continue
        if check_positive_real(z).regular:
            continue
        real = bridge(z)
        assert real.network.element_count == 5 and real.network.reactive_count <= 3
        numeric_check(real.network, z, rtol=1e-6)
        found += 1
        if found == 3:
            break
    assert found == 3


# Six elements built on a bridge. The two exact targets are impedances of six-element networks
# built here with small integer values (so a realisation is known by construction); for both,
# the five-element bridge decision and the six-element series-parallel proof show that no
# smaller bridge and no six-element series-parallel network exists (checked once, 100 s each).
SIX_BRIDGE = [
    (Immittance([12, 5, 6], [28, 13, 3]), "bridge(1a: C1, 1b: R1, a0: R2, b0: C2, ab: R3 | L1)"),
    (Immittance([100, 22, 5], [10, 27, 7]), "bridge(1a: L1, 1b: R1, a0: R2, b0: L2, ab: R3 | C1)"),
]


@pytest.mark.slow
@pytest.mark.parametrize("z, shape", SIX_BRIDGE)
def test_six_element_bridge_realises_exactly(z: Immittance, shape: str) -> None:
    from netsynth.synthesis.core import DeferredSearch

    with pytest.raises(DeferredSearch) as info:  # auto's quick pass leaves the search for later
        bridge_quick(z)
    assert info.value.floor == (0, 6, 2)
    real = bridge(z)
    net = real.network
    assert (net.element_count, net.reactive_count) == (6, 3)
    assert net.impedance() == z  # exact: the values are rationals
    six = _six_line(real.steps)
    assert shape in six and "exact rational values" in six
    assert len(real.steps) == real.steps.index(six) + 1 + 6  # then one line per element
    for line, el in zip(real.steps[-6:], _leaf_values(net), strict=True):
        assert Fraction(line.split(" = ")[1].split()[0]) == el  # exact, as in the network
    numeric_check(net, z, rtol=1e-12)


def _leaf_values(net: Network) -> list[Fraction]:
    return [Fraction(str(el.exact_value)) for el in net.elements()]


def _six_line(steps: Sequence[str]) -> str:
    return next(line for line in steps if line.startswith("6 elements:"))


@pytest.mark.slow
def test_six_element_bridge_for_a_target_that_needs_seven_series_parallel() -> None:
    # (7s^2+9s+2)/(4s^2+s+4) needs seven elements in series-parallel form (proved in
    # test_synthesis_series_parallel); R + a five-element bridge does it with six. Its values
    # are a double root of the coefficient equations, proved on the hidden-mode system (the
    # mode at s = -0.162684, as a 60-digit root and the exact decision found); the network
    # holds them as floats, so it is verified to a tolerance, and checked here by nodal analysis.
    z = Immittance([7, 9, 2], [4, 1, 4])
    res = synthesize(z, "bridge", domain="electrical")
    assert (res.network.element_count, res.network.reactive_count) == (6, 3)
    assert res.verification.passed and res.verification.rel_error < 1e-12
    numeric_check(res.network, z, rtol=1e-10)
    six = _six_line(res.steps)
    assert "R1 + bridge(" in six and "hidden natural mode, at s = -0.162684" in six
    assert "not proved" not in six
    assert res.steps[-6].startswith("  resistor R1 = 0.14027109239")


@pytest.mark.slow
def test_six_element_bridge_for_a_float_target() -> None:
    # the same target as floats: the same network, and the steps say that the proof is about
    # the coefficients read as rationals while the network is checked against the floats
    z = Immittance([7.0, 9.0, 2.0], [4.0, 1.0, 4.0])
    res = synthesize(z, "bridge", domain="electrical")
    assert (res.network.element_count, res.network.reactive_count) == (6, 3)
    assert "R1 + bridge(" in _six_line(res.steps)
    assert any(line.startswith("  (a float target") for line in res.steps)
    assert res.verification.passed and not res.verification.exact
    numeric_check(res.network, z, rtol=1e-10)


def test_a_repeated_six_element_search_reuses_its_fits(monkeypatch: pytest.MonkeyPatch) -> None:
    """The same scaled target searched twice (an exact target, then the same one as floats)
    fits each shape once: the second search takes every fit from the first and gives the same
    answer; a different target is fitted afresh."""
    from netsynth.synthesis import _numeric_fit
    from netsynth.synthesis.bridge import six_element_candidates

    monkeypatch.setenv("NETSYNTH_WORKERS", "1")  # in this process, so the calls can be counted
    monkeypatch.setattr(_numeric_fit, "_FITS", {})
    calls: list[object] = []
    fit_one = _numeric_fit._fit_one

    def counted(job: object) -> object:
        calls.append(job)
        return fit_one(job)  # type: ignore[arg-type]

    monkeypatch.setattr(_numeric_fit, "_fit_one", counted)
    exact = _numeric_fit.unit_scale(Immittance([1, 2, 1], [1, 2, 9]))
    floats = _numeric_fit.unit_scale(Immittance([1.0, 2.0, 1.0], [1.0, 2.0, 9.0]))
    assert (exact.num, exact.den, exact.w0) == (floats.num, floats.den, floats.w0)
    matching = six_element_candidates(exact.num, exact.den)[:3]
    first, _ = _numeric_fit.search(matching, exact)
    assert len(calls) == 3
    again, _ = _numeric_fit.search(matching, floats)
    assert len(calls) == 3 and again == first
    other = _numeric_fit.unit_scale(Immittance([1, 3, 1], [1, 2, 9]))
    _numeric_fit.search(six_element_candidates(other.num, other.den)[:2], other)
    assert len(calls) == 5
