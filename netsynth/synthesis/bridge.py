"""Wheatstone bridges of R, L and C for biquadratic impedances: five elements, and six.

:func:`bridge` is the ``"bridge"`` method of :func:`netsynth.synthesis.synthesize`. It realises
a biquadratic impedance ``Z = (a s^2 + b s + c)/(d s^2 + e s + f)`` with a five-element
Wheatstone bridge on the nodes ``1`` (+), ``a``, ``b``, ``0`` (-)::

    Z1: 1-a    Z2: 1-b    Z3: a-0    Z4: b-0    Z5: a-b (the bridge arm)

    Z = (Z1 Z2 (Z3 + Z4) + Z3 Z4 (Z1 + Z2) + Z5 (Z1 + Z3)(Z2 + Z4))
        / ((Z1 + Z2)(Z3 + Z4) + Z5 (Z1 + Z2 + Z3 + Z4))

Every arm is one resistor, inductor or capacitor. Jiang & Smith (2011) show that non-regular
biquadratics (which no series-parallel network with two reactive elements realises) need
bridges with two reactive elements or networks with three reactive elements; minimum functions
such as ``(s^2 + s + 1)/(s^2 + s + 4)`` are realised by bridges with three reactive elements
(two inductors and a capacitor), where the Bott-Duffin construction needs seven elements.

How the answer is found
-----------------------
The kind assignments (which arm is R, L or C) with two, three and four reactive elements are
enumerated and deduplicated by the bridge's port-preserving symmetries (swap ``a`` and ``b``;
swap the terminals ``1`` and ``0``; both): 13, 26 and 23 classes (Burnside's count, tested).
One reactive arm gives degree at most one and five a lossless network (Foster needs two elements
for those), so these are all five-element bridges that can realise a biquadratic. For each
class the symbolic impedance
``P(x; s)/Q(x; s)`` is built once (cached), with ``x`` the resistances, inductances and
*elastances* ``1/C``. A class is kept only when its generic behaviour at ``s = 0`` and
``s = inf`` (pole, zero or finite) matches the target's. The class realises ``N/D`` iff every
coefficient of ``P D - Q N`` vanishes at positive ``x``. Tiers are tried by reactive count:

1. A numerical search (Levenberg-Marquardt in ``log x`` from seeded starting points, on the
   target scaled to unit frequency and impedance), each solution then *made exact*: each value
   in turn is pinned to a nearby rational (continued fractions) and the rest re-solved. Fast
   (tenths of a second a tier) and usually enough.
2. For an exact target with all six coefficients non-zero (with a zero one, Foster's preamble
   gives a series-parallel network of at most four elements, so no bridge is minimal), when the
   search finds nothing (or only irrational values), the tier is *decided exactly* by
   :func:`netsynth.synthesis._exact_fit.solve_positive` (a saturated Groebner basis in grevlex
   order, FGLM to lex, exact real roots): either the positive solutions (rational ones
   preferred) or a proof that there are none. Seconds a tier.

For an exact target with all six coefficients positive, the tiers are not searched: the
catalogue (:mod:`netsynth.synthesis.catalogue`, generated offline) decides every five-element
bridge class at once, returning the one with the fewest reactive elements or a proof that none
realises ``Z``; the six-element part below is unchanged.

Float targets get the search only, verified to ``rtol = 1e-9`` by :func:`synthesize`.
Solutions with a value near 0 or infinity (an arm shorted or opened: a smaller network, left to
the series-parallel method) are discarded by the search; the exact decision excludes zero
values by saturation.

Closed form (three reactive elements): the symmetric bridge ``L (1-a), R (1-b), R (a-0),
L (b-0), C (a-b)`` has ``Z = (2 L R s^2 + L E s + R E)/(L s^2 + R s + 2 E)`` (``E = 1/C``),
so it realises ``(a s^2 + b s + c)/(d s^2 + e s + f)`` exactly when ``a f = 4 c d`` and
``b e = c d`` (a minimum function with ``Z(inf) = 4 Z(0)``), with ``R = a/(2d)``,
``L = a/(2e)``, ``C = d/b``; its planar dual covers ``Z(0) = 4 Z(inf)``. For exact targets this
is tried before the search of that tier.

Results: for exact targets "no bridge" is a theorem: the error says ``proved`` when every
class of every tier was decided (a class whose solutions form a continuum that neither the
search nor the stronger saturation resolves leaves the result unproved, and the message says
so). For example ``(s^2 + 2 s + 1)/(s^2 + 2 s + 9)`` (a minimum function) has no five-element
bridge realisation; the search and the proof agree with an independent multi-start search in
the tests. For float targets "none was found" is not a proof. An exact bicubic is decided
over every five-element bridge class by :func:`netsynth.synthesis.catalogue.decide_bicubic`.
Other targets, and biquadratics and bicubics with no bridge, raise
:class:`~netsynth.errors.NotRealisableError` naming ``bott-duffin`` as the fallback.

Six elements (a bridge with one more element)
---------------------------------------------
For a non-regular exact or float target that no five-element bridge realises, :func:`bridge`
then searches the 1134 six-element networks that are not series-parallel
(:func:`netsynth.synthesis._sp_catalogue.bridge_shapes`; auto runs this as a deferred search
whose best possible result is six elements, two reactive). The 228 or so whose behaviour at 0
and infinity matches are each searched numerically, 40 starts at once, and what is found is
proved when it can be (:func:`netsynth.synthesis._numeric_fit.search`: exact small rationals,
else Krawczyk's interval test). Most solutions are degenerate: three reactive elements give a
biquadratic only when one natural mode is hidden from the port, and in a reciprocal network a
mode's residue is the square of its coupling, so the coefficient equations have a double root
there (their Jacobian is singular) and no interval test applies to them. Such a root is refined
in 50-digit arithmetic and then proved on a second system, in which the hidden mode and its node
voltages are unknowns (:mod:`netsynth.synthesis._hidden_mode`): there the root is regular, and
Krawczyk's test shows that an exact realisation lies within a relative ``1e-25`` of the values
found. A root that
neither proves is kept only when its residual is at round-off level (``1e-25``), and the steps
say it is not proved; the result is then verified to a tolerance. A bridge whose arms are equal
in pairs under its half-turn is also tried with equal values, where the mode is hidden
structurally (its root in the full space is flatter still). About 8 s on two cores. Finding
nothing is not a proof.

References
----------
.. [JiangSmith2011] J. Z. Jiang and M. C. Smith, "Regular positive-real functions and five-element
   network synthesis for electrical and mechanical networks", IEEE Trans. Automat. Control 56(6),
   1275-1290, 2011.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np
import sympy

from ..elements import Capacitor, Inductor, Resistor
from ..errors import NotRealisableError
from ..network import Branch, GraphNetwork, Network
from ..rational import Immittance, as_immittance, s
from . import _budget
from ._bridge_arms import _SYMMETRIES, ARMS
from ._checks import checked_impedance
from ._numeric_fit import (
    _NAMES,
    _UNITS,
    _coeffs3,
    unit_scale,
    unscaled,
    value_lines,
)
from ._results import DeferredSearch, Realisation

__all__ = ["bridge", "bridge_quick", "bridge_classes", "bridge_network", "ARMS"]


_X = sympy.symbols("x0:5", positive=True)


def _canonical(kinds: Sequence[str]) -> tuple[str, ...]:
    return min(tuple(kinds[p[i]] for i in range(5)) for p in _SYMMETRIES)


@functools.cache
def bridge_classes(reactive: int) -> tuple[tuple[str, ...], ...]:
    """Kind assignments (``Z1 ... Z5``) with ``reactive`` L/C arms, one per symmetry class."""
    out: set[tuple[str, ...]] = set()
    for pos in itertools.combinations(range(5), reactive):
        for kk in itertools.product("LC", repeat=reactive):
            kinds = ["R"] * 5
            for p, k in zip(pos, kk, strict=True):
                kinds[p] = k
            out.add(_canonical(kinds))
    return tuple(sorted(out))


@dataclass(frozen=True)
class _Polys:
    P: sympy.Poly
    Q: sympy.Poly
    order_at_zero: int
    order_at_infinity: int
    residual: Callable[..., Any]  # numeric coefficients of P D - Q N, from (x, N, D)
    pq: Callable[..., Any]  # numeric coefficients of P and Q


def _low(p: sympy.Poly) -> int:
    for i, c in enumerate(reversed(p.all_coeffs())):
        if c != 0:
            return i
    return 0  # pragma: no cover - never the zero polynomial


@functools.cache
def _polys(kinds: tuple[str, ...]) -> _Polys:
    """The symbolic impedance ``P/Q`` of a kind assignment and its numeric residual (cached)."""
    z = []
    for k, x in zip(kinds, _X, strict=True):
        z.append(x if k == "R" else x * s if k == "L" else x / s)
    z1, z2, z3, z4, z5 = z
    num = z1 * z2 * (z3 + z4) + z3 * z4 * (z1 + z2) + z5 * (z1 + z3) * (z2 + z4)
    den = (z1 + z2) * (z3 + z4) + z5 * (z1 + z2 + z3 + z4)
    p_expr, q_expr = sympy.fraction(sympy.cancel(sympy.together(num / den)))
    P, Q = sympy.Poly(p_expr, s), sympy.Poly(q_expr, s)
    shift = min(_low(P), _low(Q))
    if shift:
        P = sympy.Poly(sympy.cancel(P.as_expr() / s**shift), s)
        Q = sympy.Poly(sympy.cancel(Q.as_expr() / s**shift), s)
    n = sympy.symbols("n0:3")
    d = sympy.symbols("d0:3")
    N = sympy.Poly(list(n), s)
    D = sympy.Poly(list(d), s)
    eqs = (P * D - Q * N).all_coeffs()
    residual = sympy.lambdify([_X, n, d], eqs, modules="numpy")
    pq = sympy.lambdify([_X], [P.all_coeffs(), Q.all_coeffs()], modules="numpy")
    return _Polys(
        P=P,
        Q=Q,
        order_at_zero=_low(P) - _low(Q),
        order_at_infinity=int(P.degree()) - int(Q.degree()),
        residual=residual,
        pq=pq,
    )


def _orders(num: sympy.Poly, den: sympy.Poly) -> tuple[int, int]:
    return _low(num) - _low(den), int(num.degree()) - int(den.degree())


# --- numerical solving --------------------------------------------------------------------------
def _make_residual(
    polys: _Polys, num: Sequence[float], den: Sequence[float], fixed: dict[int, float]
) -> Callable[[Any], Any]:
    free = [i for i in range(5) if i not in fixed]
    n = np.array(num, dtype=float)
    d = np.array(den, dtype=float)

    def residual(u: Any) -> Any:
        x = np.empty(5)
        for i, v in fixed.items():
            x[i] = v
        x[free] = np.exp(np.clip(u, -60.0, 60.0))
        with np.errstate(all="ignore"):
            r = np.array(polys.residual(x, n, d), dtype=float)
            p, q = polys.pq(x)
            scale = np.linalg.norm(np.array(p, dtype=float)) * np.linalg.norm(d) + np.linalg.norm(
                np.array(q, dtype=float)
            ) * np.linalg.norm(n)
            out = r / scale
        return np.where(np.isfinite(out), out, 1.0)

    return residual


def _solve(
    polys: _Polys,
    num: Sequence[float],
    den: Sequence[float],
    fixed: dict[int, float],
    start: Any,
) -> tuple[Any, float]:
    from scipy.optimize import least_squares

    res = least_squares(
        _make_residual(polys, num, den, fixed), start, method="lm", xtol=1e-15, ftol=1e-15
    )
    return res.x, float(np.max(np.abs(res.fun)))


_TOL = 1e-11
_STARTS = 24
_DEGENERATE = 18.0  # |log x| above this: an arm is effectively shorted or open
_ITERATIONS = 120


def _batch_residual(polys: _Polys, n: Any, d: Any, u: Any) -> Any:
    """Scaled residuals for a batch of points ``u`` (shape ``(B, 5)``, ``x = exp(u)``)."""
    x = np.exp(np.clip(u, -60.0, 60.0)).T
    with np.errstate(all="ignore"):
        r = np.stack(np.broadcast_arrays(*polys.residual(x, n, d), x[0]), axis=-1)[..., :-1]
        p, q = polys.pq(x)
        pn = np.sqrt(sum(np.broadcast_to(c, x[0].shape) ** 2 for c in p))
        qn = np.sqrt(sum(np.broadcast_to(c, x[0].shape) ** 2 for c in q))
        out = r / (pn * np.linalg.norm(d) + qn * np.linalg.norm(n))[:, None]
    return np.where(np.isfinite(out), out, 1.0)


def _numeric_solutions(polys: _Polys, num: Sequence[float], den: Sequence[float]) -> list[Any]:
    """Positive numerical solutions ``x``: a batched Levenberg-Marquardt from seeded starts.

    All starting points are iterated together (numpy), with a forward-difference Jacobian in
    ``u = log x``; the best converged point is returned (one is enough: it is then made exact
    or polished).
    """
    n = np.array(num, dtype=float)
    d = np.array(den, dtype=float)
    rng = np.random.default_rng(20110601)
    u = rng.normal(0.0, 1.2, (_STARTS, 5))
    lam = np.full(_STARTS, 1e-2)
    r = _batch_residual(polys, n, d, u)
    cost = np.sum(r * r, axis=1)
    h = 1e-7
    eye = np.eye(5)
    for _ in range(_ITERATIONS):
        _budget.check("the bridge's numerical search")
        shifted = (u[None, :, :] + h * eye[:, None, :]).reshape(5 * _STARTS, 5)
        rs = _batch_residual(polys, n, d, np.vstack([shifted, u + 0.0]))
        J = np.moveaxis((rs[:-_STARTS].reshape(5, _STARTS, -1) - r[None]) / h, 0, -1)
        JT = np.transpose(J, (0, 2, 1))
        A = JT @ J
        g = (JT @ r[..., None])[..., 0]
        diag = np.einsum("bii->bi", A)
        M = A + (lam[:, None] * (diag + 1e-12))[:, :, None] * eye
        with np.errstate(all="ignore"):
            try:
                step = -np.linalg.solve(M, g[..., None])[..., 0]
            except np.linalg.LinAlgError:
                step = -g
        step = np.where(np.isfinite(step), step, 0.0)
        trial = u + step
        r_new = _batch_residual(polys, n, d, trial)
        c_new = np.sum(r_new * r_new, axis=1)
        better = c_new < cost
        u = np.where(better[:, None], trial, u)
        r = np.where(better[:, None], r_new, r)
        cost = np.where(better, c_new, cost)
        lam = np.where(better, lam / 3.0, lam * 4.0)
        if np.min(cost) < 1e-30 or np.all(lam > 1e8):
            break
    # a point with a value near 0 or infinity (scaled units) is a degenerate bridge: an arm
    # shorted or opened, i.e. a smaller network, which the series-parallel method covers
    cost = np.where(np.max(np.abs(u), axis=1) < _DEGENERATE, cost, np.inf)
    out = []
    for i in np.argsort(cost)[:1]:
        if np.sqrt(cost[i]) < 1e-9:
            u2, err = _solve(polys, num, den, {}, u[i])  # polish
            if err < _TOL and np.max(np.abs(u2)) < _DEGENERATE:
                out.append(np.exp(u2))
    return out


def _rational_near(v: float, factor: Fraction) -> list[Fraction]:
    """Rationals near ``v`` whose value in the target's units (``v * factor``) is simple."""
    out = []
    for bound in (12, 100, 1000, 10**5):
        f = Fraction(v * float(factor)).limit_denominator(bound) / factor
        if f > 0 and f not in out:
            out.append(f)
    return out


