"""The absorbed power as a cross-covariance of the modal solution (vehicle.analysis.variance
_moments_modal with a _Cross, and vehicle.analysis.energy.power_cross), against scipy's
Lyapunov and Sylvester solvers, the device's own force rows and the dynamic stiffness.

Tolerances: a covariance read from a covariance matrix whose variances are each within a
relative ``beta`` has an absolute error at most ``beta sqrt(var p var r)`` (apply the bound to
``var(p/sp + r/sr)`` and ``var(p/sp - r/sr)``, whose difference is ``4 cov/(sp sr)``), so the
relative tolerance of ``E[p r]`` is ``beta sqrt(var p var r) / |E[p r]|``, with ``beta`` the
modal plus the Sylvester rounding bound of ``tests/rounding.py``.
"""

from __future__ import annotations

import numpy as np
import pytest
from rounding import modal_rounding_bound, sylvester_rounding_bound
from scipy.linalg import expm, solve_continuous_lyapunov, solve_sylvester

import vehicle.analysis.variance as variance
from netsynth import InvalidValueError, parse_network
from vehicle import AdmittanceBatch, Road, half_car, quarter_car, rms
from vehicle.analysis.energy import power, power_cross
from vehicle.analysis.variance import _Cross, _moments_modal
from vehicle.models.car import StateSpaceBatch

ROADS = {
    "filtered": Road.iso_class("C", convention="literature"),
    "white velocity": Road.iso_class("C", n00=0.0),
}
DEVICES = [
    "damper(1500)",
    "inerter(80) + (spring(8000) | damper(1500))",
    "(damper(700) | inerter(30)) + (spring(12000) | damper(2500))",
    "transformer(91.38, C(0.014) + (R(14.5) | L(1.5)))",
]


def _state_covariance(ss: StateSpaceBatch, i: int = 0) -> np.ndarray:
    """``P = sum_j P_jj + sum_{j<l} (E X_jl + (E X_jl)^T)`` by scipy (shared/theory/VEHICLE.md),
    written out here independently of the library's own Sylvester route."""
    A, B = ss.A[i], ss.B[i]
    P = sum(solve_continuous_lyapunov(A, -B[:, [j]] @ B[:, [j]].T) for j in range(B.shape[1]))
    for j in range(B.shape[1]):
        for l in range(j + 1, B.shape[1]):
            tau = float(ss.delays[l] - ss.delays[j])
            assert tau >= 0.0
            X = solve_sylvester(A, A.T, -B[:, [j]] @ B[:, [l]].T)
            EX = expm(A * tau) @ X
            P = P + EX + EX.T
    return P


def _cars():
    yield "quarter", quarter_car(parse_network(DEVICES[1]))
    yield "half", half_car(front=parse_network(DEVICES[1]), rear=parse_network(DEVICES[3]))


@pytest.mark.parametrize("road", list(ROADS), ids=list(ROADS))
@pytest.mark.parametrize(("kind", "car"), list(_cars()), ids=["quarter", "half"])
def test_cross_covariances_match_lyapunov(kind: str, car, road: str) -> None:
    """Random combinations of the outputs against the derivative of every output row: the
    bilinear modal form equals ``(w C) P (C_q A)^T`` with ``P`` from scipy, for outputs that
    hold no white noise in their derivative and for those that do (the tyre load, where
    ``C_q B != 0`` enters exactly)."""
    ss = car.shaping_state_space(ROADS[road], 20.0)
    n_out = ss.C.shape[1]
    rng = np.random.default_rng(19)
    weights = rng.normal(size=(2 * n_out, n_out))
    right = np.tile(np.arange(n_out), 2)
    var, cov, unstable = _moments_modal(ss, _Cross(weights, right))
    assert not unstable.any()
    P = _state_covariance(ss)
    A, C = ss.A[0], ss.C[0]
    left, deriv = weights @ C, C[right] @ A
    want = np.einsum("ij,jk,ik->i", left, P, deriv)
    scale = np.sqrt(
        np.einsum("ij,jk,ik->i", left, P, left) * np.einsum("ij,jk,ik->i", deriv, P, deriv)
    )
    beta = modal_rounding_bound(A) + sylvester_rounding_bound(A)
    np.testing.assert_array_less(np.abs(cov[0] - want), beta * scale)
    np.testing.assert_allclose(var[0], np.einsum("ij,jk,ik->i", C, P, C), rtol=beta)
    # the check has teeth: the covariances are far from zero on this scale
    assert np.all(np.abs(want) > 1e3 * beta * scale)


