"""Exact decision of whether a parametrised network realises a target (``_exact_fit``).

Independent references: networks built here with known rational values (so a solution is known
by construction and must be among those returned), hand-solvable systems (R + L, R1 + R2), and
numerical signs of algebraic numbers (mpmath through ``sympy.N``) for :func:`is_positive`.
"""

from __future__ import annotations

import random

import pytest
import sympy

from netsynth.rational import s
from netsynth.synthesis import bridge as br
from netsynth.synthesis._exact_fit import is_positive, positive_factors, solve_positive

Q = sympy.Rational
x0, x1, x2 = sympy.symbols("x0 x1 x2", positive=True)


def test_series_r_l_solved_exactly() -> None:
    # Z = x0 + x1 s against 2 + 3 s: the unique solution x0 = 2, x1 = 3
    res = solve_positive(sympy.Poly(x1 * s + x0, s), sympy.Poly(1, s), (x0, x1), [3, 2], [1])
    assert res.status == "solutions" and res.solutions == ((2, 3),)


def test_solution_that_is_not_positive_is_rejected() -> None:
    # x0 x1 s + (x0 + x1) against s + 1: x0 x1 = 1 and x0 + x1 = 1 have only complex solutions
    P = sympy.Poly(x0 * x1 * s + x0 + x1, s)
    res = solve_positive(P, sympy.Poly(1, s), (x0, x1), [1, 1], [1])
    assert res.status == "none" and "not all real and positive" in res.reason
    # against s + 2 the same equations have the positive solution x0 = x1 = 1
    assert solve_positive(P, sympy.Poly(1, s), (x0, x1), [1, 2], [1]).solutions == ((1, 1),)


def test_equation_of_one_sign_has_no_positive_solution() -> None:
    # against s - 1: x1 = 1 and x0 = -1; the equation x0 + 1 = 0 has no positive root
    res = solve_positive(sympy.Poly(x1 * s + x0, s), sympy.Poly(1, s), (x0, x1), [1, -1], [1])
    assert res.status == "none" and "of one sign" in res.reason
    # R + L cannot be 1/s: x1 = 0 is forced, and a parameter is never zero
    res = solve_positive(sympy.Poly(x1 * s + x0, s), sympy.Poly(1, s), (x0, x1), [1], [1, 0])
    assert res.status == "none" and "of one sign" in res.reason


def test_inconsistent_equations() -> None:
    # x0 x1 (s^2 + s) + 1 against s^2 + 2 s + 1: x0 x1 = 1 and x0 x1 = 2 at once
    P = sympy.Poly(x0 * x1 * s**2 + x0 * x1 * s + 1, s)
    res = solve_positive(P, sympy.Poly(1, s), (x0, x1), [1, 2, 1], [1])
    assert res.status == "none" and "{1}" in res.reason


def test_continuum() -> None:
    # R1 + R2 = 3 Ohm has a line of solutions
    res = solve_positive(sympy.Poly(x0 + x1, s), sympy.Poly(1, s), (x0, x1), [3], [1])
    assert res.status == "continuum" and res.solutions == ()


def test_degenerate_component_is_removed() -> None:
    # bridge C (1-a), R (1-b), R (a-0), L (b-0), R (a-b) against the minimum function
    # (s^2 + 2 s + 1)/(s^2 + 2 s + 9): the plain equations have a component of solutions on
    # x2 + x4 = 0 (a sum of resistances: never at positive values). Dropping the factors that
    # cannot vanish at positive values (step 0) removes it, and so does the strong saturation.
    polys = br._polys(tuple("CRRLR"))
    x = br._X
    assert x[2] + x[4] in positive_factors(polys.P, polys.Q)
    n_poly, d_poly = sympy.Poly([1, 2, 1], s), sympy.Poly([1, 2, 9], s)
    eqs = [e for e in (polys.P * d_poly - polys.Q * n_poly).all_coeffs() if e != 0]
    t = sympy.Dummy("t")
    plain = sympy.groebner([*eqs, t * sympy.Mul(*x) - 1], t, *x, order="grevlex")
    assert not plain.is_zero_dimensional and list(plain.exprs) != [1]  # a continuum, unreduced
    for strong in (False, True):
        res = solve_positive(polys.P, polys.Q, x, [1, 2, 1], [1, 2, 9], strong=strong)
        assert res.status == "none"