def _exact_check(
    polys: _Polys, values: Sequence[Fraction], num: Sequence[Any], den: Sequence[Any]
) -> bool:
    sub = {x: sympy.Rational(v.numerator, v.denominator) for x, v in zip(_X, values, strict=True)}
    P = sympy.Poly(polys.P.as_expr().subs(sub), s)
    Q = sympy.Poly(polys.Q.as_expr().subs(sub), s)
    if P.is_zero or Q.is_zero:
        return False
    return bool((P * sympy.Poly(list(den), s) - Q * sympy.Poly(list(num), s)).is_zero)


def _pin(
    polys: _Polys,
    x: Any,
    num_f: Sequence[float],
    den_f: Sequence[float],
    num: Sequence[Any],
    den: Sequence[Any],
    factors: Sequence[Fraction],
) -> tuple[list[Fraction] | None, Any]:
    """Try to make a numerical solution exact: pin values to rationals one by one.

    Returns the exact rational values when they satisfy the equations exactly, else None and
    the (re-solved) float point.
    """
    first = [
        Fraction(float(v) * float(f)).limit_denominator(10**5) / f
        for v, f in zip(x, factors, strict=True)
    ]
    if all(f > 0 for f in first) and _exact_check(polys, first, num, den):
        return first, x
    point = np.array(x, dtype=float)
    for order in _PIN_ORDERS:
        vals, moved = _pin_in_order(polys, x, num_f, den_f, factors, order)
        if all(v > 0 for v in vals) and _exact_check(polys, vals, num, den):
            return vals, moved
    return None, point


