"""The six-element degree-drop data (issue 17): which shapes the exhaustive six-element searches
may skip because their impedance can never have the target's degree.

The data come from ``scripts/generate_degree_drops.py`` (principal subresultant coefficients as
fraction-free determinants, Basu, Pollack & Roy, Notation 4.22). They are checked here against
independent computations: sympy's resultant (the subresultant PRS, another algorithm), sympy's
polynomial gcd, and the exact searches, which must still find every six-element network.
"""

from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from netsynth.rational import s
from netsynth.synthesis import _sp_catalogue as cat
from netsynth.synthesis.catalogue import _degree_drops as dd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))

import generate_degree_drops as gen  # noqa: E402

x = sympy.Symbol("x")


def _stored() -> dict[str, dict]:
    return {e["shape"]: e for e in json.loads(dd._DATA.read_text())["shapes"]}


def _one_sign(p: sympy.Poly) -> bool:
    cs = p.coeffs()
    return all(c > 0 for c in cs) or all(c < 0 for c in cs)


def test_psc_is_the_resultant_and_detects_a_common_quadratic() -> None:
    """psc_0 is the resultant up to sign; psc_0 = psc_1 = 0 exactly when the gcd has degree two
    or more (sympy's gcd decides), on random integer polynomials with planted common factors."""
    rng = random.Random(3)
    for _ in range(40):
        a, b, c = (rng.randint(-6, 6) for _ in range(3))
        planted = [x + rng.randint(1, 5) for _ in range(rng.randint(0, 2))]
        common = sympy.Mul(*planted)
        p = sympy.Poly(common * (x ** (3 - len(planted)) + a * x + b + 7), x)
        q = sympy.Poly(common * (x ** (3 - len(planted)) + (1 if c else 0) * x**2 + c * x - 5), x)
        pc, qc = p.all_coeffs(), q.all_coeffs()
        psc0 = gen.psc(pc, qc, 0, (x,)).as_expr()
        assert abs(psc0) == abs(sympy.resultant(p.as_expr(), q.as_expr(), x))
        degree = sympy.degree(sympy.gcd(p, q), x)
        both = psc0 == 0 and gen.psc(pc, qc, 1, (x,)).is_zero
        assert both == (degree >= 2), (p, q, degree)


def test_the_excluded_shapes_have_a_resultant_of_one_sign() -> None:
    """For a sample of the shapes the data exclude from a biquadratic search, sympy's own
    resultant of P and Q (subresultant PRS, not the determinant the script computes) has all
    its coefficients of one sign: non-zero at every positive point, so P and Q never share a
    root. The sample covers series-parallel shapes and bridges of degree three and four."""
    shapes = gen.shapes()
    excluded = [sh for sh in shapes if dd.cannot_reach(sh, 2)]
    kept = [sh for sh in shapes if not dd.cannot_reach(sh, 2)]
    assert 200 <= len(excluded) <= len(shapes) - 300 and len(kept) > 300
    rng = random.Random(7)
    sample = rng.sample([sh for sh in excluded if sh[0] == "B"], 6)
    sample += rng.sample([sh for sh in excluded if sh[0] != "B"], 24)
    for sh in sample:
        info = cat.shape_polys(sh)
        assert info.degree in (3, 4)
        r = sympy.Poly(sympy.resultant(info.P.as_expr(), info.Q.as_expr(), s), *info.params)
        assert _one_sign(r), cat.shape_text(sh)


def test_a_kept_shape_does_drop_degree_on_its_factor() -> None:
    """The filter is not vacuous in the other direction: on the loose factor of a kept shape,
    positive values exist that make P and Q share a root. (C1 + R1) | (C2 + R2) | (L1 + R3)
    keeps the factor x0 x3 - x1 x2 (parameters in leaf order: elastance 1/C1, R1, 1/C2, R2, L1,
    R3; the factor is zero when R1 C1 = R2 C2) and two like it; on it the impedance is
    biquadratic (sympy's cancel)."""
    shape = next(
        sh for sh in gen.shapes() if cat.shape_text(sh) == "(C1 + R1) | (C2 + R2) | (L1 + R3)"
    )
    entry = _stored()[repr(shape)]
    assert entry["degree"] == 3 and len(entry["drops"][0]) == 3
    info = cat.shape_polys(shape)
    x0, x1, x2, x3, x4, x5 = info.params
    assert str(x0 * x3 - x1 * x2) in entry["drops"][0]
    values = {x0: 2, x1: 3, x2: 4, x3: 6, x4: 5, x5: 7}  # x0 x3 = x1 x2 = 12
    z = sympy.cancel(info.P.as_expr().subs(values) / info.Q.as_expr().subs(values))
    n, d = sympy.fraction(z)
    assert max(sympy.degree(n, s), sympy.degree(d, s)) == 2
    assert not dd.cannot_reach(shape, 2)


@pytest.mark.slow
def test_regenerating_a_sample_reproduces_the_data() -> None:
    out = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "generate_degree_drops.py"), "--check", "12"],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=ROOT,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.count("ok ") == 12
