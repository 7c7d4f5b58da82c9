"""Exact stationary power: what each axle's device absorbs and each damper or resistor dissipates.

On a stationary random road the mean power a strut's device absorbs is ``P = E[F v]``, ``F``
its force and ``v = d'`` the strut's deflection velocity; the mean power an element dissipates
is ``p_e = G_e E[v_e^2]`` (``G_e = c`` for a damper, ``1/R`` for a resistor, ``v_e`` its across
variable: velocity, or voltage behind the motor's transformer). Both come from the same exact
stationary covariance as the RMS indices (:mod:`vehicle.analysis.variance`, ``method="modal"``),
with no simulation and no quadrature:

* **Total.** With the strut's dynamic stiffness split as ``Kd(s) = b s^2 + c s + k0 + r(s)/D(s)``
  (:class:`vehicle.models.car.DynamicStiffness`), ``F = b d'' + c d' + k0 d + y_r`` and, in
  stationarity, ``E[d'' d'] = E[d d'] = 0`` (the derivative of a stationary variance is zero), so
  ``P = E[F v] = E[(c v + y_r) v]``: the spring and the inerter average to nothing, as they
  must. ``P`` is a cross-covariance, read directly as a bilinear form of the modal solution
  that gives the RMS (:func:`vehicle.analysis.variance._moments_modal`), with ``v = d'`` the
  derivative of the suspension-working-space row (``C_d A x``; the deflection holds no white
  noise). The force need not be a row of its own either: the body's equations of motion,
  ``M_b q_b'' = -T_b^T F`` (the struts are the only forces on the body coordinates), make the
  struts' whole forces ``F = -(T_b^T)^-1 M_b q_b''`` a combination of the acceleration rows
  the RMS already holds (heave and pitch for the half car, ``-ms zs''`` for the quarter car).
  So the power costs a few elementwise products over the modes and no extra output row. For
  a layout without that structure the rows ``c v + y_r`` and ``d`` are appended instead.
  Rounding: a covariance taken from variances each within a relative ``beta`` is within
  ``beta sqrt(var F var v)``; with the whole force that scale includes the spring's and the
  inerter's reactive shares, which cancel in ``P`` exactly (tested against scipy's Lyapunov
  and Sylvester solutions and against the route through ``c v + y_r``).
* **Elements.** Each element's across variable is ``T_e(s) v`` with ``T_e`` exact from the
  network (:func:`netsynth.branches.across_ratios`); a realisation of every ``T_e`` is appended
  to the vehicle's states, driven by ``v``, and its output variance read off the same modal
  solution. By Tellegen's theorem the elements' powers sum to the total (tested).

Results are in watts. The literature's road convention (twice the ISO PSD) doubles every power,
as it doubles every variance. A known check (tested): on white road velocity (``n00 = 0``,
``zr' = g w``) the power a quarter car absorbs is ``kt g^2 / 2`` whatever its suspension, since
all of it enters through the tyre as ``E[kt (zr - zu) zr']`` and the tyre deflection's
derivative holds the white noise with gain ``g`` (Itô: ``E[x w] = g/2``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from netsynth.display import html_table, never_raises
from netsynth.errors import InvalidValueError
from netsynth.network import Network

from ..models.car import StateSpaceBatch, VehicleModel
from ..models.params import check_speed
from ..models.road import Road
from .variance import _check_model, _Cross, _moments_modal_threaded, _variance_modal_threaded

__all__ = ["ElementPower", "AxlePower", "PowerResult", "power", "harvest_split"]


@dataclass(frozen=True)
class ElementPower:
    """Mean power dissipated in one damper or resistor.

    Attributes
    ----------
    name : str
        ``c1``, ``R2``...: numbered per kind, depth-first (as synthesis results name them).
    kind : str
        ``"damper"`` or ``"resistor"``.
    value : float
        N s/m or ohm.
    power : float or ndarray
        W (an array over designs for a batched model).
    """

    name: str
    kind: str
    value: float
    power: Any

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "kind": self.kind, "value": self.value, "power": self.power}


@dataclass(frozen=True)
class AxlePower:
    """Mean power one axle's device absorbs, and how its dampers and resistors share it.

    Attributes
    ----------
    total : float or ndarray
        ``E[F v]``, W: the device's force times its deflection velocity (the parallel spring
        of a device absorbs nothing on average).
    elements : tuple of ElementPower, or None
        Per dissipative element when the device's network is known (``None`` for a device
        given only as an admittance, or when an element's share has no stationary value).
    note : str or None
        Why ``elements`` is ``None`` although the network is known.
    """

    total: Any
    elements: tuple[ElementPower, ...] | None = None
    note: str | None = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"total": self.total}
        out["elements"] = None if self.elements is None else [e.to_dict() for e in self.elements]
        if self.note:
            out["note"] = self.note
        return out


@dataclass(frozen=True)
class PowerResult:
    """Mean absorbed and dissipated power of every axle (see :func:`power`).

    ``result["front"]`` (half car) or ``result.total`` and ``result.elements`` (quarter car)
    give one axle's :class:`AxlePower`; :meth:`to_dict` is the JSON form
    (``{"front": {"total", "elements"}, "rear": {...}}`` for a half car, ``{"total",
    "elements"}`` for a quarter car).
    """

    axles: dict[str, AxlePower]
    speed: float
    excitation: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, axle: str) -> AxlePower:
        if axle not in self.axles:
            raise KeyError(f"{axle!r} is not an axle here: {tuple(self.axles)}")
        return self.axles[axle]

    @property
    def total(self) -> Any:
        """Sum over the axles, W."""
        return sum(a.total for a in self.axles.values())

    @property
    def elements(self) -> tuple[ElementPower, ...] | None:
        """The single axle's elements (quarter car)."""
        if len(self.axles) != 1:
            raise AttributeError("a half car has elements per axle: result['front'].elements")
        return next(iter(self.axles.values())).elements

    def to_dict(self) -> dict[str, Any]:
        if list(self.axles) == [""]:
            return self.axles[""].to_dict()
        return {name: a.to_dict() for name, a in self.axles.items()}

    @never_raises
    def _repr_html_(self) -> str:
        rows = []
        for name, axle in self.axles.items():
            total = np.asarray(axle.total, dtype=float)
            rows.append([name or "axle", "device (absorbed)", "", float(np.median(total))])
            for e in axle.elements or ():
                rows.append(["", f"{e.name} {e.kind}", e.value, float(np.median(e.power))])
        return html_table(["axle", "part", "value", "mean power (W)"], rows,
                          "Exact stationary power")  # fmt: skip