# pinning orders: as given, reversed, resistors-last rotations (a continuum is often rational
# along one coordinate and not another)
_PIN_ORDERS = ((0, 1, 2, 3, 4), (4, 3, 2, 1, 0), (1, 2, 3, 4, 0), (2, 3, 4, 0, 1), (3, 4, 0, 1, 2))


def _pin_in_order(
    polys: _Polys,
    x: Any,
    num_f: Sequence[float],
    den_f: Sequence[float],
    factors: Sequence[Fraction],
    order: Sequence[int],
) -> tuple[list[Fraction], Any]:
    fixed: dict[int, float] = {}
    exact_vals: dict[int, Fraction] = {}
    point = np.array(x, dtype=float)
    for i in order:
        for cand in _rational_near(float(point[i]), factors[i]):
            trial = {**fixed, i: float(cand)}
            free = [j for j in range(5) if j not in trial]
            if free:
                u, err = _solve(polys, num_f, den_f, trial, np.log(np.maximum(point[free], 1e-300)))
                if np.max(np.abs(u)) >= _DEGENERATE:
                    continue
            else:
                u, err = (
                    np.array([]),
                    float(np.max(np.abs(_make_residual(polys, num_f, den_f, trial)(np.array([]))))),
                )
            if err < _TOL:
                fixed, exact_vals[i] = trial, cand
                point[free] = np.exp(u)
                point[i] = float(cand)
                break
    vals = [
        exact_vals.get(
            i, Fraction(float(point[i]) * float(factors[i])).limit_denominator(10**5) / factors[i]
        )
        for i in range(5)
    ]
    return vals, point


