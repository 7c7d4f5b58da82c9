"""Synthesis of biquadratics and bicubics through the catalogue of networks with <= 5 elements
(issue 17).

Run ``python benchmarks/bench_catalogue.py --json [--targets N] [--old M] [--budget S]
[--bicubics K] [--bicubic-old J]``: one JSON object with, per class of target, p50 / p95 / max
times and element counts of

``decide_s``
    the catalogue's decision alone (:func:`netsynth.synthesis.catalogue.decide`), every target;
``auto_s``
    ``synthesize(z, domain="electrical")`` (auto, which answers from the catalogue where it
    holds a realisation), every target, with the time budget ``--budget`` (default 3 s: a
    target that needs six or more elements runs today's six-element searches, about a minute
    uncut; the budget cuts them and the result says so);
``old_s``
    today's auto without the catalogue (its package's ``decide_impedance`` replaced by one that
    declines), the baseline measured in the same run, on the first ``--old`` targets (default
    40) with the same budget.

Targets (all six coefficients positive, positive-real, seeded): random integer biquadratics
(coefficients 1..20), and the impedances of random networks of the catalogue's five-element
classes (series-parallel with two reactive elements, bridges with two and three reactive
elements). Classes: ``regular``, ``non-regular, <= 5 elements`` (a five-element bridge or
N5 found), ``non-regular, >= 6``.

Bicubics (``bicubic`` in the JSON, ``--bicubics`` targets, default 100, ``0`` for none): the
impedances of random networks of every four- and five-element class of structural degree three
(:func:`netsynth.synthesis.catalogue._bicubic.candidates`), of three-element LC networks, of
six-element series-parallel networks with three reactive elements, and random positive-real
bicubics (coefficients 1..9), in turn. Per class (``bicubic, <= 5 elements, generic``: finite
and non-zero at 0 and inf with no pole or zero on the imaginary axis; ``bicubic, <= 5
elements, special``: the rest; ``bicubic, >= 6``: no network of at most five elements, proved),
``decide_s`` (:func:`~netsynth.synthesis.catalogue._bicubic.decide_bicubic` alone), ``auto_s``
and ``old_s`` (auto without the bicubic decision: ``_bicubic.decide_bicubic``, which ``auto``,
the series-parallel and the bridge method all call, replaced by one that declines, on the first ``--bicubic-old`` targets, default all, run after the new one so
that sympy's caches favour the baseline), with the same budget.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import sys
import time
from fractions import Fraction
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _targets(count: int, seed: int) -> list[Any]:
    import sympy

    from netsynth import Immittance
    from netsynth.positive_real import check_positive_real
    from netsynth.synthesis import _sp_catalogue as cat
    from netsynth.synthesis.catalogue import applies, entries
    from netsynth.synthesis.catalogue._configs import dual_shape, inverse_shape

    rng = random.Random(seed)
    five = [e for e in entries() if e.elements == 5 and e.reactive <= 3 and e.status != "never"]
    five = [e for e in five if cat.shape_polys(e.shape).degree == 2]
    out: list[Any] = []
    while len(out) < count:
        if len(out) % 2 == 0:
            cs = [rng.randint(1, 20) for _ in range(6)]
            z = Immittance(cs[:3], cs[3:]).cancel()
        else:
            e = rng.choice(five)
            shape = e.shape
            if rng.random() < 0.5:
                shape = dual_shape(shape)
            if rng.random() < 0.5:
                shape = inverse_shape(shape)
            vals = [sympy.Rational(rng.randint(1, 9), rng.randint(1, 9)) for _ in e.kinds]
            z = cat.build(shape, vals).impedance().cancel()
        if z.degree != 2:
            continue
        n = [Fraction(int(c.p), int(c.q)) for c in z.numerator.all_coeffs()]
        d = [Fraction(int(c.p), int(c.q)) for c in z.denominator.all_coeffs()]
        if not applies(n, d) or not check_positive_real(z).positive_real:
            continue
        out.append(z)
    return out


def _bicubic_targets(count: int, seed: int) -> list[Any]:
    import sympy

    from netsynth import Immittance
    from netsynth.positive_real import check_positive_real
    from netsynth.synthesis import _sp_catalogue as cat
    from netsynth.synthesis.catalogue._bicubic import candidates

    rng = random.Random(seed)
    classes = [k.shape for k in candidates() if k.orders[2] == 3 and k.elements >= 4]
    lc = [k.shape for k in candidates() if k.elements == 3]
    six = [sh for sh in cat.shapes(6) if cat.shape_orders(sh)[2] == 3]
    six = [sh for sh in six if cat.leaf_kinds(sh).count("R") == 3]
    out: list[Any] = []
    while len(out) < count:
        kind = len(out) % 8  # 4 of 8: five-element classes, 1: LC, 2: six elements, 1: random
        if kind == 7:
            cs = [rng.randint(1, 9) for _ in range(8)]
            z = Immittance(cs[:4], cs[4:]).cancel()
        else:
            pool = classes if kind < 4 else lc if kind == 4 else six
            shape = rng.choice(pool)
            vals = [
                sympy.Rational(rng.randint(1, 9), rng.randint(1, 9)) for _ in cat.leaf_kinds(shape)
            ]
            z = cat.build(shape, vals).impedance().cancel()
        if z.degree != 3 or not check_positive_real(z).positive_real:
            continue
        out.append(z)
    return out


def _special(z: Any) -> bool:
    """A pole or zero at 0, at infinity or on the imaginary axis: for a positive-real ``z``,
    where the even and odd parts of the numerator or the denominator share a root (every root
    is in the closed left half-plane, so a shared one is on the axis), or the degrees differ."""
    import sympy

    from netsynth.rational import s

    c = z.cancel()
    if c.num_degree != c.den_degree:
        return True
    for p in (c.numerator, c.denominator):
        coeffs = p.all_coeffs()[::-1]  # lowest power first
        even = sympy.Poly(sum(v * s**i for i, v in enumerate(coeffs) if i % 2 == 0), s)
        odd = sympy.Poly(sum(v * s ** (i - 1) for i, v in enumerate(coeffs) if i % 2 == 1), s)
        if coeffs[0] == 0 or sympy.gcd(even, odd).degree() > 0:
            return True
    return False


def _bicubic_rows(count: int, old: int, budget: float, seed: int) -> list[dict[str, Any]]:
    from netsynth.synthesis import synthesize
    from netsynth.synthesis.catalogue import _bicubic as bicubic

    rows = []
    for i, z in enumerate(_bicubic_targets(count, seed)):
        t0 = time.perf_counter()
        decision = bicubic.decide_bicubic(z)
        t_decide = time.perf_counter() - t0
        bicubic._fit.cache_clear()  # auto decides afresh, not from the fits remembered just now
        t0 = time.perf_counter()
        res = synthesize(z, domain="electrical", budget=budget)
        t_auto = time.perf_counter() - t0
        assert decision is not None
        row: dict[str, Any] = {
            "target": str(z),
            "special": _special(z),
            "catalogue": None if decision.candidate is None else decision.candidate.elements,
            "decided": decision.decided,
            "decide_s": t_decide,
            "auto_s": t_auto,
            "auto_elements": res.element_count,
            "auto_cut": res.budget_exhausted,
        }
        if i < old:  # the bicubic decision off everywhere (auto, series-parallel, bridge)
            row.update(_old_auto(z, budget, bicubic, "decide_bicubic", lambda *a, **k: None))
        rows.append(row)
    return rows


def _old_auto(z: Any, budget: float, module: Any, name: str, off: Any) -> dict[str, Any]:
    """``auto`` on ``z`` with ``module.name`` replaced by ``off`` (today's methods without the
    catalogue), timed: ``old_s``, ``old_elements`` and ``old_cut``."""
    from netsynth.synthesis import synthesize

    saved = getattr(module, name)
    setattr(module, name, off)
    try:
        t0 = time.perf_counter()
        before = synthesize(z, domain="electrical", budget=budget)
        return {
            "old_s": time.perf_counter() - t0,
            "old_elements": before.element_count,
            "old_cut": before.budget_exhausted,
        }
    finally:
        setattr(module, name, saved)


def _stats(xs: list[float]) -> dict[str, float]:
    import numpy as np

    if not xs:
        return {}
    a = np.array(xs)
    return {
        "n": len(xs),
        "p50": round(float(np.percentile(a, 50)), 4),
        "p95": round(float(np.percentile(a, 95)), 4),
        "max": round(float(a.max()), 4),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--targets", type=int, default=200)
    parser.add_argument("--old", type=int, default=40)
    parser.add_argument("--budget", type=float, default=3.0)
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--bicubics", type=int, default=100)
    parser.add_argument("--bicubic-old", type=int, default=None)
    args = parser.parse_args()

    import netsynth.synthesis.catalogue as pkg
    from netsynth.positive_real import check_positive_real
    from netsynth.synthesis import synthesize
    from netsynth.synthesis.catalogue import decide

    targets = _targets(args.targets, args.seed)
    rows = []
    for i, z in enumerate(targets):
        report = check_positive_real(z)
        n = [Fraction(int(c.p), int(c.q)) for c in z.numerator.all_coeffs()]
        d = [Fraction(int(c.p), int(c.q)) for c in z.denominator.all_coeffs()]
        t0 = time.perf_counter()
        decision = decide(n, d, regular=report.regular)
        t_decide = time.perf_counter() - t0
        t0 = time.perf_counter()
        res = synthesize(z, domain="electrical", budget=args.budget)
        t_auto = time.perf_counter() - t0
        row: dict[str, Any] = {
            "target": str(z),
            "regular": bool(report.regular),
            "catalogue": None if decision.hit is None else decision.hit.elements,
            "decided": decision.decided,
            "decide_s": t_decide,
            "auto_s": t_auto,
            "auto_elements": res.element_count,
            "auto_cut": res.budget_exhausted,
        }
        if i < args.old:
            row.update(_old_auto(z, args.budget, pkg, "decide_impedance", lambda *a, **k: None))
        rows.append(row)

    def cls(r: dict[str, Any]) -> str:
        if r["regular"]:
            return "regular"
        return "non-regular, <= 5 elements" if r["catalogue"] else "non-regular, >= 6"

    cubic = _bicubic_rows(
        args.bicubics,
        args.bicubics if args.bicubic_old is None else args.bicubic_old,
        args.budget,
        args.seed,
    )

    def cubic_cls(r: dict[str, Any]) -> str:
        if not r["catalogue"]:
            return "bicubic, >= 6"
        return "bicubic, <= 5 elements, " + ("special" if r["special"] else "generic")

    summary: dict[str, Any] = {}
    names = ("regular", "non-regular, <= 5 elements", "non-regular, >= 6")
    cubic_names = ("bicubic, <= 5 elements, generic", "bicubic, <= 5 elements, special")
    for name in (*names, *cubic_names, "bicubic, >= 6"):
        rs = [r for r in rows if cls(r) == name] + [r for r in cubic if cubic_cls(r) == name]
        olds = [r for r in rs if "old_s" in r]
        summary[name] = {
            "targets": len(rs),
            "decide_s": _stats([r["decide_s"] for r in rs]),
            "auto_s": _stats([r["auto_s"] for r in rs]),
            "auto_elements": sorted({r["auto_elements"] for r in rs}),
            "auto_cut_by_budget": sum(r["auto_cut"] for r in rs),
            "old_s": _stats([r["old_s"] for r in olds]),
            "old_elements": sorted({r["old_elements"] for r in olds}),
            "old_cut_by_budget": sum(r["old_cut"] for r in olds),
            "fewer_elements_than_old": sum(
                r["auto_elements"] < r["old_elements"] for r in olds if not r["auto_cut"]
            ),
            "fewer_or_same_elements_than_old": all(
                r["auto_elements"] <= r["old_elements"] or r["old_cut"] for r in olds
            ),
        }
    out = {
        "targets": len(rows),
        "budget_s": args.budget,
        "old_targets": min(args.old, len(rows)),
        "all_decided": all(r["decided"] for r in rows),
        "bicubic_targets": len(cubic),
        "bicubic_all_decided": all(r["decided"] for r in cubic),
        "load_average_1min": os.getloadavg()[0],
        "classes": summary,
    }
    print(json.dumps(out, indent=None if args.json else 2))


if __name__ == "__main__":
    main()
