"""A shape's impedance as arrays (``_shape_numeric``) against the symbolic shape impedance of
``_sp_catalogue.shape_polys`` (sympy ``Poly`` arithmetic; it shares the bridge formula,
``bridge_pq``) and, independently, nodal analysis of the built network
(``GraphNetwork.impedance_at``) at random values."""

from __future__ import annotations

import random

import numpy as np
import sympy

from netsynth.synthesis import _sp_catalogue as cat
from netsynth.synthesis._shape_numeric import batched_roots, equations, shape_form


def _sample() -> list[object]:
    rng = random.Random(7)
    return rng.sample(cat.bridge_shapes(), 12) + rng.sample(cat.shapes(5), 6)


def test_bridge_catalogue_size() -> None:
    # 3^5 kind assignments of a bridge, each with a sixth element in series or in parallel at
    # the port or in an arm, up to the bridge's four symmetries: counted by construction
    assert len(cat.bridge_shapes()) == 1134
    assert all(any(k == "B" for k in repr(sh).split("'")) for sh in cat.bridge_shapes())


def test_form_matches_the_symbolic_impedance() -> None:
    for sh in _sample():
        form, sp = shape_form(sh), cat.shape_polys(sh)
        assert form.kinds == sp.kinds
        assert (form.order_at_zero, form.order_at_infinity, form.degree) == (
            sp.order_at_zero,
            sp.order_at_infinity,
            sp.degree,
        )
        xs = sp.params
        s = sympy.Symbol("s")
        for arr, poly in ((form.p, sp.P), (form.q, sp.Q)):
            expr = sum(
                int(arr[k, j]) * sympy.Mul(*[x**e for x, e in zip(xs, row, strict=True)]) * s**j
                for k, row in enumerate(form.exponents.tolist())
                for j in range(arr.shape[1])
            )
            assert sympy.expand(expr - poly.as_expr().subs(poly.gen, s)) == 0


def test_form_matches_nodal_analysis_of_the_network() -> None:
    rng = np.random.default_rng(3)
    w = np.array([0.3, 1.0, 4.0])
    for sh in _sample():
        form = shape_form(sh)
        params = rng.uniform(0.5, 2.0, len(form.kinds))
        values = [1.0 / p if k == "C" else p for k, p in zip(form.kinds, params, strict=True)]
        got = cat.build(sh, values).impedance_at(1j * w)
        mono = np.prod(params[None, :] ** form.exponents, axis=1)
        powers = (1j * w)[:, None] ** np.arange(form.p.shape[1])[None, :]
        p = powers @ (mono @ form.p.astype(float))
        powers = (1j * w)[:, None] ** np.arange(form.q.shape[1])[None, :]
        q = powers @ (mono @ form.q.astype(float))
        assert np.allclose(got, p / q, rtol=1e-10)


def test_equations_vanish_at_a_network_built_with_known_values() -> None:
    # bridge(C 4, R 1, R 1, C 4, R 3 | L 1) has Z = (12s^2+5s+6)/(28s^2+13s+3): the equations
    # vanish exactly there, and the batched search finds that point (elastance 1/4 for C)
    sh = cat._bridge(("C", "R", "R", "C", ("P", ("R", "L"))))
    form = shape_form(sh)
    g = equations(form, [12, 5, 6], [28, 13, 3])
    truth = [0.25, 1.0, 1.0, 0.25, 3.0, 1.0]
    mono = np.prod(np.array(truth)[None, :] ** form.exponents, axis=1)
    assert np.allclose(mono @ g.astype(float), 0.0, atol=1e-12)
    points, residuals = batched_roots(form.exponents, g)
    best = int(np.argmin(residuals))
    assert residuals[best] < 1e-10 and np.allclose(points[best], truth, rtol=1e-4)
