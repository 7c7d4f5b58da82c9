"""The catalogue of every R, L, C network with at most five elements, as data (issue 17).

Generated offline by ``scripts/generate_catalogue.py`` into ``data/catalogue.json``;
:func:`decide` evaluates it at run time (:mod:`netsynth.synthesis.catalogue._lookup`).

Beside it, ``scripts/generate_degree_drops.py`` writes ``data/degree_drops.json``: which
six-element shapes can never have a biquadratic impedance, so that the exhaustive six-element
searches skip them (:mod:`netsynth.synthesis.catalogue._degree_drops`).
"""

from ._lookup import Decision, Entry, Hit, applies, decide, decide_impedance, entries, network

__all__ = [
    "Decision",
    "Entry",
    "Hit",
    "applies",
    "decide",
    "decide_impedance",
    "entries",
    "network",
]