@pytest.mark.parametrize("road", list(ROADS), ids=list(ROADS))
@pytest.mark.parametrize("device", DEVICES)
def test_power_from_accelerations_equals_the_device_force_route(device: str, road: str) -> None:
    """The force from the body's accelerations (the strut's whole force: spring and inerter
    included) and the device's own force rows ``c v + y_r`` give the same mean power, each
    against the Lyapunov value of its own factors."""
    net = parse_network(device)
    for car in (quarter_car(net), half_car(front=net, rear=parse_network("damper(1100)"))):
        ss = car.shaping_state_space(ROADS[road], 20.0)
        P = _state_covariance(ss)
        A = ss.A[0]
        beta = modal_rounding_bound(A) + sylvester_rounding_bound(A)
        got = {}
        for force_rows in (False, True):
            rows, cross = power_cross(car, ss, force_rows=force_rows)
            assert rows.shape[1] == (2 * len(car.axles) if force_rows else 0)
            C = np.concatenate([ss.C, rows], axis=1)
            probe = StateSpaceBatch(
                ss.A, ss.B, C, np.zeros(C.shape[:2] + (ss.B.shape[2],)), ss.inputs, ss.delays,
                tuple(f"y{k}" for k in range(C.shape[1])), ss.filter_states, ss.filter_pole,
            )  # fmt: skip
            _, cov, _ = _moments_modal(probe, cross)
            left, deriv = cross.weights @ C[0], C[0][cross.right] @ A
            want = np.einsum("ij,jk,ik->i", left, P, deriv)
            scale = np.sqrt(
                np.einsum("ij,jk,ik->i", left, P, left) * np.einsum("ij,jk,ik->i", deriv, P, deriv)
            )
            np.testing.assert_array_less(np.abs(cov[0] - want), beta * scale)
            got[force_rows] = (cov[0], beta * scale)
        # the two routes agree within the sum of their own error bounds
        np.testing.assert_array_less(
            np.abs(got[False][0] - got[True][0]), got[False][1] + got[True][1]
        )
        assert np.all(got[False][0] > 0)


@pytest.mark.parametrize("device", DEVICES)
def test_force_weights_give_the_struts_force(device: str) -> None:
    """The combination of acceleration rows that :func:`power_cross` takes for each axle's
    force has the transfer function ``Kd(s) = k + s Y(s)`` times the deflection's: the
    strut's dynamic stiffness (spring, inerter, damper and internal states alike)."""
    net = parse_network(device)
    car = half_car(front=net, rear=parse_network("damper(900) + spring(40000)"))
    ss = car.shaping_state_space(ROADS["filtered"], 20.0)
    _, cross = power_cross(car, ss)
    A, B, C = ss.A[0], ss.B[0], ss.C[0]
    for s in (0.9j, 7.3j, 2.0 + 40.0j):
        H = C @ np.linalg.solve(s * np.eye(A.shape[0]) - A, B)  # (outputs, inputs)
        for i, axle in enumerate(car.axles):
            stiffness = axle.spring + s * complex(axle.admittance(np.array([s]))[0, 0])
            np.testing.assert_allclose(
                cross.weights[i] @ H, stiffness * H[cross.right[i]], rtol=1e-10
            )