# --- the method ----------------------------------------------------------------------------------
def bridge_network(kinds: Sequence[str], params: Sequence[Any]) -> GraphNetwork:
    """The bridge with arm kinds ``Z1 ... Z5`` and parameters (ohm, H, and 1/F for capacitors)."""
    branches = []
    for k, v, nodes in zip(kinds, params, ARMS, strict=True):
        if k == "R":
            el: Network = Resistor(v)
        elif k == "L":
            el = Inductor(v)
        else:
            el = Capacitor(1.0 / v if isinstance(v, float) else 1 / sympy.S(v))
        branches.append(Branch(el, nodes))
    return GraphNetwork(tuple(branches), ("1", "0"))


def _show(v: Any) -> str:
    if isinstance(v, Fraction | sympy.Rational):
        return str(v)
    return f"{float(v):.10g}"


def bridge(z: Immittance) -> Realisation:
    """A network built on a Wheatstone bridge realising a biquadratic ``z``: a five-element
    bridge (one R, L or C per arm) or, for a non-regular target that none realises, a
    six-element one (a bridge with one more element; :func:`_six_element_search`).

    Parameters
    ----------
    z : Immittance
        Electrical impedance ``V/I`` (ohm), positive-real, McMillan degree 2, numeric; or an
        exact bicubic (degree 3, rational coefficients), decided over the five-element bridges.

    Returns
    -------
    Realisation
        A :class:`~netsynth.network.GraphNetwork` on nodes ``1, a, b, 0`` (port ``1-0``) and the
        steps. Values are exact rationals when the target is exact and a rational realisation
        exists, floats otherwise.

    Raises
    ------
    NotRealisableError
        When ``z`` is neither a biquadratic nor an exact bicubic, or no such network was found
        (use ``bott-duffin``).
    NotPositiveRealError, InvalidValueError
        For a target that is not positive-real or has free parameters.

    Examples
    --------
    >>> from netsynth import Immittance
    >>> from netsynth.synthesis.bridge import bridge
    >>> bridge(Immittance([1, 1, 1], [1, 1, 4])).network.element_count
    5
    """
    return _bridge(z, six=True)


