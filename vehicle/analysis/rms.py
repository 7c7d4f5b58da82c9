"""Exact stationary RMS of the vehicle models on random roads (:func:`rms`).

The indices (body and pitch acceleration, suspension working space, dynamic tyre load) come
from the exact output covariance of :mod:`vehicle.analysis.variance` (``method="modal"``,
``"sylvester"`` or the independent ``"frequency"`` cross-check); optionally with the exact
stationary power of :mod:`vehicle.analysis.energy` from the same modal solution.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from netsynth.display import format_number, html_table, never_raises
from netsynth.errors import InvalidValueError

from ..models.car import (
    HALF_CAR_OUTPUTS,
    OUTPUT_UNITS,
    QUARTER_CAR_OUTPUTS,
    HalfCar,
    StateSpaceBatch,
    VehicleModel,
)
from ..models.params import check_speed
from ..models.road import Road
from .energy import power as exact_power
from .energy import power_cross, power_result
from .variance import (
    _check_model,
    _finite_designs,
    _moments_modal_threaded,
    _take_ss,
    _variance_frequency,
    _variance_modal_threaded,
    _variance_sylvester,
)

__all__ = ["RMSIndices", "QuarterRMSIndices", "RMS_METHODS", "rms"]

#: Names of the exact-RMS methods.
RMS_METHODS: tuple[str, ...] = ("modal", "sylvester", "frequency")


class _Indices:
    """Shared behaviour of the RMS result objects."""

    outputs: ClassVar[tuple[str, ...]] = ()
    model: ClassVar[str] = ""
    excitation: dict[str, Any]
    speed: float
    method: str
    error_estimate: dict[str, Any] | None
    power: Any

    def __getitem__(self, name: str) -> Any:
        if name not in self.outputs:
            raise KeyError(f"{name!r} is not an output of the {self.model} car: {self.outputs}")
        return getattr(self, name)

    def values(self) -> dict[str, Any]:
        """Output name -> RMS value (float, or array over designs), SI units."""
        return {name: getattr(self, name) for name in self.outputs}

    @property
    def convention(self) -> str | None:
        """The road PSD convention used (None for deterministic profiles)."""
        return self.excitation.get("convention")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary: every output, units, road or profile, convention, speed."""
        out: dict[str, Any] = {name: _jsonable(v) for name, v in self.values().items()}
        out.update(self._extra())
        out.update(
            {
                "model": self.model,
                "speed": self.speed,
                "road": dict(self.excitation),
                "convention": self.convention,
                "method": self.method,
                "units": {name: OUTPUT_UNITS[name] for name in self.outputs},
            }
        )
        if self.error_estimate is not None:
            out["error_estimate"] = {k: _jsonable(v) for k, v in self.error_estimate.items()}
        if self.power is not None:
            out["power"] = _jsonable_tree(self.power.to_dict())
        return out

    def _extra(self) -> dict[str, Any]:
        return {}

    @never_raises
    def _repr_html_(self) -> str:
        """A table of the outputs (min/median/max over a batch), and the power if computed."""
        road = self.excitation
        where = f"{self.model} car, {format_number(self.speed, 4)} m/s"
        if road.get("road_class") or road.get("gd_n0"):
            level = f"class {road['road_class']}" if road.get("road_class") else "road"
            where += f", {level}, {road.get('convention')} convention"
        rows = []
        batched = any(np.ndim(v) for v in self.values().values())
        for name, v in self.values().items():
            if batched:
                a = np.asarray(v, dtype=float)
                rows.append([name, np.min(a), np.median(a), np.max(a), OUTPUT_UNITS[name]])
            else:
                rows.append([name, v, OUTPUT_UNITS[name]])
        headers = (
            ["output", "min", "median", "max", "unit"] if batched else ["output", "RMS", "unit"]
        )
        out = html_table(headers, rows, f"Exact RMS ({self.method}): {where}")
        if self.power is not None:
            out += self.power._repr_html_() or ""
        return out


def _jsonable(v: Any) -> Any:
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    return v


