"""Private: decide every exact bicubic impedance on the R, L, C networks of at most five elements.

:func:`decide_bicubic` takes an exact impedance ``Z = N/D`` of McMillan degree three and returns
the network with the fewest elements, then the fewest reactive elements, among *every* R, L, C
network of at most five elements, or a proof that none of them realises ``Z`` (so that a
transformerless realisation needs six or more elements).

The candidates
--------------
A network's impedance has degree at most its number of reactive elements, so a bicubic needs
three or more. Every two-terminal R, L, C network of at most five elements is, after merging
two elements of one kind in series or in parallel (which gives a smaller network of the same
impedance), either one of the irreducible series-parallel shapes of
:func:`netsynth.synthesis._sp_catalogue.shapes` (``n <= 5``) or a five-element Wheatstone
bridge: a two-terminal network is series-parallel exactly when its graph with the port edge
added has no ``K4`` minor (Duffin, "Topology of series-parallel networks", J. Math. Anal. Appl.
10, 1965), and with six edges that graph is ``K4`` itself. Bridges equal under the bridge's
port-preserving symmetries are one shape (:data:`netsynth.synthesis._bridge_arms._SYMMETRIES`).
The candidates are those whose structural degree (:func:`~netsynth.synthesis._sp_catalogue.
shape_orders`) is three or more: the degree of ``P/Q`` can fall below the structural degree at
special values (``P`` and ``Q`` sharing a root), never rise above it, so shapes of structural
degree 4 or 5 are candidates too (their fit finds such values or proves there are none). There
are 453 (:func:`candidates`): 4 of three elements, 48 of four, 401 of five (348
series-parallel shapes and 53 bridge classes); Wang & Chen (2021) list the 22 series-parallel and 11
non-series-parallel configurations that cover the realisability conditions of the
five-element networks for bicubics with no pole or zero on the imaginary axis or at infinity;
the list here is every network of at most five elements, so it holds theirs (and the
four-element and special-case networks) without relying on their conditions. No reduction by
duality (``Z -> 1/Z``) or frequency inversion (``s -> 1/s``) is made: each shape is fitted to
this one target, so a transformed target would cost the same fits.

The filter
----------
Every coefficient of ``P`` and ``Q`` is a polynomial in the element parameters with non-negative
coefficients (Kirchhoff's tree sums), so at positive values no coefficient vanishes: the lowest
and highest powers of ``s`` in ``P`` and ``Q`` are those of the structure, and a shape realises
``Z`` only if its orders at ``s = 0`` and ``s = inf`` (pole, zero or finite) are ``Z``'s. This
filter builds no polynomial. It leaves 63 shapes for a bicubic finite and non-zero at both ends,
and 41 to 69 for each of the other eight combinations.

The decision
------------
The remaining shapes are tried in the order of ``auto``'s ranking: fewest elements, then fewest
reactive elements, series-parallel before bridges (the registry's order of ties). Each is
decided exactly by :func:`netsynth.synthesis._sp_catalogue.fit_shape` (the coefficient
equations ``P D - Q N = 0``, their factors that cannot vanish at positive values dropped, a
Groebner basis saturated against zero values, FGLM, exact real roots:
:mod:`netsynth.synthesis._exact_fit`). The first shape of the first rank that fits is the
answer; it is minimal when every shape of every better rank was *decided* not to fit. A shape
whose solution set is a continuum in which no positive point was found and none was excluded
(``Fit.decided`` False) leaves its rank undecided: then no minimality is claimed.

Special cases (a pole or zero at ``s = 0``, at infinity or on the imaginary axis)
----------------------------------------------------------------------------------
Wang & Chen (2021) treat these first: there the bicubic's Foster removal of the pole (or of the
zero, from ``1/Z``) leaves a biquadratic (or lower), whose realisation with a reactive element
(or an LC pair) in series or in parallel gives a realisation. Here they need no separate
argument for the claim made: the candidate list above is every network of at most five
elements whatever ``Z``'s poles and zeros are, and the filter only uses the orders at ``0`` and
``inf``, so the decision (a network of at most five elements, or the proof that none exists) is
complete for them too. What is *not* proved here is the minimal number of elements beyond five:
when no network of five or fewer elements fits, ``auto`` goes on with its other methods, whose
answer carries no minimality claim.

References
----------
K. Wang and M. Z. Q. Chen, "Passive mechanical realizations of bicubic impedances with no more
than five elements for inerter-based control design", arXiv:2108.10482, 2021 (the special case
of a pole or zero on the imaginary axis or at infinity first, then 22 series-parallel and 11
non-series-parallel five-element configurations covering the conditions; as read in its
abstract).
"""