def bridge_quick(z: Immittance) -> Realisation:
    """:func:`bridge` without the six-element search, for ``auto``: where only that search is
    left, it raises :class:`~netsynth.synthesis._results.DeferredSearch` (best possible result: six
    elements, two reactive)."""
    return _bridge(z, six=False)


def _catalogue_tiers(
    z: Immittance, report: Any, steps: list[str]
) -> tuple[bool, Any, tuple[int, ...]]:
    """The catalogue's decision on every five-element bridge: (decided, its hit or None, the
    tiers still to search numerically: the hit's, or none). Steps say what it proved: no bridge
    with fewer reactive elements than the hit, none at all without one."""
    from .catalogue import decide_impedance

    decision = decide_impedance(z, regular=report.regular, series_parallel=False)
    if decision is None or not decision.decided:
        return False, None, _TIERS
    steps.append(decision.summary)
    hit = decision.hit
    steps.extend(
        f"{r} reactive elements: proved that none fits (the catalogue, above)"
        for r in _TIERS
        if hit is None or r < hit.reactive
    )
    # the hit's tier is still searched numerically first (the same answer as before)
    return True, hit, (() if hit is None else (hit.reactive,))


def _catalogue_realisation(hit: Any, z: Immittance, steps: list[str]) -> Realisation:
    """The catalogue's bridge as the result, its values listed arm by arm and verified."""
    from .catalogue import network

    net = network(hit)
    for el, nodes in zip(net.elements(), ARMS, strict=True):
        kind = {"resistor": "R", "inductor": "L", "capacitor": "C"}[el.kind]
        shown = _show(el.exact_value) if hit.exact else f"{float(el.exact_value):.10g}"
        steps.append(f"  {_NAMES[kind]} {shown} {_UNITS[kind]} ({nodes[0]}-{nodes[1]})")
    _check(net, z)
    return Realisation(net, tuple(steps))