def power(
    model: VehicleModel,
    road: Road | None = None,
    speed: float = 20.0,
    *,
    networks: Network | dict[str, Network] | None = None,
    workers: int | None = None,
) -> PowerResult:
    """Exact stationary mean power of each axle's device and of its dissipative elements.

    Parameters
    ----------
    model : HalfCar or QuarterCar
        One design or a batch (totals are arrays over designs).
    road : Road, optional
        Default ``Road()`` (ISO 8608 class C).
    speed : float
        Forward speed, m/s.
    networks : Network or mapping axle name -> Network, optional
        The device networks, for the per-element powers (a single network means the same one on
        every axle). Default: the networks the model's devices were built from, where known. A
        network must have the axle's device admittance.
    workers : int, optional
        Threads for large batches (as :func:`vehicle.rms`).

    Returns
    -------
    PowerResult
        W per axle (``total``) and per damper or resistor (``elements``).

    Raises
    ------
    InvalidValueError
        For a model that is not asymptotically stable, or a network whose admittance is not the
        axle's device.

    Examples
    --------
    >>> from netsynth import parse_network
    >>> from vehicle import Road, quarter_car
    >>> from vehicle import power
    >>> car = quarter_car(parse_network("damper(1500)"))
    >>> p = power(car, Road.iso_class("C"), 20.0)
    >>> round(p.total, 3) == round(p.elements[0].power, 3)
    True
    """

    _check_model(model)
    road = Road() if road is None else road
    if not isinstance(road, Road):
        raise InvalidValueError(f"road must be a Road, got {type(road).__name__}")
    u = check_speed(speed)
    _networks(model, networks)  # validated before the work
    ss = model.shaping_state_space(road, u)
    totals = _totals(model, ss, workers)
    return power_result(model, ss, totals, road, u, networks, workers)


# -- totals ------------------------------------------------------------------------------------