from __future__ import annotations

import functools
import itertools
from dataclasses import dataclass
from typing import Any

import sympy

from ...errors import NotRealisableError
from ...rational import Immittance
from .. import _budget
from .. import _sp_catalogue as cat

__all__ = [
    "BicubicCandidate",
    "BicubicDecision",
    "candidates",
    "decide_bicubic",
    "realise_bicubic",
    "target_orders",
]


@dataclass(frozen=True)
class BicubicCandidate:
    """One network shape that can have a bicubic impedance.

    Attributes
    ----------
    shape : Shape
        A :mod:`netsynth.synthesis._sp_catalogue` shape (a bridge is ``("B", arms)``).
    elements, reactive : int
        Its numbers of elements and of inductors and capacitors.
    bridge : bool
        True for a five-element Wheatstone bridge, False for a series-parallel shape.
    orders : tuple of int
        ``(order_at_zero, order_at_infinity, structural degree)`` of
        :func:`~netsynth.synthesis._sp_catalogue.shape_orders`.
    """

    shape: Any
    elements: int
    reactive: int
    bridge: bool
    orders: tuple[int, int, int]

    @property
    def rank(self) -> tuple[int, int, int]:
        """``auto``'s order: elements, reactive elements, series-parallel before bridges."""
        return (self.elements, self.reactive, 1 if self.bridge else 0)


@functools.cache
def candidates() -> tuple[BicubicCandidate, ...]:
    """Every R, L, C network shape of at most five elements whose impedance can have degree
    three (module notes), in ``auto``'s order (:attr:`BicubicCandidate.rank`, then ``repr``).
    Built on first use and cached; 453 shapes."""
    out = []
    for n in range(3, 6):
        for sh in cat.shapes(n):
            orders = cat.shape_orders(sh)
            if orders[2] >= 3:
                reactive = n - cat.leaf_kinds(sh).count("R")
                out.append(BicubicCandidate(sh, n, reactive, False, orders))
    bridges = set()
    for arms in itertools.product("RLC", repeat=5):
        if sum(a != "R" for a in arms) >= 3:
            bridges.add(cat._bridge(arms))
    for sh in bridges:
        orders = cat.shape_orders(sh)
        if orders[2] >= 3:
            reactive = 5 - cat.leaf_kinds(sh).count("R")
            out.append(BicubicCandidate(sh, 5, reactive, True, orders))
    return tuple(sorted(out, key=lambda c: (c.rank, repr(c.shape))))


def target_orders(z: Immittance) -> tuple[int, int]:
    """``(order_at_zero, order_at_infinity)`` of ``z``: +1 for a zero, -1 for a pole, 0 for a
    finite non-zero value, as :func:`~netsynth.synthesis._sp_catalogue.shape_orders` counts
    them (lowest power of ``N`` minus that of ``D``; ``deg N - deg D``)."""
    c = z.cancel()

    def low(coeffs: tuple[Any, ...]) -> int:
        return next(i for i, v in enumerate(reversed(coeffs)) if v != 0)

    return low(c.num_coeffs) - low(c.den_coeffs), c.num_degree - c.den_degree