def _jsonable_tree(v: Any) -> Any:
    if isinstance(v, dict):
        return {k: _jsonable_tree(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_jsonable_tree(x) for x in v]
    return _jsonable(v)


@dataclass(frozen=True, eq=False)
class RMSIndices(_Indices):
    """RMS values of the half car's six outputs (floats, or arrays over a batch of designs).

    Attributes
    ----------
    body_acc : RMS vertical body acceleration at the centre of mass, m/s^2.
    pitch_acc : RMS pitch angular acceleration, rad/s^2.
    sws_front, sws_rear : RMS suspension working space ``zs_i - zu_i``, m.
    dtl_front, dtl_rear : RMS dynamic tyre load ``kt_i (zu_i - zr_i)``, N.
    excitation : dict
        The road (``Road.to_dict()``: class, ``gd_n0``, ``n00``, convention) or the profile.
    speed : float
        Forward speed, m/s.
    method : str
        ``modal``, ``sylvester``, ``frequency`` or ``time-domain``.
    error_estimate : dict or None
        Relative error estimate per output (frequency method only).
    power : vehicle.PowerResult or None
        Mean absorbed and dissipated power, W (``rms(..., power=True)``).

    The properties :attr:`sws` and :attr:`dtl` are the means of front and rear, the single
    columns the paper's Table 5 prints.
    """

    body_acc: Any
    pitch_acc: Any
    sws_front: Any
    sws_rear: Any
    dtl_front: Any
    dtl_rear: Any
    excitation: dict[str, Any] = field(default_factory=dict)
    speed: float = math.nan
    method: str = ""
    error_estimate: dict[str, Any] | None = None
    power: Any = None

    outputs: ClassVar[tuple[str, ...]] = HALF_CAR_OUTPUTS
    model: ClassVar[str] = "half"

    @property
    def sws(self) -> Any:
        """Mean of front and rear RMS suspension working space, m (Table 5's column)."""
        return 0.5 * (self.sws_front + self.sws_rear)

    @property
    def dtl(self) -> Any:
        """Mean of front and rear RMS dynamic tyre load, N (Table 5's column)."""
        return 0.5 * (self.dtl_front + self.dtl_rear)

    def _extra(self) -> dict[str, Any]:
        return {"sws_mean": _jsonable(self.sws), "dtl_mean": _jsonable(self.dtl)}


@dataclass(frozen=True, eq=False)
class QuarterRMSIndices(_Indices):
    """RMS values of the quarter car's outputs: ``body_acc`` (m/s^2), ``sws`` (m), ``dtl`` (N).

    Other attributes as for :class:`RMSIndices`.
    """

    body_acc: Any
    sws: Any
    dtl: Any
    excitation: dict[str, Any] = field(default_factory=dict)
    speed: float = math.nan
    method: str = ""
    error_estimate: dict[str, Any] | None = None
    power: Any = None

    outputs: ClassVar[tuple[str, ...]] = QUARTER_CAR_OUTPUTS
    model: ClassVar[str] = "quarter"


def _indices(
    model: VehicleModel,
    values: Mapping[str, np.ndarray],
    excitation: dict[str, Any],
    speed: float,
    method: str,
    error_estimate: dict[str, Any] | None = None,
    power: Any = None,
) -> RMSIndices | QuarterRMSIndices:
    def shape(v: np.ndarray) -> Any:
        v = np.asarray(v, dtype=float)
        if not model.batched and v.size == 1:
            return float(v.reshape(-1)[0])
        return v

    vals = {k: shape(v) for k, v in values.items()}
    err = None if error_estimate is None else {k: shape(v) for k, v in error_estimate.items()}
    cls = RMSIndices if isinstance(model, HalfCar) else QuarterRMSIndices
    return cls(
        **vals, excitation=excitation, speed=speed, method=method, error_estimate=err, power=power
    )


# --- exact RMS ------------------------------------------------------------------------------


def rms(
    model: VehicleModel,
    road: Road | None = None,
    speed: float = 20.0,
    *,
    method: str = "modal",
    on_unstable: str = "raise",
    workers: int | None = None,
    panels: int = 64,
    power: bool = False,
    networks: Any = None,
) -> RMSIndices | QuarterRMSIndices:
    """Exact stationary RMS of every output on a random road.

    Parameters
    ----------
    model : HalfCar or QuarterCar
        One design or a batch (then every value is an array over the designs).
    road : Road, optional
        Default ``Road()``: ISO 8608 class C, ``n00 = 0.011`` cycles/m, ``iso8608`` convention.
    speed : float
        Forward speed, m/s (default 20).
    method : {"modal", "sylvester", "frequency"}
        See the module docstring; ``modal`` and ``sylvester`` are exact, ``frequency`` is a
        quadrature with an error estimate.
    on_unstable : {"raise", "inf", "nan"}
        What to do with designs whose model is not asymptotically stable (no static stiffness,
        a non-passive device): raise :class:`~netsynth.InvalidValueError`, or give them
        ``inf``/``nan`` (useful inside an optimiser).
    workers : int, optional
        Threads for large batches (default: the number of CPUs, at most 8).
    panels : int
        Gauss-Legendre panels of 16 nodes for ``method="frequency"``.
    power : bool
        Also the mean power each axle's device absorbs and each of its dampers and resistors
        dissipates (W; :mod:`vehicle.analysis.energy`), in the result's ``power``. With the modal
        method the totals come from the same modal solution as the RMS (cross-covariances of
        rows it already holds); elements need the device's network (kept when the model was
        built from one, or ``networks``).
    networks : Network or mapping axle -> Network, optional
        The device networks for per-element power (see :func:`vehicle.power`).

    Returns
    -------
    RMSIndices or QuarterRMSIndices

    Examples
    --------
    >>> from vehicle import Road, half_car, rms
    >>> r = rms(half_car(1000.0), Road.iso_class("C", convention="literature"), 20.0)
    >>> round(r.dtl_front)
    1318
    """
    if road is None:
        road = Road()
    if not isinstance(road, Road):
        raise InvalidValueError(f"road must be a vehicle.Road, got {type(road).__name__}")
    _check_model(model)
    u = check_speed(speed)
    if method not in RMS_METHODS:
        raise InvalidValueError(f"unknown RMS method {method!r}; expected one of {RMS_METHODS}")
    if on_unstable not in ("raise", "inf", "nan"):
        raise InvalidValueError(f"on_unstable must be 'raise', 'inf' or 'nan', got {on_unstable!r}")
    excitation = {"kind": "random", **road.to_dict()}
    if method == "frequency":
        var, err, unstable = _variance_frequency(model, road, u, panels)
        var = _apply_stability(var, unstable, on_unstable)
        values = {name: np.sqrt(var[:, k]) for k, name in enumerate(model.output_names)}
        errors = {name: err[:, k] for k, name in enumerate(model.output_names)}
        return _indices(model, values, excitation, u, method, errors)
    with np.errstate(over="ignore", invalid="ignore"):  # overflow is refused just below
        ss = model.shaping_state_space(road, u)
    finite = _finite_designs(ss)
    if not np.all(finite):
        bad = np.nonzero(~finite)[0]
        if on_unstable == "raise":
            raise InvalidValueError(
                f"the state-space model of design(s) {bad[:10].tolist()}"
                f"{' ...' if bad.size > 10 else ''} overflows floating point (a device or "
                "vehicle value too large or too small, such as a damper of 1e308 N s/m, at "
                f"{u:g} m/s): use values within a few decades of the paper's"
            )
        var = np.full((ss.n_designs, len(model.output_names)), math.nan)
        unstable = ~finite
        good = np.nonzero(finite)[0]
        if good.size:
            sub = _take_ss(ss, good)
            if method == "sylvester":
                var[good], unstable[good] = _variance_sylvester(sub)
            else:
                var[good], unstable[good] = _variance_modal_threaded(sub, workers)
    elif method == "sylvester":
        var, unstable = _variance_sylvester(ss)
    elif power:
        return _rms_and_power(model, ss, road, u, on_unstable, workers, networks, excitation)
    else:
        var, unstable = _variance_modal_threaded(ss, workers)
    var = _apply_stability(var, unstable, on_unstable)
    values = {name: np.sqrt(var[:, k]) for k, name in enumerate(model.output_names)}
    watts = None
    if power:
        watts = exact_power(model, road, u, networks=networks, workers=workers)
    return _indices(model, values, excitation, u, method, power=watts)


def _rms_and_power(
    model: VehicleModel,
    ss: StateSpaceBatch,
    road: Road,
    u: float,
    on_unstable: str,
    workers: int | None,
    networks: Any,
    excitation: dict[str, Any],
) -> RMSIndices | QuarterRMSIndices:
    """The modal RMS and, from the same modal solution, the absorbed power: the cross-covariances
    of :func:`vehicle.analysis.energy.power_cross` (no extra output rows for the two models;
    the RMS values are those of the plain call)."""

    rows, cross = power_cross(model, ss)
    n_out = ss.C.shape[1]
    both = ss
    if rows.shape[1]:
        C = np.concatenate([ss.C, rows], axis=1)
        both = StateSpaceBatch(
            ss.A, ss.B, C, np.zeros((ss.n_designs, C.shape[1], ss.B.shape[2])), ss.inputs,
            ss.delays, ss.outputs + tuple(f"power{k}" for k in range(rows.shape[1])),
            ss.filter_states, ss.filter_pole,
        )  # fmt: skip
    var_all, totals, unstable = _moments_modal_threaded(both, cross, workers)
    var = _apply_stability(var_all[:, :n_out], unstable, on_unstable)
    values = {name: np.sqrt(var[:, k]) for k, name in enumerate(model.output_names)}
    totals[unstable] = math.inf if on_unstable != "nan" else math.nan
    watts = power_result(model, ss, totals, road, u, networks, workers)
    return _indices(model, values, excitation, u, "modal", power=watts)


def _apply_stability(var: np.ndarray, unstable: np.ndarray, on_unstable: str) -> np.ndarray:
    if not np.any(unstable):
        return var
    if on_unstable == "raise":
        bad = np.nonzero(unstable)[0]
        raise InvalidValueError(
            f"the model is not asymptotically stable for design(s) {bad[:10].tolist()}"
            f"{' ...' if bad.size > 10 else ''}: check that each strut has static stiffness "
            "(a spring) and that the device is passive; use on_unstable='inf' to mark such "
            "designs instead"
        )
    var = var.copy()
    var[unstable] = math.inf if on_unstable == "inf" else math.nan
    return var
