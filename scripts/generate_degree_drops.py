"""Generate the degree-drop data of the six-element shapes (offline; issue 17).

Writes ``netsynth/synthesis/catalogue/data/degree_drops.json``: for every six-element R, L, C
shape that the exhaustive six-element searches fit (series-parallel shapes with an inductor, a
capacitor and one to three resistors, and the shapes built on a Wheatstone bridge,
:func:`netsynth.synthesis._sp_catalogue.bridge_shapes`, with all three kinds), whose impedance
``P/Q`` is finite and non-zero at ``s = 0`` and ``s = inf`` and of degree ``d >= 3``: the
factors of its principal subresultant coefficients that can vanish at positive element values.

Why it decides shapes: ``P`` and ``Q`` have coefficients that are polynomials in the element
parameters with non-negative coefficients (sums over trees, Kirchhoff), so at positive values
their leading coefficients are positive and their formal degree is their degree. The impedance
has degree ``d - k`` exactly when ``gcd(P, Q)`` has degree ``k``, and ``deg gcd(P, Q) >= k`` if
and only if the principal subresultant coefficients ``psc_0 = Res(P, Q), psc_1, ..., psc_{k-1}``
all vanish (S. Basu, R. Pollack, M.-F. Roy, *Algorithms in Real Algebraic Geometry*, 2nd ed.,
Springer 2006, Proposition 4.24). ``psc_j`` is the determinant of the Sylvester matrix with its
last ``j`` rows of each block and its last ``2 j`` columns deleted (ibid., Notation 4.22). A
factor whose coefficients all have one sign is non-zero at every positive point, so when every
irreducible factor of ``psc_j`` is such a factor, no positive values make the shape's degree drop
by more than ``j``: the shape cannot realise a target of degree below ``d - j``. That is a proof,
and it costs nothing at run time. The data keep, for ``j = 0 .. d - 3`` (what a biquadratic
target needs), the factors of ``psc_j`` that are *not* of one sign (as text in the parameters
``x0, x1, ...`` of :func:`netsynth.synthesis._sp_catalogue.shape_polys`); an empty list is the
proof.

Usage::

    python scripts/generate_degree_drops.py            # regenerate everything (about 3 minutes)
    python scripts/generate_degree_drops.py --check 20 # regenerate 20 sampled entries, compare
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from pathlib import Path
from typing import Any

import sympy

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from netsynth.synthesis import _sp_catalogue as cat  # noqa: E402

DATA = ROOT / "netsynth" / "synthesis" / "catalogue" / "data" / "degree_drops.json"


def shapes() -> list[Any]:
    """The six-element shapes of the exhaustive searches, finite and non-zero at 0 and inf, of
    degree three or more, in a fixed order."""
    out = []
    for sh in cat.shapes(6):
        kinds = cat.leaf_kinds(sh)
        if "L" in kinds and "C" in kinds and 1 <= kinds.count("R") <= 3:
            out.append(sh)
    for sh in cat.bridge_shapes():
        if {"R", "L", "C"} <= set(cat.leaf_kinds(sh)):
            out.append(sh)
    kept = []
    for sh in out:
        at_zero, at_infinity, degree = cat.shape_orders(sh)
        if (at_zero, at_infinity) == (0, 0) and degree >= 3:
            kept.append(sh)
    return kept


def psc(p: list[Any], q: list[Any], j: int, xs: tuple[sympy.Symbol, ...]) -> sympy.Poly:
    """The ``j``-th principal subresultant coefficient of the polynomials with coefficient
    lists ``p`` and ``q`` (highest power first; polynomials in ``xs``), as a determinant
    (Basu, Pollack & Roy, Notation 4.22), computed fraction-free over ``ZZ[xs]``
    (:class:`sympy.polys.matrices.DomainMatrix`, Bareiss)."""
    from sympy.polys.matrices import DomainMatrix

    m, n = len(p) - 1, len(q) - 1
    width = m + n - j
    rows = [[0] * i + list(p) + [0] * (width - m - 1 - i) for i in range(n - j)]
    rows += [[0] * i + list(q) + [0] * (width - n - 1 - i) for i in range(m - j)]
    size = m + n - 2 * j
    ring = sympy.ZZ[xs]
    matrix = DomainMatrix(
        [[ring.from_sympy(sympy.sympify(e)) for e in r[:size]] for r in rows], (size, size), ring
    )
    return sympy.Poly(ring.to_sympy(matrix.det()), *xs)


def _one_sign(f: sympy.Poly) -> bool:
    cs = f.coeffs()
    return all(c > 0 for c in cs) or all(c < 0 for c in cs)


def derive(shape: Any) -> dict[str, Any]:
    """The entry of one shape: its text, degree and, per ``j``, the factors of ``psc_j`` that
    can vanish at positive values."""
    start = time.perf_counter()
    info = cat.shape_polys(shape)
    xs = info.params
    p = [sympy.expand(c) for c in info.P.all_coeffs()]
    q = [sympy.expand(c) for c in info.Q.all_coeffs()]
    drops = []
    for j in range(info.degree - 2):
        value = psc(p, q, j, xs)
        if value.is_zero:  # P and Q share a factor for every value: no proof from this j
            drops.append(None)
            break
        if _one_sign(value):  # then positive or negative at every positive point: a proof
            loose: list[str] = []
        else:
            factors = [f for f, _ in sympy.factor_list(value.as_expr(), *xs)[1]]
            loose = sorted(str(f) for f in factors if not _one_sign(sympy.Poly(f, *xs)))
        drops.append(loose)
        if not loose:
            break  # the degree cannot drop by more than j: the rest is not needed
    return {
        "shape": repr(shape),
        "text": cat.shape_text(shape),
        "degree": info.degree,
        "drops": drops,
        "seconds": round(time.perf_counter() - start, 2),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", type=int, metavar="N", help="regenerate N sampled entries")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    todo = shapes()
    if args.check is not None:
        stored = {e["shape"]: e for e in json.loads(DATA.read_text())["shapes"]}
        if len(stored) != len(todo):
            print(f"stored {len(stored)} shapes, enumerated {len(todo)}")
            return 1
        bad = 0
        for sh in random.Random(args.seed).sample(todo, min(args.check, len(todo))):
            entry = derive(sh)
            same = {**entry, "seconds": 0} == {**stored.get(entry["shape"], {}), "seconds": 0}
            bad += not same
            print(f"{'ok ' if same else 'DIFFERENT'} {entry['text']} ({entry['seconds']} s)")
        return 1 if bad else 0
    import multiprocessing

    out = []
    with multiprocessing.Pool(args.workers) as pool:
        for i, entry in enumerate(pool.imap(derive, todo, chunksize=8)):
            if i % 100 == 0:
                print(f"{i + 1}/{len(todo)} {entry['text']}: {entry['drops']}", flush=True)
            out.append(entry)
    DATA.parent.mkdir(parents=True, exist_ok=True)
    DATA.write_text(
        json.dumps(
            {
                "about": "generated by scripts/generate_degree_drops.py; do not edit",
                "parameters": "x0, x1, ... of _sp_catalogue.shape_polys, in leaf order",
                "shapes": out,
            },
            separators=(",", ":"),
        )
        + "\n"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