@functools.cache
def _rings(n: int) -> tuple[Any, Any]:
    """``QQ[x0..x{n-1}, s]`` for the shapes' impedances and ``QQ[t, x0..x{n-1}]`` (graded
    reverse lexicographic) for their coefficient equations: sparse polynomials, about twenty
    times faster than sympy expressions for what :func:`_excluded` does."""
    from sympy import QQ
    from sympy.polys.orderings import grevlex
    from sympy.polys.rings import ring

    names = [f"x{i}" for i in range(n)]
    return ring([*names, "s"], QQ)[0], ring(["t", *names], QQ, grevlex)[0]


@functools.cache
def _ring_pq(shape: Any) -> tuple[tuple[Any, ...], tuple[Any, ...]]:
    """The coefficients of ``P`` and ``Q`` of ``shape`` (lowest power of ``s`` first), as
    polynomials in the parameters of :func:`~netsynth.synthesis._sp_catalogue.shape_polys`
    (resistance, inductance, elastance; depth-first), in the equation ring of :func:`_rings`."""
    n = len(cat.leaf_kinds(shape))
    ps, eq = _rings(n)
    gens = iter(ps.gens[:n])
    s = ps.gens[n]

    def leaf(kind: str) -> tuple[Any, Any]:
        x = next(gens)
        return {"R": (x, ps.one), "L": (x * s, ps.one), "C": (x, s)}[kind]

    P, Q = cat.impedance_walk(shape, leaf)

    def split(poly: Any) -> tuple[Any, ...]:
        out: dict[int, Any] = {}
        for monom, coeff in poly.terms():
            term = eq.from_dict({(0, *monom[:n]): coeff})
            out[monom[n]] = out.get(monom[n], eq.zero) + term
        low = min(out)
        return tuple(out.get(k, eq.zero) for k in range(low, max(out) + 1))

    pc, qc = split(P), split(Q)
    shift = min(_low(P, n), _low(Q, n))  # the common power of s, as shape_polys removes it
    pad_p, pad_q = _low(P, n) - shift, _low(Q, n) - shift
    return (eq.zero,) * pad_p + pc, (eq.zero,) * pad_q + qc


def _low(poly: Any, n: int) -> int:
    return min(m[n] for m in poly.monoms())


def _one_sign(p: Any) -> bool:
    cs = p.coeffs()
    return all(c > 0 for c in cs) or all(c < 0 for c in cs)


def _positive_part(e: Any, n: int) -> Any:
    """``e`` without its factors that cannot vanish at positive parameters (a monomial, or a
    polynomial whose coefficients have one sign), None when nothing is left: step 0 of
    :mod:`netsynth.synthesis._exact_fit`, on ring elements."""
    if e.is_ground:
        return None
    lows = [min(m[i] for m in e.monoms()) for i in range(n + 1)]  # t never occurs
    if any(lows):
        e = e.quo_term((tuple(lows), e.ring.domain.one))
    if _one_sign(e):
        return None
    kept = [f for f, _ in e.factor_list()[1] if not f.is_ground and not _one_sign(f)]
    if not kept:
        return None
    out = kept[0]
    for f in kept[1:]:
        out = out * f
    return out


