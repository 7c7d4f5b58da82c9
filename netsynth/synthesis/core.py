"""The synthesis entry point: :func:`synthesize`, ``auto``, and the full method registry.

Every method is a function ``method(z: Immittance) -> Realisation`` that realises an electrical
*impedance* ``z`` (already cancelled, checked positive-real) with R, L, C elements, transformers
and graphs, or raises :class:`~netsynth.errors.NotRealisableError` when the target is outside
its class. :func:`synthesize` turns the user's target (mechanical or electrical, admittance or
impedance, with or without a motor) into that impedance, runs the method, maps the network back
to the requested domain (force-current analogy, topology kept) and verifies that the result
realises the target.

The top floor of :mod:`netsynth.synthesis`: it loads the methods by name from the registry
(:mod:`~netsynth.synthesis.registry`, :data:`METHODS`), and they import what they share from
the floors below (:mod:`~netsynth.synthesis._results`, :mod:`~netsynth.synthesis._checks`);
the names that lived here before are re-exported.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from ..errors import (
    BudgetExceededError,
    InvalidValueError,
    NotPositiveRealError,
    NotRealisableError,
    VerificationError,
)
from ..network import Network
from ..rational import Immittance, as_immittance
from . import _budget
from ._budget import DEFAULT_LIMITS, DEFAULT_TIME_BUDGET, TimeBudgetExceeded
from ._checks import _pr_report, _two_element_kind, checked_impedance, verify
from ._checks import _rel_error as _rel_error  # re-exported: callers took it from here
from ._results import (
    DeferredSearch,
    Realisation,
    SynthesisResult,
    Verification,
    element_records,
    motor_element_records,
    transformer_count,
)
from .auto_catalogue import bicubic_answer, catalogue_answer, with_note
from .registry import BASE_METHODS, MethodSpec, run_method

if TYPE_CHECKING:  # pragma: no cover
    from ..analogy import Motor

__all__ = [
    "DEFAULT_TIME_BUDGET",
    "DEFAULT_LIMITS",
    "TimeBudgetExceeded",
    "Realisation",
    "DeferredSearch",
    "Verification",
    "SynthesisResult",
    "MethodSpec",
    "METHODS",
    "method_names",
    "synthesize",
    "verify",
    "checked_impedance",
    "element_records",
    "motor_element_records",
    "transformer_count",
]

#: Registered methods by name (``auto`` is handled by :func:`synthesize` itself): the base
#: methods of :mod:`netsynth.synthesis.registry`, then ``partial-fraction``, which realises the
#: parts of a split with them.
METHODS: dict[str, MethodSpec] = {
    **BASE_METHODS,
    "partial-fraction": MethodSpec(
        "partial-fraction",
        "partial_fraction:partial_fraction",
        "series (parallel) connection of positive-real partial-fraction parts of Z (of Y), "
        "each realised by the best other method",
        search=True,
    ),
}


def method_names() -> tuple[str, ...]:
    """Valid values of ``method=``: ``auto`` and the registered methods."""
    return ("auto", *METHODS)


def _electrical_impedance(
    target: Immittance, domain: str, quantity: str, motor: Motor | None
) -> Immittance:
    """The electrical impedance a method must realise for the user's target."""
    if motor is not None:
        return motor.load_admittance(target).reciprocal()
    # force-current: mechanical F/v is electrical I/V, v/F is V/I (topology kept)
    return target.reciprocal() if quantity == "admittance" else target


def _to_domain(network: Network, domain: str) -> Network:
    if domain == "mechanical":
        from ..analogy import to_mechanical

        return to_mechanical(network)
    return network


def _resolve_motor(motor: Any, motor_constant: Any) -> Motor | None:
    from ..analogy import Motor

    if motor is not None and motor_constant is not None:
        raise InvalidValueError("give either motor= or motor_constant=, not both")
    if motor is not None:
        if not isinstance(motor, Motor):
            raise InvalidValueError(f"motor must be a netsynth.analogy.Motor, got {motor!r}")
        return motor
    if motor_constant is not None:
        return Motor.from_constant(motor_constant)
    return None


def _describe_key(key: tuple[int, int, int]) -> str:
    """``(transformers, elements, reactive)`` as words, for ``auto``'s record."""
    tr, n, r = key
    return f"{n} elements ({r} reactive" + (", with transformers)" if tr else ")")


def _run(spec: MethodSpec, z: Immittance, quick: bool = False) -> Realisation:
    """:func:`~netsynth.synthesis.registry.run_method`, by this module's name (the tests of
    ``auto``'s order replace it with stand-ins)."""
    return run_method(spec, z, quick)


