"""``auto``'s first step: the answer from the catalogue of networks with at most five elements
(biquadratics: :func:`catalogue_answer`; bicubics: :func:`bicubic_answer`).

Below :mod:`netsynth.synthesis.core` (whose ``auto`` asks it first), above the registry
(:mod:`netsynth.synthesis.registry`, whose runner it calls) and the realisation type.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

from ..rational import Immittance
from ._budget import TimeBudgetExceeded
from ._checks import _pr_report
from ._results import Realisation
from .registry import BASE_METHODS, run_method

__all__ = ["catalogue_answer", "bicubic_answer", "with_note"]

_Answer = tuple[
    str,
    Realisation,
    tuple[tuple[str, int, int, int], ...],
    tuple[tuple[str, str], ...],
    tuple[str, ...],
]


def catalogue_answer(
    z: Immittance, pool: Sequence[str]
) -> (
    tuple[
        str,
        Realisation,
        tuple[tuple[str, int, int, int], ...],
        tuple[tuple[str, str], ...],
        tuple[str, ...],
    ]
    | None
):
    """``auto``'s answer from the catalogue of networks with at most five elements
    (:mod:`netsynth.synthesis.catalogue`), when it applies (an exact biquadratic with all six
    coefficients positive) and holds a realisation: the catalogue is complete for R, L, C
    networks of at most five elements (series-parallel and bridges), so its network has the
    fewest elements and then reactive elements of any transformerless network, and no other
    method can beat it in ``auto``'s ranking. Series-parallel wins ties with bridges, as in the
    registry's order. None otherwise (then every method runs, and their own use of the
    catalogue skips the eliminations of small networks)."""
    sp, br = "series-parallel" in pool, "bridge" in pool
    if not (sp or br) or z.degree != 2 or not z.is_exact:
        return None
    from .catalogue import decide_impedance, network

    try:
        decision = decide_impedance(  # recipes only: milliseconds, or no answer here
            z, regular=_pr_report(z).regular, series_parallel=sp, bridges=br, fallback=False
        )
    except TimeBudgetExceeded:
        return None  # the methods below return what the budget allows
    if decision is None or not decision.decided or decision.hit is None:
        return None
    hit = decision.hit
    name = "bridge" if hit.bridge else "series-parallel"
    if hit.bridge:
        net = network(hit)
        real = Realisation(net, (decision.summary, f"network: {net}"))
    else:  # the method itself: its closed forms where they are as small (same answer as before)
        real = run_method(BASE_METHODS[name], z, quick=True)
    why = (
        f"skipped: the catalogue's {hit.elements}-element network ({hit.reactive} reactive, "
        "no transformer) has the fewest elements of any R, L, C network"
    )
    rejected = tuple((n, why) for n in pool if n != name)
    return name, real, ((name, hit.elements, hit.reactive, 0),), rejected, ()


def bicubic_answer(z: Immittance, pool: Sequence[str]) -> tuple[_Answer | None, str | None]:
    """``auto``'s answer for an exact bicubic impedance from
    :func:`netsynth.synthesis.catalogue._bicubic.decide_bicubic`, which decides every R, L, C
    network of at most five elements (series-parallel ones when ``"series-parallel"`` is in
    ``pool``, five-element bridges when ``"bridge"`` is).

    Returns ``(answer, note)``. ``answer`` is ``auto``'s result when a network of at most five
    elements realises ``z`` and every network of a better rank (fewer elements, then fewer
    reactive elements) was proved not to: no other method can beat it in ``auto``'s ranking
    (no transformers, fewest elements, fewest reactive elements), so none runs. Otherwise
    ``answer`` is None and ``note`` says what was decided (for the steps of the result the other
    methods give: a proof that six or more elements are needed, or what was left undecided);
    both are None when ``z`` is not an exact bicubic or the pool has neither class.
    """
    sp, br = "series-parallel" in pool, "bridge" in pool
    if not (sp or br) or not z.is_exact or z.degree != 3:
        return None, None
    from .catalogue._bicubic import decide_bicubic

    try:
        decision = decide_bicubic(z, series_parallel=sp, bridges=br)
    except TimeBudgetExceeded:
        return None, None  # the methods below return what the budget allows
    if decision is None:
        return None, None
    hit = decision.candidate
    if hit is None or not decision.decided:
        return None, decision.summary
    name = "bridge" if hit.bridge else "series-parallel"
    net = decision.network()
    real = Realisation(net, (decision.summary, f"network: {net}"))
    why = (
        f"skipped: the bicubic catalogue's {hit.elements}-element network ({hit.reactive} "
        "reactive, no transformer) has the fewest elements of any R, L, C network"
    )
    rejected = tuple((n, why) for n in pool if n != name)
    return (name, real, ((name, hit.elements, hit.reactive, 0),), rejected, ()), None


def with_note(real: Realisation, note: str | None) -> Realisation:
    """``real`` with ``note`` (what :func:`bicubic_answer` decided) as its first step."""
    if note is None:
        return real
    return dataclasses.replace(real, steps=(note, *real.steps))