def _excluded(shape: Any, num: list[Any], den: list[Any]) -> str | None:
    """Why ``shape`` cannot realise ``num/den`` (coefficients highest power first), when a
    quick exact argument shows it; None when it does not (then
    :func:`~netsynth.synthesis._sp_catalogue.fit_shape` decides).

    The arguments are those of :func:`netsynth.synthesis._exact_fit.solve_positive`, steps 0 and
    1, on sparse ring polynomials: each coefficient equation of ``P D - Q N = 0`` is stripped of
    the factors that cannot vanish at positive values, linear equations are solved and
    substituted while there are any, and an equation with nothing left has no positive
    solution; else a Groebner basis (grevlex) of the rest with ``t x_1 ... x_n - 1`` (every
    parameter non-zero: Rabinowitsch) that is ``{1}`` proves that no solution exists (Cox,
    Little & O'Shea, *Ideals, Varieties, and Algorithms*, 4th ed., 2015, ch. 4 sections 2 and
    4)."""
    from sympy.polys.groebnertools import groebner

    n = len(cat.leaf_kinds(shape))
    pc, qc = _ring_pq(shape)
    eq = _rings(n)[1]
    t, *xs = eq.gens
    nc = [eq.ground_new(c) for c in reversed(num)]  # lowest power first
    dc = [eq.ground_new(c) for c in reversed(den)]
    size = max(len(pc) + len(dc), len(qc) + len(nc)) - 1
    eqs = []
    for k in range(size):
        e = eq.zero
        for i, p in enumerate(pc):
            if 0 <= k - i < len(dc):
                e += p * dc[k - i]
        for i, q in enumerate(qc):
            if 0 <= k - i < len(nc):
                e -= q * nc[k - i]
        if e:
            eqs.append(e)
    values = list(xs)  # each parameter as a polynomial in the free ones
    pending = sorted(eqs, key=len)
    while True:
        done: list[Any] = []
        for k, e in enumerate(pending):
            part = _positive_part(e, n)
            if part is None:
                return "a coefficient equation is a sum of terms of one sign"
            if max(sum(m) for m in part.monoms()) != 1:
                done.append(part)
                continue
            x = next(y for y in reversed(xs) if part.degree(y) > 0)
            c = part.coeff(x)
            value = -(part - x * c).quo_ground(c)
            values = [v.compose(x, value) for v in values]
            rest = [g.compose(x, value) for g in (*done, *pending[k + 1 :])]
            pending = sorted((g for g in rest if g), key=len)
            break
        else:
            break
    if not done:
        return None  # every value fixed or free: fit_shape decides
    product = eq.one
    for v in values:
        product = product * v
    basis = groebner([*done, t * product - 1], eq)
    if len(basis) == 1 and basis[0].is_ground:
        return "the Groebner basis of the coefficient equations is {1}"
    return None


@dataclass(frozen=True)
class BicubicDecision:
    """The outcome of :func:`decide_bicubic`.

    Attributes
    ----------
    candidate : BicubicCandidate or None
        The realising shape of the best rank, or None when none of at most five elements fits.
    values : tuple or None
        Its element values (ohm, H, F) in :func:`~netsynth.synthesis._sp_catalogue.leaf_kinds`
        order, exact.
    decided : bool
        True when every shape of a better rank than the answer (every shape, when there is no
        answer) was decided exactly not to realise ``Z``: the answer is then the fewest elements,
        then reactive elements, of any R, L, C network (or none of at most five exists).
    fitted : int
        Shapes whose fit was run.
    excluded : int
        Shapes excluded by their behaviour at ``s = 0`` and ``s = inf`` (no fit).
    undecided : tuple of str
        Shapes (as text) whose fit neither found values nor proved that there are none.
    summary : str
        A sentence for the synthesis steps.
    """

    candidate: BicubicCandidate | None
    values: tuple[sympy.Expr, ...] | None
    decided: bool
    fitted: int
    excluded: int
    undecided: tuple[str, ...]
    summary: str

    def network(self) -> Any:
        """The realising network (electrical), or None."""
        if self.candidate is None or self.values is None:
            return None
        return cat.build(self.candidate.shape, self.values)


@functools.lru_cache(maxsize=2048)
def _fit(shape: Any, num: tuple[Any, ...], den: tuple[Any, ...]) -> Any:
    """One shape's decision for ``num/den``: None when :func:`_excluded` proves it cannot fit,
    else :func:`~netsynth.synthesis._sp_catalogue.fit_shape`'s result. Remembered, so that
    ``auto``, then the series-parallel and bridge methods it runs on the same target, fit no
    shape twice (each decision is a function of the shape and the exact coefficients)."""
    if _excluded(shape, list(num), list(den)) is not None:
        return None
    return cat.fit_shape(shape, list(num), list(den))