def _bridge(z: Immittance, six: bool) -> Realisation:
    given = as_immittance(z, what="z")
    if given.is_exact and not given.free_symbols and not given.is_zero and given.degree == 3:
        return _bicubic_bridge(given)
    if not given.free_symbols and (given.is_zero or given.degree != 2):
        z = given  # refused before the positive-real test, which is slow at high degree
    else:
        z, report = checked_impedance(given)
    if z.is_zero or z.degree != 2:
        raise NotRealisableError(
            f"the bridge method realises biquadratic (McMillan degree 2) impedances; Z = {z} has "
            f"degree {0 if z.is_zero else z.degree}. Use 'series-parallel' for lower degrees, "
            "or 'bott-duffin' (transformerless, any degree)"
        )
    exact_target = z.is_exact
    nc, dc = _coeffs3(z.numerator), _coeffs3(z.denominator)
    # scale to unit frequency and impedance: Zn(s) = Z(w0 s) / z0 with rational w0, z0
    scaled = unit_scale(z)
    w0, z0, n_scaled, d_scaled = scaled.w0, scaled.z0, scaled.num, scaled.den
    num_f, den_f = _unit_floats(n_scaled, d_scaled)
    target_orders = _orders(sympy.Poly(n_scaled, s), sympy.Poly(d_scaled, s))
    steps = [
        f"target impedance Z(s) = {z} (electrical, ohm), McMillan degree 2",
        f"scaled to Zn(s) = Z({w0} s)/{z0} for the numerical search",
        "bridge Z1 (1-a), Z2 (1-b), Z3 (a-0), Z4 (b-0), Z5 (a-b), port 1-0; kind assignments "
        "up to the bridge's symmetries (swap a, b; swap 1, 0)",
    ]
    # The exact decision costs seconds a tier; it is run where a bridge can be minimal. With a
    # pole or zero at s = 0 or infinity (a zero coefficient) Foster's preamble removes it as one
    # element and leaves a first-order rest: at most four elements, series-parallel.
    decide = exact_target and all(c != 0 for c in (*nc, *dc))
    proved = decide
    tiers: tuple[int, ...] = _TIERS
    hit = None  # the catalogue's bridge, when it holds one
    if decide:  # the catalogue decides every five-element bridge at once (module notes)
        decided_here, hit, tiers = _catalogue_tiers(z, report, steps)
        decide = decide and not decided_here
    for reactive in tiers:
        if reactive == 3 and exact_target:
            closed = _symmetric_minimum_bridge(nc, dc)
            if closed is not None and closed[0].impedance() == z:
                net, text = closed
                steps.append(text)
                for el, nodes in zip(net.elements(), ARMS, strict=True):
                    kind = {"resistor": "R", "inductor": "L", "capacitor": "C"}[el.kind]
                    steps.append(
                        f"  {el.kind} {_show(el.exact_value)} {_UNITS[kind]} ({nodes[0]}-{nodes[1]})"
                    )
                _check(net, z)
                return Realisation(net, tuple(steps))
        classes = []
        for kinds in bridge_classes(reactive):
            _budget.check("the bridge's kind classes")  # each built once, symbolically
            polys = _polys(kinds)
            if (polys.order_at_zero, polys.order_at_infinity) == target_orders:
                classes.append(kinds)
        # the numerical search is fast and usually succeeds; for an exact target, a tier it
        # finds nothing in is then decided exactly (a proof, or a solution it missed)
        found, notes, decided = _numeric_tier(
            classes, num_f, den_f, n_scaled, d_scaled, w0, z0, exact_target
        )
        if hit is not None and (found is None or (hit.exact and not found.rational)):
            return _catalogue_realisation(hit, z, steps)
        if decide and (found is None or not found.rational):
            exact, notes, decided = _exact_tier(classes, nc, dc)
            if found is None or (exact is not None and exact.rational):
                found = exact
        proved = proved and decided
        head = (
            f"{reactive} reactive elements: {len(classes)} of {len(bridge_classes(reactive))} "
            "classes match Z at s = 0 and s = inf"
        )
        if found is None:
            steps.append(
                head
                + ("; proved that none fits" if decided else "; none fits")
                + (f" ({'; '.join(notes)})" if notes else "")
            )
            continue
        kinds, real = found.kinds, found.network
        steps.append(f"{head}; kinds {''.join(kinds)} (Z1..Z5) fit {found.how}")
        for k, el, nodes in zip(kinds, real.elements(), ARMS, strict=True):
            value = el.exact_value
            shown = _show(value) if found.rational else f"{float(value):.10g}"
            steps.append(f"  {_NAMES[k]} {shown} {_UNITS[k]} ({nodes[0]}-{nodes[1]})")
        _check(real, z)
        return Realisation(real, tuple(steps))
    if proved:
        five = (
            f"no five-element Wheatstone bridge (one resistor, inductor or capacitor per arm, two "
            f"to four reactive) realises Z = {z}: proved by an exact Groebner-basis decision over "
            "every kind class"
        )
    else:
        why = (
            "numerical search: not a proof"
            if not exact_target or decide
            else "numerical search only: Z has a pole or zero at s = 0 or infinity, so "
            "'series-parallel' realises it with at most four elements"
        )
        five = (
            f"no five-element Wheatstone bridge with two to four reactive elements was found for "
            f"Z = {z} ({why})"
        )
    advice = (
        "use 'bott-duffin' or 'bott-duffin-simplified' (transformerless, any degree) or "
        "'series-parallel'"
    )
    # six elements: only where no series-parallel network of five or fewer can do (a regular
    # target has one, Jiang & Smith 2011; a zero coefficient gives one of at most four)
    if report.regular or not all(c != 0 for c in (*nc, *dc)):
        raise NotRealisableError(f"{five}; {advice}")
    if not six:
        raise DeferredSearch(
            f"{five}; the six-element search (a bridge with one more element) was not run",
            floor=(0, 6, 2),
        )
    found6 = _six_element_search(scaled, steps)
    if found6 is None:
        raise NotRealisableError(
            f"{five}; no six-element network built on a bridge (a bridge with one more element "
            f"in series, in parallel or in an arm) was found either ({steps[-1]}); {advice}"
        )
    shape, values = found6
    if not exact_target:
        steps.append(
            "  (a float target: what is proved is about its coefficients read as the simplest "
            "rationals within round-off, Zn above; the network is verified against the floats "
            "to a tolerance)"
        )
    from ._sp_catalogue import build

    in_units = unscaled(shape, values, w0, z0)
    six_net = build(shape, in_units)
    steps.extend(value_lines(shape, in_units))
    _check(six_net, z)
    return Realisation(six_net, tuple(steps))


