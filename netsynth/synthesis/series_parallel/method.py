"""The ``"series-parallel"`` method itself: :func:`series_parallel` and its quick variant for
``auto``, the degree 0 and 1 answers, the Bott-Duffin fall-back and the verification.

Part of :mod:`netsynth.synthesis.series_parallel` (the last layer: it builds on all the others).
"""

from __future__ import annotations

from typing import Any

from ...errors import InvalidValueError, NotRealisableError, VerificationError
from ...network import Network
from ...rational import Immittance, as_immittance
from .. import _budget
from .._checks import checked_impedance
from .._results import DeferredSearch, Realisation
from .biquadratic import _BOTT_DUFFIN, _biquadratic, _fractions
from .closed_forms import _first_order
from .surds import _Q
from .trees import _OPEN, _count, _describe, _network

__all__: list[str] = ["series_parallel", "series_parallel_quick"]

_POLICIES = ("float", "exact")


def series_parallel_quick(z: Immittance, *, irrational: str = "float") -> Realisation:
    """:func:`series_parallel` without the exhaustive six-element search, for ``auto``.

    Raises :class:`~netsynth.synthesis.core.DeferredSearch` (floor: six elements, three
    reactive) where that search is all that is left, so that ``auto`` runs it only when no
    other method has found a network of six or fewer elements.
    """
    return series_parallel(z, irrational=irrational, exhaustive=False)


def series_parallel(
    z: Immittance, *, irrational: str = "float", exhaustive: bool = True
) -> Realisation:
    """The smallest series-parallel R, L, C network realising a biquadratic (or simpler) impedance.

    The ``"series-parallel"`` method of :func:`netsynth.synthesis.synthesize`; see the module
    notes for the families covered, how minimality is established and the exactness policy.

    Parameters
    ----------
    z : Immittance
        Electrical impedance ``V/I`` in ohm (for a mechanical target, the force-current analogue
        of the mechanical admittance inverse, as :func:`synthesize` passes it), positive-real,
        McMillan degree at most 2, numeric coefficients; or an exact bicubic (degree 3, rational
        coefficients), for which every series-parallel shape of at most five elements is decided
        (:func:`netsynth.synthesis.catalogue.decide_bicubic`).
    irrational : {"float", "exact"}
        How element values that are not rational are returned: floats (default), or exact sympy
        square roots (slow to verify; roots of cubics stay floats).
    exhaustive : bool
        For an exact non-regular biquadratic outside the six-element closed forms, decide every
        six-element shape exactly (default; up to a minute) so that the answer is a network or
        a proof that none with six or fewer elements exists. False skips that search.

    Returns
    -------
    Realisation
        The network (R in ohm, L in H, C in F) and the steps: the class of ``Z``, the constructive
        upper bound, and every smaller candidate eliminated with its reason.

    Raises
    ------
    NotPositiveRealError
        When ``z`` is not positive-real.
    NotRealisableError
        When ``z`` has degree above 2 (an exact bicubic: when no series-parallel network of at
        most five elements realises it) or is zero (a short circuit). Every biquadratic gets a
        network: where no family covers it, the Bott-Duffin one (see the module notes).
    InvalidValueError
        For free parameters or an unknown ``irrational`` policy.

    Examples
    --------
    >>> from netsynth import Immittance
    >>> from netsynth.synthesis.series_parallel import series_parallel
    >>> str(series_parallel(Immittance([3, 5], [1, 1])).network)   # (3 s + 5)/(s + 1)
    'R(3) + (R(2) | C(0.5))'
    """

    if irrational not in _POLICIES:
        raise InvalidValueError(
            f"irrational must be one of {', '.join(_POLICIES)}, got {irrational!r}"
        )
    given = as_immittance(z, what="z")
    if given.is_exact and not given.free_symbols and not given.is_zero and given.degree == 3:
        return _bicubic(given)
    if not given.free_symbols and not given.is_zero and given.degree > 2:
        raise NotRealisableError(  # before the positive-real test, which is slow at high degree
            f"the series-parallel method handles biquadratic (degree <= 2) targets; Z = {given} "
            f"has degree {given.degree}. Use method 'bott-duffin' or 'bott-duffin-simplified' "
            "(transformerless, any degree), 'brune' (with transformers), or 'foster1'/'cauer1' "
            "for LC, RC and RL functions"
        )
    z, report = checked_impedance(given)
    if z.is_zero:
        raise NotRealisableError(
            "Z = 0 is a short circuit, which no network of elements realises; expected a "
            "non-zero impedance"
        )
    cut: list[str] = []  # why the time budget cut the search, if it did
    policy = irrational if z.is_exact else "inexact"
    degree = z.degree
    steps = [
        f"target impedance Z(s) = {z} (electrical, ohm; for a mechanical target its mobility "
        f"v/F under the force-current analogy), McMillan degree {degree}"
    ]
    if degree > 2:
        raise NotRealisableError(
            f"the series-parallel method handles biquadratic (degree <= 2) targets; Z = {z} has "
            f"degree {degree}. Use method 'bott-duffin' or 'bott-duffin-simplified' "
            "(transformerless, any degree), 'brune' (with transformers), or 'foster1'/'cauer1' "
            "for LC, RC and RL functions"
        )
    if degree < 2:
        num, den = z.numerator, z.denominator
        sign = 1 if den.LC() > 0 else -1
        n1, n0 = (_Q(sign * x) for x in _fractions(num, 2))
        d1, d0 = (_Q(sign * x) for x in _fractions(den, 2))
        low = _first_order(n1, n0, d1, d0)
        if low is None or low[0] == _OPEN:  # pragma: no cover - excluded by the PR test
            raise NotRealisableError(f"{z} is not a first-order positive-real impedance")
        tree, why = low
        steps.append(f"degree {degree}: {why}")
        family = "first order" if degree else "constant"
    else:
        found, family = _biquadratic(z, report, steps, exhaustive, cut)
        if found is None and family.startswith(_BOTT_DUFFIN):
            with _budget.grace():  # a tenth of a second: the cut search still gives a network
                done = _bott_duffin_result(z, family.removeprefix(_BOTT_DUFFIN), steps)
            return Realisation(done.network, done.steps, cut_short=cut[0] if cut else None)
        if found is None:
            raise DeferredSearch(_not_covered_message(z, report), floor=(0, 6, 3))
        tree = found
    network = _network(tree, policy)
    n, r = _count(tree)
    steps.append(f"result ({family}): {_describe(tree)}; {n} elements, {r} reactive")
    _verify(network, z)
    steps.append("verified: the network's impedance equals Z" + (
        " exactly" if z.is_exact and all(_is_exact_value(e.value) for e in network.elements())
        else " to rtol 1e-9 (float element values)"))  # fmt: skip
    return Realisation(network, tuple(steps), cut_short=cut[0] if cut else None)