def decide_bicubic(
    z: Immittance, *, series_parallel: bool = True, bridges: bool = True
) -> BicubicDecision | None:
    """The R, L, C network of at most five elements with the fewest elements, then reactive
    elements, that realises the exact bicubic impedance ``z``, or a proof that none does (module
    notes).

    Parameters
    ----------
    z : Immittance
        An exact impedance of McMillan degree three (rational coefficients), positive-real.
    series_parallel, bridges : bool
        Which network classes to consider (``auto``'s method pool); a class left out is neither
        fitted nor claimed.

    Returns
    -------
    BicubicDecision or None
        None when ``z`` is not an exact bicubic.

    Raises
    ------
    TimeBudgetExceeded
        When the run's time budget (:mod:`netsynth.synthesis._budget`) runs out during a fit.
    """
    if not z.is_exact or z.free_symbols or z.degree != 3:
        return None
    c = z.cancel()
    num, den = list(c.num_coeffs), list(c.den_coeffs)
    at = target_orders(c)
    pool = [k for k in candidates() if (series_parallel and not k.bridge) or (bridges and k.bridge)]
    kept = [k for k in pool if k.orders[:2] == at]
    excluded = len(pool) - len(kept)
    fitted = 0
    undecided: list[str] = []
    for rank, group in itertools.groupby(kept, key=lambda k: k.rank[:2]):
        for k in group:
            fitted += 1
            _budget.check("the bicubic catalogue (a shape of at most five elements)")
            fit = _fit(k.shape, tuple(num), tuple(den))
            if fit is None:
                continue  # proved: no positive values realise z
            if fit.values is not None:
                decided = not undecided
                text = cat.shape_text(k.shape)
                claim = (
                    "the fewest elements, then reactive elements, of any R, L, C network"
                    if decided
                    else "not proved minimal: " + ", ".join(undecided) + " left undecided"
                )
                summary = (
                    f"bicubic catalogue: {text} ({rank[0]} elements, {rank[1]} reactive) realises "
                    f"Z = {z} exactly; {fitted} shape(s) of at most five elements decided, "
                    f"{excluded} excluded by Z's behaviour at s = 0 and s = inf; {claim}"
                )
                return BicubicDecision(
                    k, fit.values, decided, fitted, excluded, tuple(undecided), summary
                )
            if not fit.decided:
                undecided.append(cat.shape_text(k.shape))
    decided = not undecided
    classes = " and ".join(
        n for n, on in (("series-parallel", series_parallel), ("bridge", bridges)) if on
    )
    summary = (
        f"bicubic catalogue: no {classes} R, L, C network of at most five elements realises "
        f"Z = {z}"
        + (
            " (proved: "
            if decided
            else " (not proved: " + ", ".join(undecided) + " left undecided; "
        )
        + f"{fitted} shape(s) of structural degree 3 or more with Z's behaviour at s = 0 and "
        f"s = inf decided exactly, {excluded} others excluded by it)"
    )
    return BicubicDecision(None, None, decided, fitted, excluded, tuple(undecided), summary)


def realise_bicubic(
    z: Immittance, *, series_parallel: bool, bridges: bool, advice: str
) -> tuple[Any, tuple[str, ...]]:
    """For a method of one network class: the network :func:`decide_bicubic` finds for the exact
    bicubic ``z`` among that class, and the steps that say so; the caller verifies it.

    Raises
    ------
    NotRealisableError
        When no network of the class with at most five elements realises ``z`` (the decision's
        summary, then ``advice``: which methods to use instead).
    """
    decision = decide_bicubic(z, series_parallel=series_parallel, bridges=bridges)
    if decision is None or decision.candidate is None:
        why = decision.summary if decision is not None else f"Z = {z} is not an exact bicubic"
        raise NotRealisableError(f"{why}; {advice}")
    network = decision.network()
    steps = (
        f"target impedance Z(s) = {z} (electrical, ohm), McMillan degree 3",
        decision.summary,
        f"network: {network}",
    )
    return network, steps