def synthesize(
    target: Any,
    method: str = "auto",
    *,
    domain: str = "mechanical",
    quantity: str | None = None,
    motor: Motor | None = None,
    motor_constant: float | None = None,
    rtol: float = 1e-9,
    methods: Sequence[str] | None = None,
    progress: Callable[[str], None] | None = None,
    budget: float | None = None,
    limits: Mapping[str, int] | None = None,
) -> SynthesisResult:
    """Realise a positive-real immittance as a network, and verify it.

    Parameters
    ----------
    target : Immittance, Network, str, number, sympy expression or control.TransferFunction
        The immittance to realise (text is parsed with the whitelist parser; a sympy
        expression is rational in a symbol named ``s``; a transfer function's coefficients are
        floats).
    method : str
        ``"auto"`` or one of :func:`method_names`.
    domain : {"mechanical", "electrical"}
        Domain of the resulting network.
    quantity : {"admittance", "impedance"}, optional
        What ``target`` is. Defaults to admittance (F/v) in the mechanical domain and impedance
        (V/I) in the electrical domain. With a motor the target is always the mechanical
        admittance of the whole device.
    motor, motor_constant : Motor or float, optional
        Realise the load network on the electrical side of a motor; the result's ``network`` is
        the whole device and ``load`` the electrical network.
    rtol : float
        Verification tolerance for inexact (float) targets, on normalised coefficients.
    methods : sequence of str, optional
        For ``auto``: the methods to consider (default: all registered).
    progress : callable, optional
        For ``auto``: called with a line of text when a slow search (a method's deferred
        exhaustive search, up to about a minute) starts and when it ends, so that a caller can
        show what is running. The CLI writes these lines to stderr.
    budget : float, optional
        Time budget in seconds (default :data:`DEFAULT_TIME_BUDGET`, 120 s; ``math.inf`` for
        none). Every search loop checks it between its steps; a run can overrun it by its
        longest single step (one Groebner basis or one exact positive-real test: about a
        second for the targets measured, longer for a general target of high degree). When it
        runs out, ``auto`` returns the best verified network found so far, with
        ``budget_exhausted`` set and the interrupted methods in ``cut_short``; a single method
        returns what it had found (with no claim of minimality) or raises
        :class:`~netsynth.errors.BudgetExceededError` (a :class:`TimeBudgetExceeded`).
    limits : mapping of str to int, optional
        Size budgets of the methods whose cost explodes with the degree, by method name
        (defaults :data:`DEFAULT_LIMITS`): ``"bott-duffin"`` and ``"bott-duffin-simplified"``,
        the predicted element count (the worst case of the procedure for the target's degree;
        an LC, RC or RL target needs no cycle and is never refused); ``"brune"``, the McMillan
        degree of a target that needs Brune cycles; ``"partial-fraction"``, the number of set
        partitions of a split's terms. A method beyond its budget raises
        :class:`~netsynth.errors.BudgetExceededError` before doing the work; ``auto`` records it
        in ``rejected`` and goes on with the others.

    Returns
    -------
    SynthesisResult

    Raises
    ------
    NotPositiveRealError
        When the target is not positive-real (the report is attached as ``.report``).
    NotRealisableError
        When the chosen method does not apply to the target (or none applies, for ``auto``).
    BudgetExceededError
        When the chosen method (for ``auto``: every method that applies) would exceed its size
        budget, or the time budget ran out before any network was found.
    """
    if domain not in ("mechanical", "electrical"):
        raise InvalidValueError(f"domain must be 'mechanical' or 'electrical', got {domain!r}")
    if quantity is None:
        quantity = "admittance" if domain == "mechanical" else "impedance"
    if quantity not in ("admittance", "impedance"):
        raise InvalidValueError(f"quantity must be 'admittance' or 'impedance', got {quantity!r}")
    if method not in method_names():
        raise InvalidValueError(
            f"unknown synthesis method {method!r}; valid methods: {', '.join(method_names())}"
        )
    if not (isinstance(rtol, float | int) and rtol >= 0):
        raise InvalidValueError(f"rtol must be a non-negative number, got {rtol!r}")
    seconds = _budget.validate_budget(budget)
    sizes = _budget.validate_limits(limits)
    the_motor = _resolve_motor(motor, motor_constant)
    if the_motor is not None:
        if domain != "mechanical" or quantity != "admittance":
            raise InvalidValueError(
                "with a motor the target is the device's mechanical admittance: use "
                "domain='mechanical', quantity='admittance'"
            )
    y = as_immittance(target, what="target")
    if y.free_symbols:
        names = ", ".join(sorted(s.name for s in y.free_symbols))
        raise InvalidValueError(f"the target has free parameters ({names}); give numbers")
    if y.is_zero:
        raise InvalidValueError(
            f"the target {quantity} is identically zero (an open circuit for an admittance, a "
            "short for an impedance): there is nothing to realise"
        )
    with _budget.run(seconds, sizes) as state:
        z = _checked_target(y, domain, quantity, the_motor)
        if method == "auto":
            chosen, real, candidates, rejected, cut = _auto(z, methods, progress)
        else:
            chosen, real = method, _run(METHODS[method], z)
            candidates, rejected = (), ()
            cut = (method,) if real.cut_short is not None else ()
        load: Network | None = None
        if the_motor is not None:
            load = real.network
            network = the_motor.device(load)
        else:
            network = _to_domain(real.network, domain)
        check = verify(network, y, quantity, float(rtol))
        elapsed = state.elapsed()
    if not check.passed:
        raise VerificationError(  # a failed verification is a bug in a method: say so loudly
            f"method {chosen} produced {network}, which does not realise {y} "
            f"(relative mismatch {check.rel_error:.3g}); please report this"
        )
    steps = real.steps
    if the_motor is None and domain == "mechanical":
        steps += (
            "mechanical network by the force-current analogy (resistor R -> damper c = 1/R, "
            f"inductor L -> spring k = 1/L, capacitor C -> inerter b = C): {network}",
        )
    return SynthesisResult(
        target=y,
        network=network,
        method=chosen,
        domain=domain,
        quantity=quantity,
        verification=check,
        steps=steps,
        load=load,
        motor_constant=None if the_motor is None else the_motor.constant,
        motor=the_motor,
        candidates=candidates,
        rejected=rejected,
        budget=None if math.isinf(seconds) else seconds,
        elapsed=elapsed,
        budget_exhausted=bool(cut),
        cut_short=cut,
    )


