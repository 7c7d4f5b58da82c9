"""The searches over the shape catalogue (:mod:`netsynth.synthesis._sp_catalogue`): the
elimination of every shape of up to four elements, the exhaustive six-element search and the
seven-element family, each fitted exactly.

Part of :mod:`netsynth.synthesis.series_parallel`; it builds on :mod:`.trees`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import sympy

from .. import _budget
from .._parallel import ordered_map
from .trees import _par, _ser, _Tree

__all__: list[str] = []


def _behaviour(order0: int, orderinf: int) -> str:
    at0 = {-1: "a pole at s = 0", 0: "Z(0) finite and non-zero", 1: "a zero at s = 0"}[order0]
    atinf = {-1: "a zero at s = inf", 0: "Z(inf) finite and non-zero", 1: "a pole at s = inf"}[
        orderinf
    ]
    return f"{at0}, {atinf}"


def _orders(num: sympy.Poly, den: sympy.Poly) -> tuple[int, int]:
    def low(p: sympy.Poly) -> int:
        cs = p.all_coeffs()
        return next(i for i, c in enumerate(reversed(cs)) if c != 0)

    return low(num) - low(den), int(num.degree()) - int(den.degree())


def _is_lossless(num: sympy.Poly, den: sympy.Poly) -> bool:
    """``Re Z(jw) = 0`` for every ``w``: the even part ``N(s) D(-s) + N(-s) D(s)`` vanishes."""
    from ...rational import s

    ns, ds = num.as_expr(), den.as_expr()
    ev = sympy.expand(ns * ds.subs(s, -s) + ns.subs(s, -s) * ds)
    return bool(ev == 0)


def _candidate_shapes(
    n: int, num: sympy.Poly, den: sympy.Poly, admit: Callable[[tuple[str, ...]], bool]
) -> tuple[int, list[tuple[int, str, Any]]]:
    """The irreducible ``n``-element shapes whose kinds ``admit`` accepts (a cheap test, made
    first) and whose behaviour at ``s = 0`` and ``s = inf`` and degree can match ``num/den``:
    the number of shapes and the ``(reactive count, text, shape)`` of those, in search order."""
    from .. import _sp_catalogue as cat

    order0, orderinf = _orders(num, den)
    degree = max(int(num.degree()), int(den.degree()))
    all_shapes = cat.shapes(n)
    matching = []
    for sh in all_shapes:
        kinds = cat.leaf_kinds(sh)
        if not admit(kinds):
            continue
        _budget.check(f"series-parallel's catalogue of {n}-element shapes")
        at_zero, at_infinity, shape_degree = cat.shape_orders(sh)  # no polynomial is built
        if at_zero == order0 and at_infinity == orderinf and shape_degree >= degree:
            matching.append((len(kinds) - kinds.count("R"), cat.shape_text(sh), sh))
    matching.sort(key=lambda m: (m[0], m[1]))
    return len(all_shapes), matching


def _eliminate(
    num: sympy.Poly, den: sympy.Poly, up_to: int, steps: list[str]
) -> tuple[Any, Any] | None:
    """Fit every irreducible shape with 2..``up_to`` elements whose behaviour at 0 and inf matches;
    return the first ``(shape, fit)`` that realises ``Z`` (fewest elements, then fewest reactive
    elements), recording the eliminated ones in ``steps``."""
    from .. import _sp_catalogue as cat

    order0, orderinf = _orders(num, den)
    degree = max(int(num.degree()), int(den.degree()))
    lossless = _is_lossless(num, den)  # a lossless Z needs a shape without resistors
    n_list = list(num.all_coeffs())
    d_list = list(den.all_coeffs())
    for n in range(2, up_to + 1):
        total, matching = _candidate_shapes(
            n, num, den, lambda kinds: ("R" not in kinds) == lossless
        )
        reasons: list[str] = []
        for _, text, sh in matching:
            _budget.check(f"series-parallel's elimination of {n}-element shapes")
            fit = cat.fit_shape(sh, n_list, d_list)
            if fit.values is not None:
                steps.append(
                    f"{n} elements: {total} shapes, {len(matching)} with Z's behaviour "
                    f"at s = 0 and s = inf; {text} fits ({fit.reason})"
                    + (f"; eliminated before it: {'; '.join(reasons)}" if reasons else "")
                )
                return sh, fit
            reasons.append(f"{text}: {fit.reason}")
        if matching:
            steps.append(
                f"{n} elements eliminated: of {total} irreducible shapes, "
                f"{len(matching)} have {_behaviour(order0, orderinf)} and degree >= {degree}"
                + ("" if lossless else " with a resistor")
                + "; none fits exactly - "
                + "; ".join(reasons)
            )
        else:
            steps.append(
                f"{n} elements eliminated: none of the {total} irreducible shapes has "
                f"{_behaviour(order0, orderinf)}, degree >= {degree}"
                + ("" if lossless else " and a resistor")
            )
    return None


def _six_element_scan(
    num: sympy.Poly, den: sympy.Poly, steps: list[str]
) -> tuple[tuple[Any, Any] | None, list[str]]:
    """Fit every six-element shape that could realise a non-regular biquadratic, exactly.

    Excluded without fitting, by theorems: shapes with at most two reactive elements (they
    realise only regular biquadratics, Jiang & Smith 2011), shapes whose reactive elements are
    all inductors or all capacitors (an RL or RC impedance has ``Re Z(jw)`` monotone in ``w``
    (Foster's partial fractions), so it is regular), shapes whose behaviour at ``s = 0`` and
    ``s = inf`` or whose degree cannot match, and shapes whose degree cannot fall to the
    target's at any positive element values (:mod:`netsynth.synthesis.catalogue._degree_drops`,
    offline data with its proof). Every other shape is decided by
    :func:`netsynth.synthesis._sp_catalogue.fit_shape`. Returns the first ``(shape, fit)`` that
    realises ``Z`` (fewest reactive elements first) and the shapes left undecided."""
    import time
    from contextlib import closing

    from ..catalogue._degree_drops import PROOF, cannot_reach

    order0, orderinf = _orders(num, den)
    n_list, d_list = list(num.all_coeffs()), list(den.all_coeffs())
    total, candidates = _candidate_shapes(6, num, den, _six_element_kinds)
    degree = max(int(num.degree()), int(den.degree()))
    matching = [m for m in candidates if not cannot_reach(m[2], degree)]
    proved = (
        f"; {len(candidates) - len(matching)} of them are excluded without a fit: {PROOF}"
        if len(matching) < len(candidates)
        else ""
    )
    start = time.perf_counter()
    undecided: list[str] = []
    # the fits run in worker processes where possible, each building the symbolic impedances
    # of the shapes it fits (the filter above needed none of them)
    jobs = [(sh, n_list, d_list) for _, _, sh in matching]
    with closing(
        ordered_map(_fit_job, jobs, where="series-parallel's exhaustive six-element search")
    ) as fits:
        for (_, text, sh), fit in zip(matching, fits, strict=True):
            if fit.values is not None:
                steps.append(
                    f"6 elements: {len(candidates)} of {total} irreducible shapes can realise "
                    f"a non-regular biquadratic{proved}; {text} fits ({fit.reason})"
                )
                return (sh, fit), undecided
            if not fit.decided:
                undecided.append(text)
    steps.append(
        f"6 elements eliminated: of {total} irreducible six-element shapes, "
        f"{len(candidates)} have {_behaviour(order0, orderinf)}, a resistor and three or more "
        "reactive elements of both kinds (two reactive elements realise only regular "
        "biquadratics, Jiang & Smith 2011; with one kind the impedance is RL or RC, whose "
        f"Re Z(jw) is monotone, so regular){proved}; {len(matching)} fitted: "
        + (
            f"none fits, each decided exactly ({time.perf_counter() - start:.1f} s)"
            if not undecided
            else f"none fits, but {len(undecided)} are undecided (a continuum of solutions "
            f"with no positive point found): {', '.join(undecided)}"
        )
    )
    return None, undecided


def _seven_shapes() -> list[tuple[str, Any]]:
    """The seven-element family ``(C1 | R1) + (L1 | (R2 + (C2 | (L2 + R3))))`` with its dual
    (series and parallel swapped, L and C swapped), frequency-inverse (L and C swapped) and the
    dual of that: ``(label, shape)`` pairs, shapes canonical as in
    :mod:`netsynth.synthesis._sp_catalogue`."""
    from .. import _sp_catalogue as cat

    def canon(sh: Any) -> Any:
        if isinstance(sh, str):
            return sh
        return (sh[0], tuple(sorted((canon(c) for c in sh[1]), key=cat._sort_key)))

    def swap(sh: Any, dual: bool, inverse: bool) -> Any:
        if isinstance(sh, str):
            return {"L": "C", "C": "L"}.get(sh, sh) if dual != inverse else sh
        op = {"S": "P", "P": "S"}[sh[0]] if dual else sh[0]
        return (op, tuple(swap(c, dual, inverse) for c in sh[1]))

    base = ("S", (("P", ("C", "R")), ("P", ("L", ("S", ("R", ("P", ("C", ("S", ("L", "R"))))))))))
    labels = ("", "dual", "frequency-inverse", "dual of the frequency-inverse")
    flags = ((False, False), (True, False), (False, True), (True, True))
    return [(lab, canon(swap(base, d, i))) for lab, (d, i) in zip(labels, flags, strict=True)]


def _seven_element_family(
    num: sympy.Poly, den: sympy.Poly, steps: list[str]
) -> tuple[Any, tuple[Any, ...]] | None:
    """Fit the four orientations of a seven-element, four-reactive family exactly.

    ``(C1 | R1) + (L1 | (R2 + (C2 | (L2 + R3))))`` has ``Z(0) = R1`` and ``Z(inf) = R2`` (at
    ``s = 0`` the capacitors open and the inductors short; at ``s = inf`` the reverse), and its
    other five values are fixed by the remaining coefficient equations, decided exactly by
    :func:`netsynth.synthesis._sp_catalogue.fit_shape` (about half a second each). Found here
    by a numerical search over all 2320 seven-element shapes that could realise
    ``(7 s^2 + 9 s + 2)/(4 s^2 + s + 4)``; one of the four orientations realises 58 of the first
    60 random non-regular biquadratics outside the six-element closed forms (seed 5 of
    ``benchmarks/bench_six_element.py``; not ``(4 s^2 + 6 s + 8)/(7 s^2 + 3 s + 3)`` or
    ``(6 s^2 + 7 s + 5)/(s^2 + 4 s + 9)``, for which a numerical search over every seven-element
    shape found nothing either). It cannot realise a minimum function (Hughes & Smith,
    IEEE TAC 59(7), 2014: series-parallel realisations of biquadratic minimum functions need
    as many reactive elements as Bott-Duffin's six). Returns ``(shape, element values)`` of the
    first orientation that fits, or None."""
    from .. import _sp_catalogue as cat

    n_list, d_list = list(num.all_coeffs()), list(den.all_coeffs())
    orders = _orders(num, den)
    tried = []
    for label, shape in _seven_shapes():
        info = cat.shape_polys(shape)
        if (info.order_at_zero, info.order_at_infinity) != orders:
            continue
        _budget.check("series-parallel's seven-element family")
        fit = cat.fit_shape(shape, n_list, d_list)
        text = cat.shape_text(shape) + (f" ({label})" if label else "")
        if fit.values is not None:
            steps.append(f"7 elements: {text} fits ({fit.reason})")
            return shape, fit.values
        tried.append(f"{text}: {fit.reason}")
    steps.append("7 elements: the four-reactive family does not fit - " + "; ".join(tried))
    return None


def _six_element_kinds(kinds: tuple[str, ...]) -> bool:
    """The kinds a six-element shape needs to realise a non-regular biquadratic: inductors and
    capacitors, and one to three resistors (three or more reactive elements)."""
    return "L" in kinds and "C" in kinds and 1 <= kinds.count("R") <= 3


def _fit_job(job: tuple[Any, list[Any], list[Any]]) -> Any:
    """One shape's exact fit, for :func:`netsynth.synthesis._parallel.ordered_map`."""
    from .. import _sp_catalogue as cat

    shape, n_list, d_list = job
    return cat.fit_shape(shape, n_list, d_list)


def _shape_tree(shape: Any, values: Sequence[Any]) -> _Tree:
    it = iter(values)

    def walk(sh: Any) -> _Tree:
        if isinstance(sh, str):
            v = next(it)
            return (sh, v)
        op, children = sh
        parts = [walk(ch) for ch in children]
        return _ser(*parts) if op == "S" else _par(*parts)

    return walk(shape)