def harvest_split(result: PowerResult, motor: Any) -> dict[str, dict[str, float]]:
    """Each axle's absorbed power split into the winding's loss and the load's share, W.

    The motor's device puts its winding resistance in series before the load
    (:meth:`netsynth.analogy.Motor.device`), so the first resistor of an axle's elements is
    the winding's when the motor has one; every other resistor is the load's, and what the
    load's resistors take is the harvestable power (the rest of the absorbed power is the
    winding's and any damper's).

    Parameters
    ----------
    result : PowerResult
        With per-element powers (the device given as a network).
    motor : netsynth.analogy.Motor

    Returns
    -------
    dict
        axle -> ``{"absorbed", "winding", "harvestable"}`` (W).
    """
    out: dict[str, dict[str, float]] = {}
    for name, a in result.axles.items():
        axle, p = name or "axle", a.to_dict()
        if p["elements"] is None:
            raise InvalidValueError(
                f"the {axle} axle's power has no per-element shares (the device was not given "
                "as a network); the winding and the load cannot be told apart"
            )
        resistors = [float(e["power"]) for e in p["elements"] if e["kind"] == "resistor"]
        winding = resistors[0] if (motor.winding_resistance > 0 and resistors) else 0.0
        load = sum(resistors) - winding
        out[axle] = {"absorbed": float(p["total"]), "winding": winding, "harvestable": load}
    return out


def _device_slices(model: VehicleModel) -> list[tuple[int, int]]:
    """Where each axle's device states sit among ``(q, q', device states)``: the slices of
    :meth:`vehicle.models.car.VehicleModel._core`, from the devices' orders alone (without
    assembling ``A`` a second time)."""
    offset = 2 * model.layout().masses.size
    slices = []
    for k in model.stiffnesses:
        slices.append((offset, offset + k.order))
        offset += k.order
    return slices


def _velocity_rows(model: VehicleModel, size: int) -> np.ndarray:
    """Rows reading each strut's deflection velocity ``d_i' = T_i q'`` from the states."""
    lay = model.layout()
    nq = lay.masses.size
    rows = np.zeros((lay.kt.size, size))
    rows[:, nq : 2 * nq] = lay.T
    return rows


def power_cross(
    model: VehicleModel, ss: StateSpaceBatch, *, force_rows: bool = False
) -> tuple[np.ndarray, _Cross]:
    """What the modal solution needs for each axle's absorbed power ``E[F_i v_i]`` (W).

    Returns the output rows to append to ``ss.C`` (``(n, r, states)``, ``r = 0`` when the RMS
    rows suffice) and the :class:`~vehicle.analysis.variance._Cross` whose cross-covariances
    are the powers, one per axle, for the outputs ``ss.C`` followed by those rows. The force is
    ``-(T_b^T)^-1 M_b`` times the body's acceleration rows and the velocity the derivative of
    the suspension-working-space row (module docstring); ``force_rows=True``, or a layout
    without that structure, appends rows ``c v + y_r`` and ``d`` instead (the device's own
    force, a check of the first route). :func:`vehicle.rms` appends the rows to its own
    outputs, so the power costs no second eigen-decomposition.
    """
    weights = None if force_rows else _force_from_accelerations(model, ss)
    n, n_out = ss.n_designs, ss.C.shape[1]
    if weights is not None:
        sws = {idx: r for r, (_, kind, idx) in enumerate(model.layout().outputs) if kind == "sws"}
        right = np.array([sws[i] for i in range(weights.shape[0])])
        return np.zeros((n, 0, ss.n_states)), _Cross(weights, right)
    slices = _device_slices(model)
    size = ss.n_states
    vel = _velocity_rows(model, size)
    nax = vel.shape[0]
    rows = np.zeros((n, 2 * nax, size))
    lay = model.layout()
    nq = lay.masses.size
    for i, (k, (a, b)) in enumerate(zip(model.stiffnesses, slices, strict=True)):
        rows[:, i] = k.damping[:, None] * vel[i][None, :]
        if b > a:
            rows[:, i, a:b] += k.remainder[:, ::-1]
        rows[:, nax + i, :nq] = lay.T[i]
    weights = np.zeros((nax, n_out + 2 * nax))
    weights[np.arange(nax), n_out + np.arange(nax)] = 1.0
    return rows, _Cross(weights, n_out + nax + np.arange(nax))