def _checked_target(y: Immittance, domain: str, quantity: str, motor: Motor | None) -> Immittance:
    """The electrical impedance a method must realise for the target ``y``, checked
    positive-real: by a continued fraction when it is an LC, RC or RL function (a proof, in
    milliseconds), else by :func:`~netsynth.positive_real.check_positive_real`."""
    z = _electrical_impedance(y, domain, quantity, motor).cancel()
    if _two_element_kind(z) is not None:
        # a ladder of positive elements realises z, so z (and with it y: the reciprocal, or the
        # device of a motor and a passive load) is positive-real
        return z
    report = _pr_report(y.cancel())
    if not report.positive_real:
        reasons = "; ".join(r.message for r in report.reasons)
        raise NotPositiveRealError(f"the target {y} is not positive-real: {reasons}", report)
    if motor is not None:
        load_report = _pr_report(z)
        if not load_report.positive_real:
            reasons = "; ".join(r.message for r in load_report.reasons)
            raise NotPositiveRealError(
                f"the load the motor needs, Z = {z}, is not positive-real ({reasons}); the "
                "motor's own winding or inertia already exceeds the target",
                load_report,
            )
    return z


def _auto(
    z: Immittance, methods: Sequence[str] | None, progress: Callable[[str], None] | None
) -> tuple[
    str,
    Realisation,
    tuple[tuple[str, int, int, int], ...],
    tuple[tuple[str, str], ...],
    tuple[str, ...],
]:
    """``auto``: every method on ``z``, the best result (see :func:`synthesize`).

    First the catalogue of networks with at most five elements
    (:func:`netsynth.synthesis.auto_catalogue.catalogue_answer` for biquadratics,
    :func:`~netsynth.synthesis.auto_catalogue.bicubic_answer` for bicubics):
    where it holds a realisation of ``z`` that is the answer, and no method runs. Otherwise:
    order: the constructions (``search=False``), then the searches' quick variants, then the
    deferred slow searches that could still win (best possible result first). Returns the
    chosen method, its realisation, the candidates, the rejections and the methods the time
    budget cut short.
    """
    pool = list(methods) if methods is not None else list(METHODS)
    unknown = [m for m in pool if m not in METHODS]
    if unknown:
        raise InvalidValueError(f"unknown methods {unknown}; valid: {', '.join(METHODS)}")
    fast = catalogue_answer(z, pool)
    if fast is not None:
        return fast
    cubic, note = bicubic_answer(z, pool)  # an exact bicubic: every network of <= 5 elements
    if cubic is not None:
        return cubic
    found: list[tuple[tuple[int, int, int], str, Realisation]] = []
    failures: dict[str, str] = {}  # method -> why it gave no network (last word kept)
    deferred: list[tuple[str, tuple[int, int, int]]] = []
    cut: list[str] = []  # methods the time budget cut short, in the order it happened
    refused: list[str] = []  # methods beyond their size budget
    rank = {n: i for i, n in enumerate(pool)}
    state = _budget.current()

    def beaten(name: str, floor: tuple[int, int, int]) -> tuple[Any, str] | None:
        """A result in hand that ``name`` cannot beat: a better one, or an equal one from
        a method earlier in the registry (which wins the tie)."""
        for key, by, _ in found:
            if key < floor or (key == floor and rank[by] < rank[name]):
                return key, by
        return None

    def out_of_time(name: str, exc: TimeBudgetExceeded | None) -> None:
        if exc is not None:
            failures[name] = f"cut short by the time budget: {exc}"
        else:
            spent = state.elapsed() if state is not None else 0.0
            budget = state.budget if state is not None else math.inf
            failures[name] = (
                f"not run: the time budget of {budget:g} s had run out ({spent:.2f} s spent)"
                + (f" (after: {failures[name]})" if name in failures else "")
            )
        if name not in cut:
            cut.append(name)

    def attempt(name: str, quick: bool, floor: tuple[int, int, int] | None) -> None:
        if floor is not None and (hit := beaten(name, floor)) is not None:
            key, by = hit
            failures[name] = (
                f"skipped: at best {_describe_key(floor)}, and {by} already gave "
                f"{_describe_key(key)}"
                + (f" (after: {failures[name]})" if name in failures else "")
            )
            return
        if _budget.expired():
            out_of_time(name, None)
            return
        tell = progress if progress is not None and not quick else None  # slow searches
        started = time.perf_counter()
        if tell is not None:
            best = f" (at best {_describe_key(floor)})" if floor is not None else ""
            tell(f"{name}: running its full search{best}")
        try:
            real = _run(METHODS[name], z, quick=quick)
        except DeferredSearch as exc:
            deferred.append((name, exc.floor))
            failures[name] = str(exc)
            return
        except VerificationError:
            raise  # a bug in a method, not a reason it does not apply: never hidden
        except TimeBudgetExceeded as exc:
            out_of_time(name, exc)
            if tell is not None:
                tell(f"{name}: cut short by the time budget, {time.perf_counter() - started:.1f} s")
            return
        except BudgetExceededError as exc:  # a size budget: this method, not the run
            failures[name] = str(exc)
            refused.append(name)
            return
        except NotRealisableError as exc:
            failures[name] = str(exc)
            if tell is not None:
                tell(f"{name}: none found, {time.perf_counter() - started:.1f} s")
            return
        failures.pop(name, None)  # a deferred search that succeeded is no rejection
        if real.cut_short is not None and name not in cut:
            cut.append(name)
        net = real.network
        if tell is not None:
            tell(
                f"{name}: {net.element_count} elements ({net.reactive_count} reactive), "
                f"{time.perf_counter() - started:.1f} s"
                + (" (cut short by the time budget)" if real.cut_short is not None else "")
            )
        tr = transformer_count(net)
        found.append(((1 if tr else 0, net.element_count, net.reactive_count), name, real))

    # the constructions first (bounded), then the searches' quick variants, then the slow
    # searches that could still win (DeferredSearch), the best possible result first (ties:
    # registry order)
    order = [n for n in pool if not METHODS[n].search] + [n for n in pool if METHODS[n].search]
    for name in order:
        attempt(name, True, METHODS[name].floor)
    for name, floor in sorted(deferred, key=lambda d: (d[1], rank[d[0]])):
        attempt(name, False, floor)
    if not found:
        because = "; ".join(f"{n}: {why}" for n, why in failures.items())
        if cut:
            spent = state.elapsed() if state is not None else 0.0
            budget = state.budget if state is not None else math.inf
            raise TimeBudgetExceeded(
                budget,
                spent,
                f"auto, before any method realised the target (cut short: {', '.join(cut)}; "
                f"{because})",
            )
        if refused:
            others = [n for n in failures if n not in refused]
            raise BudgetExceededError(
                "no method realises the target within its size budget: "
                + "; ".join(failures[n] for n in refused)
                + (f" (the others do not apply: {', '.join(others)})" if others else "")
            )
        raise NotRealisableError("no method realises the target: " + because)
    found.sort(key=lambda item: (item[0], rank[item[1]]))  # ties: the registry's order
    _, chosen, real = found[0]
    real = with_note(real, note)  # a bicubic: what the catalogue decided, before the method
    candidates = tuple((n, k[1], k[2], transformer_count(r.network)) for k, n, r in found)
    rejected = tuple((n, failures[n]) for n in pool if n in failures)
    return chosen, real, candidates, rejected, tuple(cut)