def _bound(ss: StateSpaceBatch, cross: _Cross, i: int) -> np.ndarray:
    """``beta sqrt(var p var r)`` of each cross-covariance of design ``i`` (module docstring)."""
    P = _state_covariance(ss, i)
    A, C = ss.A[i], ss.C[i]
    left, deriv = cross.weights @ C, C[cross.right] @ A
    scale = np.sqrt(
        np.einsum("ij,jk,ik->i", left, P, left) * np.einsum("ij,jk,ik->i", deriv, P, deriv)
    )
    return (modal_rounding_bound(A) + sylvester_rounding_bound(A)) * scale


def test_rms_values_are_untouched_by_the_power() -> None:
    """With the power the RMS call runs on the same output rows: the same values bit for bit
    (batched, threaded in two chunks), and the same totals as power() on its own rows."""
    rng = np.random.default_rng(3)
    n = 1100  # two chunks of more than 512 designs with workers=2
    c = rng.uniform(500.0, 4000.0, n)
    b = rng.uniform(10.0, 300.0, n)
    num = np.column_stack([b * c, np.zeros_like(c)])  # Y = b c s / (b s + c): inerter + damper
    den = np.column_stack([b, c])
    road = ROADS["filtered"]
    for car in (half_car(AdmittanceBatch(num, den)), quarter_car(AdmittanceBatch(num, den))):
        plain = rms(car, road, 20.0, workers=2)
        both = rms(car, road, 20.0, power=True, workers=2)
        for name in car.output_names:
            np.testing.assert_array_equal(both[name], plain[name])
        alone = power(car, road, 20.0, workers=1)
        ss = car.shaping_state_space(road, 20.0)
        rows, cross = power_cross(car, ss)
        assert rows.shape[1] == 0
        bound = np.array([_bound(ss, cross, i) for i in range(0, n, 50)])
        for k, axle in enumerate(car.axle_names or ("",)):
            got = both.power[axle].total if axle else both.power.total
            want = alone[axle].total if axle else alone.total
            # each is within the bound of the exact value, so within twice it of each other
            np.testing.assert_array_less(np.abs(got - want)[::50], 2 * bound[:, k])
            assert np.all(got > 0)


def test_suspect_designs_are_redone_with_their_cross_covariances(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Every design suspect: the variances and the powers both come from the Sylvester route,
    and equal those of the modal route within both bounds."""
    car = half_car(front=parse_network(DEVICES[1]), rear=parse_network(DEVICES[3])).design(0)
    road = ROADS["filtered"]
    modal = rms(car, road, 20.0, power=True)
    calls: list[int] = []
    original = variance._moments_sylvester

    def spy(ss, cross):
        if cross is not None:  # (the elements' variances are redone too, without cross terms)
            calls.append(ss.n_designs)
        return original(ss, cross)

    monkeypatch.setattr(variance, "_CANCELLATION_LIMIT", 0.0)
    monkeypatch.setattr(variance, "_moments_sylvester", spy)
    redone = rms(car, road, 20.0, power=True)
    assert calls == [1]
    ss = car.shaping_state_space(road, 20.0)
    A = ss.A[0]
    beta = modal_rounding_bound(A) + sylvester_rounding_bound(A)
    for name in car.output_names:
        assert redone[name] == pytest.approx(modal[name], rel=beta)
    bound = _bound(ss, power_cross(car, ss)[1], 0)
    for k, axle in enumerate(("front", "rear")):
        assert abs(redone.power[axle].total - modal.power[axle].total) < 2 * bound[k]


def test_unstable_designs_get_infinite_power() -> None:
    """A design with a negative damper has no stationary power: ``inf`` with
    ``on_unstable="inf"``, and the stable design of the batch keeps its own."""
    car = quarter_car(AdmittanceBatch(np.array([[1500.0], [-1500.0]]), np.array([[1.0], [1.0]])))
    r = rms(car, ROADS["filtered"], 20.0, power=True, on_unstable="inf")
    alone = power(car.design(0), ROADS["filtered"], 20.0)
    assert np.isinf(r.power.total[1]) and np.isinf(r.body_acc[1])
    assert r.power.total[0] == alone.total
    with pytest.raises(InvalidValueError, match="not asymptotically stable"):
        power(car, ROADS["filtered"], 20.0)