def _force_from_accelerations(model: VehicleModel, ss: StateSpaceBatch) -> np.ndarray | None:
    """Weights ``(axles, outputs)`` of the struts' forces ``F = -(T_b^T)^-1 M_b q_b''`` over
    the output rows, or ``None`` when the layout does not give them (a body coordinate's
    acceleration not among the outputs, or not exactly as many coordinates free of the tyres
    as struts, with ``T_b`` invertible).

    In :meth:`vehicle.models.car.VehicleModel._core` every strut acts through ``T_i`` (its
    spring, damper, inerter and internal states alike) and every tyre through ``U_i``, with a
    diagonal mass matrix; so on the coordinates no tyre touches, ``m_k q_k'' = -sum_i T_ik F_i``
    exactly, and with as many such coordinates as struts this gives ``F``.
    """
    lay = model.layout()
    if tuple(ss.outputs) != tuple(name for name, _, _ in lay.outputs):
        return None
    acc = {idx: r for r, (_, kind, idx) in enumerate(lay.outputs) if kind == "acc"}
    sws = {idx for _, kind, idx in lay.outputs if kind == "sws"}
    nax = lay.T.shape[0]
    body = [k for k in range(lay.masses.size) if not np.any(lay.U[:, k])]
    if len(body) != nax or set(body) - set(acc) or set(range(nax)) - sws:
        return None
    Tb = lay.T[:, body]  # (axles, body coordinates)
    if np.linalg.matrix_rank(Tb) < nax:
        return None
    L = -np.linalg.solve(Tb.T, np.diag(lay.masses[body]))  # F = L q_b''
    weights = np.zeros((nax, len(lay.outputs)))
    for col, k in enumerate(body):
        weights[:, acc[k]] = L[:, col]
    return weights


def power_result(
    model: VehicleModel,
    ss: StateSpaceBatch,
    totals: np.ndarray,
    road: Road,
    speed: float,
    networks: Any = None,
    workers: int | None = None,
) -> PowerResult:
    """The :class:`PowerResult` of ``totals`` (W, designs x axles: the cross-covariances of
    :func:`power_cross`), with the elements of every axle whose network is known."""
    nets = _networks(model, networks)
    names = model.axle_names or ("",)
    axles: dict[str, AxlePower] = {}
    for i, (name, net) in enumerate(zip(names, nets, strict=True)):
        elements, note = None, None
        if net is not None:
            try:
                elements = _element_powers(model, ss, i, net, workers)
            except _NoStationaryShare as exc:
                note = str(exc)
        axles[name] = AxlePower(_shape(model, totals[:, i]), elements, note)
    return PowerResult(axles, speed, {"kind": "random", **road.to_dict()})


class _NoStationaryShare(InvalidValueError):
    """An element's across variable with a mode on the imaginary axis (a lossless loop)."""


def _totals(model: VehicleModel, ss: StateSpaceBatch, workers: int | None) -> np.ndarray:
    """Absorbed power per design and axle, W, by its own modal solution (of the rows it needs)."""
    extra, cross = power_cross(model, ss)
    C = np.concatenate([ss.C, extra], axis=1)
    used = np.unique(np.concatenate([np.nonzero(np.any(cross.weights, axis=0))[0], cross.right]))
    where = np.full(C.shape[1], -1)
    where[used] = np.arange(used.size)
    probe = StateSpaceBatch(
        ss.A, ss.B, C[:, used], np.zeros((ss.n_designs, used.size, ss.B.shape[2])), ss.inputs,
        ss.delays, tuple(f"y{k}" for k in used), ss.filter_states, ss.filter_pole,
    )  # fmt: skip
    _, totals, unstable = _moments_modal_threaded(
        probe, _Cross(cross.weights[:, used], where[cross.right]), workers
    )
    if np.any(unstable):
        bad = np.nonzero(unstable)[0][:10].tolist()
        raise InvalidValueError(
            f"the model is not asymptotically stable for design(s) {bad}: no stationary power"
        )
    return totals


def _variances(
    ss: StateSpaceBatch, rows: np.ndarray, workers: int | None
) -> tuple[np.ndarray, np.ndarray]:

    probe = StateSpaceBatch(
        ss.A,
        ss.B,
        rows,
        np.zeros((ss.n_designs, rows.shape[1], ss.B.shape[2])),
        ss.inputs,
        ss.delays,
        tuple(f"y{k}" for k in range(rows.shape[1])),
        ss.filter_states,
        ss.filter_pole,
    )
    return _variance_modal_threaded(probe, workers)


def _shape(model: VehicleModel, values: np.ndarray) -> Any:
    values = np.asarray(values, dtype=float)
    if not model.batched and values.size == 1:
        return float(values[0])
    return values


# -- elements ----------------------------------------------------------------------------------


