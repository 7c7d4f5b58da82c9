"""The catalogue of every R, L, C network with at most five elements, as data (issue 17).

Generated offline by ``scripts/generate_catalogue.py`` into ``data/catalogue.json``;
:func:`decide` evaluates it at run time (:mod:`netsynth.synthesis.catalogue._lookup`).

Beside it, ``scripts/generate_degree_drops.py`` writes ``data/degree_drops.json``: which
six-element shapes can never have a biquadratic impedance, so that the exhaustive six-element
searches skip them (:mod:`netsynth.synthesis.catalogue._degree_drops`).

Exact bicubics are decided at run time over every network of at most five elements
(:func:`decide_bicubic`, :mod:`netsynth.synthesis.catalogue._bicubic`).
"""

from ._bicubic import BicubicDecision, decide_bicubic
from ._lookup import Decision, Entry, Hit, applies, decide, decide_impedance, entries, network

__all__ = [
    "BicubicDecision",
    "Decision",
    "Entry",
    "Hit",
    "applies",
    "decide",
    "decide_bicubic",
    "decide_impedance",
    "entries",
    "network",
]