def six_element_candidates(num: Sequence[Any], den: Sequence[Any]) -> list[tuple[int, str, Any]]:
    """The six-element shapes built on a bridge that can realise the biquadratic ``num/den``
    (coefficients highest power first): those with a resistor, an inductor and a capacitor (RL
    and RC impedances are regular), the target's behaviour at 0 and infinity and degree at least
    the target's, less those whose degree cannot fall to the target's at positive element values
    (:mod:`netsynth.synthesis.catalogue._degree_drops`), as ``(reactive count, text, shape)`` in
    search order (fewest reactive elements first)."""
    from . import _sp_catalogue as cat
    from .catalogue._degree_drops import cannot_reach

    n_poly, d_poly = sympy.Poly(list(num), s), sympy.Poly(list(den), s)
    target = _orders(n_poly, d_poly)
    target_degree = max(int(n_poly.degree()), int(d_poly.degree()))
    matching = []
    for sh in cat.bridge_shapes():
        kinds = cat.leaf_kinds(sh)
        if not {"R", "L", "C"} <= set(kinds):
            continue
        at_zero, at_infinity, degree = cat.shape_orders(sh)  # no polynomial is built
        if (at_zero, at_infinity) != target or degree < target_degree:
            continue
        if cannot_reach(sh, target_degree):  # offline proof: its degree never falls that low
            continue
        matching.append((len(kinds) - kinds.count("R"), cat.shape_text(sh), sh))
    matching.sort(key=lambda m: (m[0], m[1]))
    return matching


def _six_element_search(scaled: Any, steps: list[str]) -> tuple[Any, tuple[Any, ...]] | None:
    """A six-element network built on a bridge (:func:`._sp_catalogue.bridge_shapes`) for the
    scaled target (:func:`._numeric_fit.unit_scale`), or None.

    The candidates are :func:`six_element_candidates`; :func:`._numeric_fit.search` fits them
    numerically and proves what it finds. Not a proof when nothing is found.

    Returns ``(shape, element values in the scaled units)``: rationals when exact, else floats.
    """
    from . import _sp_catalogue as cat
    from ._numeric_fit import search

    matching = six_element_candidates(scaled.num, scaled.den)
    found, elapsed = search(matching, scaled)
    if found is None:
        steps.append(
            f"6 elements: none of the {len(matching)} networks built on a bridge that could "
            f"realise Z was fitted (numerical search, 40 starts each, {elapsed:.1f} s; not a "
            "proof)"
        )
        return None
    steps.append(
        f"6 elements: {len(matching)} of {len(cat.bridge_shapes())} networks built on a bridge "
        f"can realise Z; {found.text} fits, {found.how} ({elapsed:.1f} s)"
    )
    return found.shape, found.values


_TIERS = (2, 3, 4)  # reactive elements; one reactive arm gives degree <= 1, five are lossless


@dataclass(frozen=True)
class _Found:
    kinds: tuple[str, ...]
    network: GraphNetwork
    how: str
    rational: bool  # every value an exact rational


def _exact_tier(
    classes: Sequence[tuple[str, ...]], nc: Sequence[Any], dc: Sequence[Any]
) -> tuple[_Found | None, list[str], bool]:
    """Decide every class of a tier exactly (:func:`~._exact_fit.solve_positive`).

    Returns the realisation with the simplest values (rational before algebraic), notes for
    the steps, and whether the tier was decided (False when a class's solutions form a
    continuum that the stronger saturation does not resolve either).
    """
    from ._exact_fit import simplicity, solve_positive

    best: tuple[tuple[int, int], tuple[str, ...], tuple[sympy.Expr, ...]] | None = None
    notes: list[str] = []
    decided = True
    for kinds in classes:
        _budget.check("the bridge's exact decision of a tier")
        polys = _polys(kinds)
        res = solve_positive(polys.P, polys.Q, _X, nc, dc, strong=False)
        if res.status == "continuum":
            res = solve_positive(polys.P, polys.Q, _X, nc, dc, strong=True)
        if res.status == "solutions":
            values = res.solutions[0]
            key = simplicity(values)
            if best is None or key < best[0]:
                best = (key, kinds, values)
        elif res.status == "continuum":
            decided = False
            notes.append(f"{''.join(kinds)}: a continuum of solutions, undecided")
    if best is None:
        return None, notes, decided
    _, kinds, values = best
    if all(v.is_Rational for v in values):
        how = "exactly with rational values (Groebner basis)"
        return _Found(kinds, bridge_network(kinds, list(values)), how, True), notes, True
    floats = [float(v) for v in values]
    how = "exactly with algebraic values (Groebner basis), given as floats"
    return _Found(kinds, bridge_network(kinds, floats), how, False), notes, True


def _numeric_tier(
    classes: Sequence[tuple[str, ...]],
    num_f: Sequence[float],
    den_f: Sequence[float],
    n_scaled: Sequence[Any],
    d_scaled: Sequence[Any],
    w0: sympy.Expr,
    z0: sympy.Expr,
    exact_target: bool,
) -> tuple[_Found | None, list[str], bool]:
    """The numerical search of a tier; for an exact target each solution is made exact where it
    can be (pinned to rationals)."""
    best: tuple[tuple[str, ...], list[Any], bool] | None = None
    for kinds in classes:
        _budget.check("the bridge's numerical search")
        polys = _polys(kinds)
        factors = [_factor(k, w0, z0) for k in kinds]
        for x in _numeric_solutions(polys, num_f, den_f):
            vals, point = _pin(polys, x, num_f, den_f, n_scaled, d_scaled, factors)
            if vals is not None and exact_target:
                best = (kinds, [sympy.Rational(v.numerator, v.denominator) for v in vals], True)
                break
            if best is None:
                best = (kinds, [float(v) for v in point], False)
        if best is not None and best[2]:
            break
    if best is None:
        return None, [], False
    kinds, params, is_exact = best
    real = _unscale(kinds, params, w0, z0, exact_target and is_exact)
    rational = exact_target and is_exact
    how = "exactly with rational values" if rational else "numerically (float values)"
    return _Found(kinds, real, how, rational), [], False