@pytest.mark.parametrize("reactive", [2, 3])
def test_known_values_are_among_the_solutions(reactive: int) -> None:
    """A bridge built with rational values: those values solve the equations, so a complete
    solver lists them (zero-dimensional cases) or reports a continuum."""
    rng = random.Random(8608 + reactive)
    zero_dimensional = 0
    for _ in range(6):
        kinds = rng.choice(br.bridge_classes(reactive))
        polys = br._polys(kinds)
        known = tuple(Q(rng.randint(1, 6), rng.randint(1, 3)) for _ in range(5))
        sub = dict(zip(br._X, known, strict=True))
        num = [c.subs(sub) for c in polys.P.all_coeffs()]
        den = [c.subs(sub) for c in polys.Q.all_coeffs()]
        res = solve_positive(polys.P, polys.Q, br._X, num, den)
        assert res.status in ("solutions", "continuum"), (kinds, known, res.reason)
        if res.status == "solutions":
            zero_dimensional += 1
            assert known in res.solutions, (kinds, known, res.solutions)
            target = sympy.Poly(num, s), sympy.Poly(den, s)
            for values in res.solutions:  # every returned solution is one: P D - Q N = 0
                vs = dict(zip(br._X, values, strict=True))
                p_val = sympy.Poly(polys.P.as_expr().subs(vs), s)
                q_val = sympy.Poly(polys.Q.as_expr().subs(vs), s)
                residual = (p_val * target[1] - q_val * target[0]).all_coeffs()
                assert all(abs(complex(sympy.N(c, 30))) < 1e-20 for c in residual)
    assert zero_dimensional >= 2


def test_is_positive() -> None:
    r = sympy.sqrt(2)
    assert is_positive(Q(1, 3)) and not is_positive(Q(-1, 3))
    assert is_positive(r - 1) and not is_positive(1 - r)
    assert not is_positive(1 + sympy.I)
    assert is_positive(sympy.CRootOf(sympy.Poly([1, 0, 0, -2], sympy.Symbol("y")), 0))
    # the three real roots of y^3 - 3 y + 1, written by sympy with complex radicals
    y = sympy.Symbol("y")
    for root in sympy.solve(y**3 - 3 * y + 1, y):
        value = complex(sympy.N(root, 50))
        assert abs(value.imag) < 1e-40
        assert is_positive(root) == (value.real > 0)


def test_linear_equations_are_substituted() -> None:
    # R0 + (R1 | L) against (3 s + 2)/(s + 1), x2 the inductance: Z(0) = x0 = 2 and
    # Z(inf) = x0 + x1 = 3 are linear and substituted; the pole -x1/x2 = -1 fixes x2 = 1
    P = sympy.Poly(x0 * x1 + (x0 + x1) * x2 * s, s)
    Q = sympy.Poly(x1 + x2 * s, s)
    res = solve_positive(P, Q, (x0, x1, x2), [3, 2], [1, 1])
    assert res.status == "solutions" and res.solutions == ((2, 1, 1),)


def test_eliminated_parameters_are_expressed_in_the_free_ones() -> None:
    # x1 - x2 = 0 is solved first, for x2 = x1; then x1 = 2 x0 + 1. x2's value must be rewritten
    # in x0 too, or the saturation and the back-substitution would use x1, which is no longer a
    # variable of the basis
    from netsynth.synthesis._exact_fit import _reduce

    x3 = sympy.Symbol("x3", positive=True)
    eqs = [x1 - x2, x2 - 2 * x0 - 1, x0 * x0 * x3 - x3 - 3]
    reduced = _reduce(eqs, [x0, x1, x2, x3])
    assert reduced is not None
    rest, free, subs = reduced
    assert list(subs) == [x2, x1] and free == [x0, x3]
    assert all(v.free_symbols <= set(free) for v in subs.values())
    assert sympy.expand(subs[x2] - (2 * x0 + 1)) == 0 and sympy.expand(subs[x1] - subs[x2]) == 0


def test_multiple_root_outside_shape_position_is_found() -> None:
    # <(x - y)^2, y^5 - y - 1>: one real solution, a double root, x = y = the real root of the
    # quintic. Its lexicographic basis is not in shape position (leading term x^2), and
    # sympy.solve returns no solution for it, which once read as "no solution" (a false proof).
    from netsynth.synthesis._exact_fit import _triangular_solutions

    x, y = sympy.symbols("x y")
    lex = sympy.groebner([(x - y) ** 2, y**5 - y - 1], x, y, order="lex")
    sols = _triangular_solutions(list(lex.exprs), [x, y])
    assert len(sols) == 1
    root = sympy.nsolve(y**5 - y - 1, y, 1.2, prec=40)
    assert all(abs(sympy.N(v, 30) - root) < 1e-25 for v in sols[0])


def test_solutions_that_the_last_variable_does_not_separate() -> None:
    # x^2 = 1, y^2 = 1: four solutions sharing values of y, and a double root on top of them
    from netsynth.synthesis._exact_fit import _triangular_solutions

    x, y = sympy.symbols("x y")
    lex = sympy.groebner([x**2 - 1, (y**2 - 1) ** 2], x, y, order="lex")
    sols = set(_triangular_solutions(list(lex.exprs), [x, y]))
    assert sols == {(a, b) for a in (-1, 1) for b in (-1, 1)}