def _bott_duffin_result(z: Immittance, fewest: str, steps: list[str]) -> Realisation:
    """The Bott-Duffin network of ``z`` as the series-parallel result, with its own steps.

    Bott and Duffin's construction (J. Appl. Phys. 20, 816, 1949) only ever connects parts in
    series or in parallel, so for a biquadratic it is a series-parallel network; ``fewest`` says
    what is proved of its element count (it is appended to the result step)."""
    from ..bott_duffin import bott_duffin

    done = bott_duffin(z)
    network = done.network
    if not network.is_series_parallel:  # pragma: no cover - the construction is series-parallel
        raise VerificationError(f"the Bott-Duffin network {network} is not series-parallel")
    _verify(network, z)
    steps.append("no smaller family covers Z: the Bott-Duffin construction (series-parallel)")
    steps += [f"  {step}" for step in done.steps]
    steps.append(
        f"result (Bott-Duffin network; {fewest}): {network}; {network.element_count} "
        f"elements, {network.reactive_count} reactive"
    )
    return Realisation(network, tuple(steps))


def _is_exact_value(v: Any) -> bool:
    return not isinstance(v, float)


def _bicubic(given: Immittance) -> Realisation:
    """An exact bicubic: the fewest-element series-parallel network of at most five elements
    (:func:`netsynth.synthesis.catalogue.decide_bicubic`, every such shape decided exactly), or
    the proof that none exists."""
    from ..catalogue._bicubic import realise_bicubic

    z, _ = checked_impedance(given)
    network, steps = realise_bicubic(
        z,
        series_parallel=True,
        bridges=False,
        advice="beyond five elements the series-parallel method handles biquadratics only. Use "
        "'bott-duffin' or 'bott-duffin-simplified' (transformerless, any degree), "
        "'partial-fraction', or 'brune' (with transformers)",
    )
    _verify(network, z)
    return Realisation(network, (*steps, "verified: the network's impedance equals Z exactly"))


def _verify(network: Network, z: Immittance) -> None:
    got = network.impedance()
    ok = (got == z) if (got.is_exact and z.is_exact) else got.isclose(z, rtol=1e-9)
    if not ok:  # pragma: no cover - a failed verification is a bug here
        raise VerificationError(
            f"series-parallel synthesis produced {network}, whose impedance {got} is not {z}; "
            "please report this"
        )


def _not_covered_message(z: Immittance, report: Any) -> str:
    """Why the quick variant stops: a non-regular target outside the closed forms, whose
    exhaustive six-element search (about a minute) was not run."""
    if report.regular:  # pragma: no cover - the regular construction always applies
        return (
            f"Z = {z} is a regular biquadratic but no construction applied; this is a bug in "
            "netsynth.synthesis.series_parallel, please report it"
        )
    return (
        f"Z = {z} is a non-regular positive-real biquadratic (Jiang & Smith 2011): no "
        "series-parallel network with two reactive elements realises it, and none with five or "
        "fewer elements does; it lies outside the six-element three-reactive closed forms "
        "(R0 + N5, R0 + dual(N5), (R3 | (R1 + L1)) + (C1 | (R2 + L2)), "
        "(R1 | L1) + (C1 | (R3 + (R2 | L2))), (R1 | L1) + ((R3 + C1) | (R2 + L2)), "
        "(R1 | L1) + (R3 | C1 | (R2 + L2)), with N5 = (R1 | L1) + (C1 | (R2 + L2)), their duals "
        "and frequency-inverses), and the exhaustive six-element search was not run. Use method "
        "'bridge' (five- and six-element bridges), 'bott-duffin' or 'bott-duffin-simplified' "
        "(transformerless, any positive-real function) or 'brune' (with a perfectly coupled "
        "transformer)"
    )
