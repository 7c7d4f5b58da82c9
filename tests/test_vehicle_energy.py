"""Exact stationary power (vehicle.energy.power) against a closed form, Tellegen's theorem, an
independent frequency-domain integral and a seeded time-domain simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from rounding import modal_rounding_bound
from scipy.integrate import quad
from scipy.signal import lsim

from netsynth import InvalidValueError, parse_network
from netsynth.analogy import Motor
from netsynth.branches import across_ratios
from vehicle import Road, half_car, quarter_car, simulate
from vehicle.energy import power

DEVICES = [
    "damper(1500)",
    "inerter(80) + (spring(8000) | damper(1500))",
    "damper(900) + spring(30000)",
    "(damper(700) | inerter(30)) + (spring(12000) | damper(2500))",
    "transformer(91.38, C(0.014) + (R(14.5) | L(1.5)))",
]

# The power is a covariance E[y v] of the modal solution, whose rounding is the modal bound times
# sqrt(var y var v) (vehicle/analysis/variance.py): relative to |E[y v]| that is the bound over
# |corr(y, v)|. The devices here have |corr| > 1e-2, so 1e3 x the modal bound covers it with a
# margin.
CORRELATION = 1e3


def _tol(car, road: Road, speed: float) -> float:
    return CORRELATION * modal_rounding_bound(car.shaping_state_space(road, speed).A[0])


@pytest.mark.parametrize("device", DEVICES)
def test_white_road_velocity_power_does_not_depend_on_the_suspension(device: str) -> None:
    """On white road velocity (n00 = 0, zr' = g w) all power enters through the tyre:
    P = E[kt (zr - zu) zr'] = kt g^2 / 2 (Ito: E[x w] = g/2 for x' = ... + g w), whatever the
    suspension (a classical result, e.g. Karnopp, Vehicle System Dynamics 1989)."""
    car = quarter_car(parse_network(device))
    road = Road.iso_class("C", n00=0.0)
    p = power(car, road, 20.0)
    closed_form = car.params.kt * road.gain(20.0) ** 2 / 2
    assert p.total == pytest.approx(closed_form, rel=_tol(car, road, 20.0))


@pytest.mark.parametrize("device", DEVICES)
def test_elements_sum_to_the_total_and_match_the_frequency_integral(device: str) -> None:
    """Tellegen: Re Y(jw) |v|^2 = sum_e G_e |v_e|^2, so the elements' mean powers add up to the
    device's. The frequency integral (1/pi) int Re Y(jw) |jw H_d(jw)|^2 S(w) dw uses only the
    device admittance and the model's own transfer functions (not the covariance route)."""
    net = parse_network(device)
    car = quarter_car(net)
    road = Road.iso_class("C", n00=0.011)
    p = power(car, road, 20.0)
    tol = _tol(car, road, 20.0)
    assert p.elements is not None and len(p.elements) >= 1
    assert sum(e.power for e in p.elements) == pytest.approx(p.total, rel=tol)
    assert all(e.power > 0 for e in p.elements)

    g, alpha = road.gain(20.0), road.pole(20.0)

    def integrand(w: float) -> float:
        s = np.array([1j * w])
        v = 1j * w * car.axle_responses(s)["sws"][0, 0, 0]
        return float(net.admittance_at(s)[0].real * abs(v) ** 2 * g**2 / (w**2 + alpha**2))

    value, err = quad(integrand, 0.0, np.inf, limit=500, epsabs=0.0, epsrel=1e-11)
    assert p.total == pytest.approx(value / math.pi, rel=tol + err / value)


def test_half_car_each_axle_against_its_frequency_integral() -> None:
    """Both axles, with the wheelbase delay: H_d is the sum over the two road inputs of the
    axle's deflection response times exp(-j w d_j)."""
    front = parse_network("inerter(80) + (spring(8000) | damper(1500))")
    rear = parse_network("damper(1000)")
    car = half_car(front=front, rear=rear)
    road = Road.iso_class("C", convention="literature")
    p = power(car, road, 20.0)
    delays = car.delays(20.0)
    g, alpha = road.gain(20.0), road.pole(20.0)
    tol = _tol(car, road, 20.0)
    for axle, net, key in (("front", front, "sws_front"), ("rear", rear, "sws_rear")):

        def integrand(w: np.ndarray, net=net, key=key) -> np.ndarray:
            s = 1j * w
            h = car.axle_responses(s)[key][0]  # (inputs, n_w)
            v = s * np.sum(h * np.exp(-1j * np.outer(delays, w)), axis=0)
            return net.admittance_at(s).real * np.abs(v) ** 2 * g**2 / (w**2 + alpha**2)

        def composite(order: int) -> float:
            # panels of 2.5 rad/s (the delay's period is 2 pi / 0.14 s = 45 rad/s) to W
            nodes, weights = np.polynomial.legendre.leggauss(order)
            edges = np.linspace(0.0, 2e4, 8001)
            mid, half = 0.5 * (edges[1:] + edges[:-1]), 0.5 * np.diff(edges)
            w = (mid[:, None] + half[:, None] * nodes[None, :]).ravel()
            return float(np.sum(integrand(w) * (half[:, None] * weights[None, :]).ravel()))

        fine, coarse = composite(12), composite(6)
        # beyond W the wheel isolates the road: |v|^2 ~ w^-4, so the tail is f(W) W / 3; it is
        # added and also counted whole as its own uncertainty
        tail = float(integrand(np.array([2e4]))[0]) * 2e4 / 3
        value = (fine + tail) / math.pi
        err = (abs(fine - coarse) + tail) / math.pi
        assert p[axle].total == pytest.approx(value, rel=tol + err / value)
        assert sum(e.power for e in p[axle].elements) == pytest.approx(p[axle].total, rel=tol)


def test_motor_with_winding_resistance_splits_power_between_winding_and_load() -> None:
    """Behind a real motor the winding resistance and the load resistor share the electrical
    power, both named on the electrical side; the shares follow from the series connection
    (the same current): p_winding / p_load = Ra / R_load when the load is a bare resistor."""
    motor = Motor(lead=0.01, kt=0.2, ke=0.2, winding_resistance=2.0)
    device = motor.device(parse_network("R(6)"))
    car = quarter_car(device)
    road = Road.iso_class("C")
    p = power(car, road, 20.0)
    resistors = [e for e in p.elements if e.kind == "resistor"]
    assert len(resistors) == 2
    winding, load = sorted(resistors, key=lambda e: e.value)
    assert winding.value == 2.0 and load.value == 6.0
    assert winding.power / load.power == pytest.approx(2.0 / 6.0, rel=_tol(car, road, 20.0))
    assert sum(e.power for e in p.elements) == pytest.approx(p.total, rel=_tol(car, road, 20.0))


def test_against_a_seeded_time_simulation() -> None:
    """The time-domain mean of F v over a long seeded road agrees with the exact value within
    five standard errors (batch means over 20 batches of 30 s; the batches are far longer than
    the slowest mode's ~1 s correlation time, so they are nearly independent)."""
    net = parse_network("inerter(80) + (spring(8000) | damper(1500))")
    car = quarter_car(net)
    road = Road.iso_class("C")
    exact = power(car, road, 20.0).total
    run = simulate(car, road, 20.0, duration=600.0, seed=7, dt=2e-3)
    d = run.outputs["sws"]
    v = np.gradient(d, run.dt)
    y = net.admittance()
    num = [float(c) for c in y.num_coeffs]
    den = [float(c) for c in y.den_coeffs]
    _, force, _ = lsim((num, den), v, run.t)
    product = (force * v)[int(5.0 / run.dt) :]  # drop the first 5 s (start-up)
    batches = np.array_split(product, 20)
    means = np.array([b.mean() for b in batches])
    se = means.std(ddof=1) / math.sqrt(means.size)
    assert abs(means.mean() - exact) < 5 * se
    assert se < 0.05 * exact  # the check has teeth: a 25 % error would fail


def test_across_ratios_satisfy_tellegen_on_graphs_and_transformers() -> None:
    """Re Y(jw) = sum_e G_e |T_e(jw)|^2 on a bridge, a Brune network with its coupled
    transformer and a tree behind a motor (exact ratios, evaluated in floats: rounding ~1e-15)."""
    from netsynth.synthesis import synthesize

    nets = [
        synthesize("(s^2+s+1)/(s^2+s+4)", method="brune", domain="electrical").network,
        synthesize("(s^2+s+1)/(s^2+s+4)", method="bott-duffin", domain="electrical").network,
        parse_network("transformer(3, R(2) + (L(1) | R(5))) | inerter(1)"),
    ]
    w = np.array([0.3, 1.7, 11.0])
    for net in nets:
        ratios = across_ratios(net)
        total = np.zeros(w.size)
        for r in ratios:
            if r.conductance is None:
                continue
            t = np.array([complex(r.ratio(1j * x)) for x in w])
            total += float(r.conductance) * np.abs(t) ** 2
        assert total == pytest.approx(net.admittance_at(1j * w).real, rel=1e-12)


def test_bad_input() -> None:
    car = quarter_car(parse_network("damper(1500)"))
    with pytest.raises(InvalidValueError, match="speed"):
        power(car, Road(), float("nan"))
    with pytest.raises(InvalidValueError, match="does not have the device's admittance"):
        power(car, Road(), 20.0, networks=parse_network("damper(1000)"))
    with pytest.raises(InvalidValueError, match="unknown axles"):
        power(car, Road(), 20.0, networks={"front": parse_network("damper(1500)")})
    with pytest.raises(InvalidValueError, match="road must be a Road"):
        power(car, "C", 20.0)  # type: ignore[arg-type]


def test_doctests() -> None:
    import doctest

    import netsynth.branches
    import vehicle.energy

    for module in (netsynth.branches, vehicle.energy):
        assert doctest.testmod(module).failed == 0


def test_rms_with_power_shares_the_modal_solution() -> None:
    """rms(..., power=True) reads the power from rows the RMS call already holds: the same
    numbers as power() alone (a separate eigen-decomposition of the same matrix: equal to
    rounding) and the same RMS as without power (the cross terms do not touch the variances)."""
    from vehicle import rms

    front = parse_network("inerter(80) + (spring(8000) | damper(1500))")
    car = half_car(front=front, rear=parse_network("damper(1000)"))
    road = Road.iso_class("C", convention="literature")
    both = rms(car, road, 20.0, power=True)
    alone = power(car, road, 20.0)
    plain = rms(car, road, 20.0)
    tol = _tol(car, road, 20.0)
    for axle in ("front", "rear"):
        assert both.power[axle].total == pytest.approx(alone[axle].total, rel=tol)
    for name in car.output_names:
        assert both[name] == pytest.approx(plain[name], rel=modal_rounding_bound(
            car.shaping_state_space(road, 20.0).A[0]))  # fmt: skip
    d = both.to_dict()["power"]
    assert set(d) == {"front", "rear"} and set(d["front"]) >= {"total", "elements"}
    assert d["front"]["elements"][0] == {
        "name": "c1", "kind": "damper", "value": 1500.0, "power": pytest.approx(
            alone["front"].elements[0].power, rel=tol)
    }  # fmt: skip


def test_cli_rms_reports_power() -> None:
    import json

    from typer.testing import CliRunner

    from cli.main import app

    runner = CliRunner()
    res = runner.invoke(app, ["vehicle", "rms", "--model", "quarter", "--device", "1200", "--json"])
    assert res.exit_code == 0, res.output
    data = json.loads(res.stdout)
    car = quarter_car(1200.0)
    exact = power(car, Road(), 20.0)
    assert data["power"]["total"] == pytest.approx(exact.total, rel=_tol(car, Road(), 20.0))
    assert data["power"]["elements"][0]["name"] == "c1"
    res = runner.invoke(
        app, ["vehicle", "rms", "--device", "inerter(80) + (spring(8000) | damper(1500))"]
    )
    assert res.exit_code == 0 and "mean power absorbed" in res.stdout
    assert "c1 damper 1500 N s/m" in res.stdout
