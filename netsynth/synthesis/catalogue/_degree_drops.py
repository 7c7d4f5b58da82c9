"""Which six-element shapes can have a lower degree than their structure gives (issue 17).

A six-element shape with three or four reactive elements has an impedance ``P/Q`` of degree
``d = 3`` or ``4``; it realises a biquadratic only if ``P`` and ``Q`` share a factor of degree
``d - 2`` at some positive element values. ``data/degree_drops.json``, generated offline by
``scripts/generate_degree_drops.py`` (whose docstring gives the proof), keeps for each such shape
the factors of its principal subresultant coefficients ``psc_j`` that can vanish at positive
values. ``deg gcd(P, Q) >= k`` needs ``psc_0 = ... = psc_{k-1} = 0`` (Basu, Pollack & Roy,
*Algorithms in Real Algebraic Geometry*, Proposition 4.24), so a ``psc_j`` with no such factor
proves that the degree never drops by more than ``j``. The exhaustive six-element searches
(:func:`netsynth.synthesis.series_parallel.shapes._six_element_scan` and
:func:`netsynth.synthesis.bridge.six_element_candidates`) skip the shapes this proves unable to
reach the target's degree, without fitting them.
"""

from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

__all__ = ["PROOF", "cannot_reach"]

_DATA = Path(__file__).with_name("data") / "degree_drops.json"

PROOF = (
    "their numerator and denominator share no root at any positive element values (a "
    "principal subresultant coefficient with coefficients of one sign; "
    "scripts/generate_degree_drops.py), so their degree never falls to the target's"
)


@functools.cache
def _table() -> dict[str, tuple[int, tuple[bool | None, ...]]]:
    """Shape (its ``repr``) -> (structural degree, per ``j``: whether ``psc_j`` can vanish at
    positive values; None where it vanishes identically). Loaded once."""
    raw = json.loads(_DATA.read_text())["shapes"]
    return {
        e["shape"]: (int(e["degree"]), tuple(None if d is None else bool(d) for d in e["drops"]))
        for e in raw
    }


def cannot_reach(shape: Any, degree: int) -> bool:
    """True when the data prove that no positive element values give ``shape``'s impedance a
    degree as low as ``degree``; False when they do not (the shape is not in the data, needs no
    drop, or may drop).

    Examples
    --------
    >>> from netsynth.synthesis import _sp_catalogue as cat
    >>> shape = ("P", ("R", ("S", ("C", "L", "R", ("P", ("C", "L"))))))
    >>> cat.shape_text(shape), cat.shape_orders(shape)
    ('R1 | (C1 + L1 + R2 + (C2 | L2))', (0, 0, 4))
    >>> cannot_reach(shape, 2), cannot_reach(shape, 4)
    (True, False)
    """
    entry = _table().get(repr(shape))
    if entry is None:
        return False
    structural, drops = entry
    needed = structural - degree
    return any(drop is False for drop in drops[: max(needed, 0)])