def _networks(model: VehicleModel, given: Any) -> list[Network | None]:
    names = model.axle_names or ("",)
    if given is None:
        return [getattr(a.admittance, "network", None) for a in model.axles]
    if isinstance(given, Network):
        chosen: list[Network | None] = [given] * len(names)
    elif isinstance(given, dict):
        unknown = set(given) - set(names)
        if unknown:
            raise InvalidValueError(
                f"networks for unknown axles {sorted(unknown)}; expected some of {names}"
            )
        chosen = [given.get(name) for name in names]
    else:
        raise InvalidValueError(
            f"networks must be a Network or a mapping axle -> Network, got {type(given).__name__}"
        )
    for name, net, axle in zip(names, chosen, model.axles, strict=True):
        if net is None:
            continue
        if not isinstance(net, Network):
            raise InvalidValueError(f"network for axle {name!r} is {type(net).__name__}")
        _check_same_admittance(net, axle.admittance, name)
    return chosen


def _check_same_admittance(net: Network, batch: Any, axle: str) -> None:
    """The network must be the axle's device: equal admittances at a few frequencies."""
    if net.symbols:
        raise InvalidValueError(
            f"the network for axle {axle!r} has free parameters ({net}); give numeric values"
        )
    sv = 1j * np.array([0.7, 3.1, 17.0, 90.0])
    got = net.admittance_at(sv)
    want = batch(sv)
    if not np.allclose(want, got[None, :], rtol=1e-9, atol=0.0):
        raise InvalidValueError(
            f"the network {net} for axle {axle or 'the axle'} does not have the device's "
            f"admittance ({batch.label})"
        )


def _element_powers(
    model: VehicleModel, ss: StateSpaceBatch, axle: int, net: Network, workers: int | None
) -> tuple[ElementPower, ...]:
    """``p_e = G_e E[(T_e v)^2]`` for every damper and resistor of ``net`` on ``axle``."""
    from scipy.signal import tf2ss

    from netsynth.branches import DISSIPATIVE_KINDS, across_ratios

    ratios = [r for r in across_ratios(net) if r.element.kind in DISSIPATIVE_KINDS]
    if not ratios:
        return ()
    n = ss.n_designs
    nf = ss.filter_states
    core = ss.n_states - nf
    vel = _velocity_rows(model, ss.n_states)[axle]
    blocks = []
    for r in ratios:
        num = [float(c) for c in r.ratio.num_coeffs]
        den = [float(c) for c in r.ratio.den_coeffs]
        if len(num) > len(den):
            raise InvalidValueError(f"{r.name}'s across-variable ratio {r.ratio} is improper")
        if len(den) == 1:  # a constant ratio: no states (tf2ss would give one at s = 0)
            blocks.append(
                (
                    np.zeros((0, 0)),
                    np.zeros((0, 1)),
                    np.zeros((1, 0)),
                    np.array([[num[0] / den[0]]]),
                )
            )
        else:
            blocks.append(tf2ss(num, den))
    extra = sum(b[0].shape[0] for b in blocks)
    size = core + extra + nf
    A = np.zeros((n, size, size))
    A[:, :core, :core] = ss.A[:, :core, :core]
    A[:, :core, core + extra :] = ss.A[:, :core, core:]
    A[:, core + extra :, core + extra :] = ss.A[:, core:, core:]
    B = np.zeros((n, size, ss.B.shape[2]))
    B[:, :core] = ss.B[:, :core]
    B[:, core + extra :] = ss.B[:, core:]
    rows = np.zeros((n, len(ratios), size))
    offset = core
    for k, (At, Bt, Ct, Dt) in enumerate(blocks):
        m = At.shape[0]
        A[:, offset : offset + m, offset : offset + m] = At
        A[:, offset : offset + m, : vel.size] += Bt[:, :1] * vel[None, :]
        rows[:, k, offset : offset + m] = Ct[0]
        rows[:, k, : vel.size] += Dt[0, 0] * vel
        offset += m
    augmented = StateSpaceBatch(
        A,
        B,
        rows,
        np.zeros((n, len(ratios), B.shape[2])),
        ss.inputs,
        ss.delays,
        (),
        nf,
        ss.filter_pole,
    )
    var, unstable = _variances(augmented, rows, workers)
    if np.any(unstable):
        raise _NoStationaryShare(
            f"an element's across variable in {net} has a mode on the imaginary axis here "
            "(a lossless loop): its mean power has no stationary value by this route"
        )
    out = []
    for k, r in enumerate(ratios):
        g = float(r.conductance)
        out.append(
            ElementPower(
                r.name, r.element.kind, r.element.numeric_value(), _shape(model, g * var[:, k])
            )
        )
    return tuple(out)