def _unit_floats(
    n_scaled: Sequence[Any], d_scaled: Sequence[Any]
) -> tuple[list[float], list[float]]:
    scale = max(abs(float(c)) for c in (*n_scaled, *d_scaled))
    return [float(c) / scale for c in n_scaled], [float(c) / scale for c in d_scaled]


def _symmetric_minimum_bridge(
    nc: Sequence[sympy.Expr], dc: Sequence[sympy.Expr]
) -> tuple[GraphNetwork, str] | None:
    """Closed form: the symmetric bridge L (1-a), R (1-b), R (a-0), L (b-0), C (a-b), or its dual.

    With ``L1 = L4 = L``, ``R2 = R3 = R`` and elastance ``E = 1/C5`` the bridge formula gives
    ``Z = (2 L R s^2 + L E s + R E)/(L s^2 + R s + 2 E)``, a minimum function
    (``b e = (sqrt(a f) - sqrt(c d))^2``). So ``Z = (a s^2 + b s + c)/(d s^2 + e s + f)`` is
    realised exactly when ``a f = 4 c d`` and ``b e = c d``, with ``R = a/(2d)``,
    ``L = a/(2e)``, ``C = d/b``. When ``1/Z`` satisfies these instead, the planar dual realises
    ``Z``: arms (1-a, 1-b, a-0, b-0, a-b) become C = L, 1/R, 1/R, C = L, L = C.
    """
    a, b, c = nc
    d, e, f = dc
    if not all(x.is_Rational and x > 0 for x in (a, b, c, d, e, f)):
        return None
    if a * f == 4 * c * d and b * e == c * d:
        R, L, C = a / (2 * d), a / (2 * e), d / b
        net = bridge_network(("L", "R", "R", "L", "C"), [L, R, R, L, 1 / C])
        return net, (
            "3 reactive elements: closed form, a f = 4 c d and b e = c d: the symmetric bridge "
            "R = a/(2d), L = a/(2e), C = d/b"
        )
    if d * c == 4 * f * a and e * b == f * a:  # 1/Z = (d s^2 + e s + f)/(a s^2 + b s + c)
        R, L, C = d / (2 * a), d / (2 * b), a / e
        net = bridge_network(("C", "R", "R", "C", "L"), [1 / L, 1 / R, 1 / R, 1 / L, C])
        return net, (
            "3 reactive elements: closed form, d c = 4 f a and e b = f a: the dual of the "
            "symmetric bridge for 1/Z (R = d/(2a), L = d/(2b), C = a/e), arms C = L, 1/R, 1/R, "
            "C = L, L = C"
        )
    return None


def _factor(kind: str, w0: sympy.Expr, z0: sympy.Expr) -> Fraction:
    """Parameter in target units = scaled parameter times this (elastance for capacitors)."""
    f = z0 if kind == "R" else z0 / w0 if kind == "L" else z0 * w0
    r = sympy.Rational(f)
    return Fraction(int(r.p), int(r.q))


def _unscale(
    kinds: Sequence[str], params: Sequence[Any], w0: sympy.Expr, z0: sympy.Expr, exact: bool
) -> GraphNetwork:
    """Undo the scaling: R -> z0 R, L -> z0 L / w0, elastance -> z0 w0 * elastance."""
    out: list[Any] = []
    for k, v in zip(kinds, params, strict=True):
        f = _factor(k, w0, z0)
        out.append(v * sympy.Rational(f.numerator, f.denominator) if exact else float(v) * float(f))
    return bridge_network(kinds, out)


def _bicubic_bridge(given: Immittance) -> Realisation:
    """An exact bicubic: the five-element Wheatstone bridge with the fewest reactive elements
    that realises it (:func:`netsynth.synthesis.catalogue.decide_bicubic` over the bridge
    classes, each decided exactly), or the proof that none does."""
    from .catalogue._bicubic import realise_bicubic

    z, _ = checked_impedance(given)
    network, steps = realise_bicubic(
        z,
        series_parallel=False,
        bridges=True,
        advice="the bridge method goes beyond five-element bridges for biquadratics only. Use "
        "'bott-duffin' (transformerless, any degree) or 'partial-fraction'",
    )
    _check(network, z)
    return Realisation(network, steps)


def _check(network: Network, z: Immittance) -> None:
    """Numerical nodal check on a frequency grid (a cheap guard; synthesize verifies exactly)."""
    w = np.logspace(-3, 3, 13)
    got = network.impedance_at(1j * w)
    want = np.asarray(z(1j * w), dtype=complex)
    err = np.max(np.abs(got - want) / np.maximum(np.abs(want), 1e-300))
    if not err < 1e-6:  # pragma: no cover - a bug
        raise NotRealisableError(f"internal error: the bridge {network} misses Z by {err:.3g}")
