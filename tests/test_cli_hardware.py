"""`netsynth vehicle hardware` and Motor.parse: a motor description, power, tolerances, limits."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from cli.main import app
from netsynth import InvalidValueError
from netsynth.analogy import Motor

MOTOR = "lead=0.01,kt=0.2,ke=0.2,winding_resistance=2.0,winding_inductance=0.001,rotor_inertia=1e-5"
SMALL = ["--samples", "20", "--duration", "1", "--current-limit", "inf,5", "--coulomb", "0"]


def test_motor_parse_and_toml(tmp_path) -> None:
    m = Motor.parse(MOTOR)
    assert (m.lead, m.kt, m.ke, m.winding_resistance, m.winding_inductance, m.rotor_inertia) == (
        0.01, 0.2, 0.2, 2.0, 0.001, 1e-5,
    )  # fmt: skip
    assert m.constant == pytest.approx(2 * 3.141592653589793 / 0.01 * 0.2, rel=1e-15)
    toml = tmp_path / "m.toml"
    toml.write_text("[motor]\nlead = 0.01\nkt = 0.2\nke = 0.2\nwinding_resistance = 2.0\n")
    assert Motor.parse(str(toml)).winding_resistance == 2.0
    assert Motor.parse("constant=91.38").constant == 91.38


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("lead=0.01", "missing kt, ke"),
        ("lead=0.01,kt=x,ke=1", "plain decimal number"),
        ("lead=0.01,kt=1,ke=1,brushes=2", "unknown key"),
        ("__import__('os').system('true')", "not key=value"),
        ("lead=0,kt=1,ke=1", "lead must be finite and > 0"),
        ("lead=1,kt=1,ke=1,winding_resistance=-2", "winding_resistance"),
        ("constant=5,kt=1", "ratio alone"),
        ("", "key=value pairs"),
        ("missing.toml", "does not exist"),
    ],
)
def test_motor_parse_refuses(text, match) -> None:
    with pytest.raises(InvalidValueError, match=match):
        Motor.parse(text)


def test_bad_toml_file(tmp_path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("lead = = 1\n")
    with pytest.raises(InvalidValueError, match="not valid TOML"):
        Motor.parse(str(bad))


def test_hardware_json() -> None:
    args = ["vehicle", "hardware", "--motor", MOTOR, "--load", "R(6)", "--json", *SMALL]
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 0, res.output
    data = json.loads(res.stdout)
    front = data["power"]["front"]
    parts = {e["part"]: e for e in front["elements"]}
    assert set(parts) == {"winding", "load"}
    # the series winding and a resistive load carry one current: powers in the ratio of R,
    # each variance within the modal route's rounding bound (x10 for the total, a covariance)
    from rounding import modal_rounding_bound

    from netsynth import parse_network
    from vehicle import Road, half_car

    car = half_car(Motor.parse(MOTOR).device(parse_network("R(6)")))
    bound = modal_rounding_bound(
        car.shaping_state_space(Road.iso_class("C", convention="literature"), 20.0).A[0]
    )
    ratio = parts["winding"]["power"] / parts["load"]["power"]
    assert ratio == pytest.approx(2.0 / 6, rel=2 * bound)
    assert front["harvestable"] == parts["load"]["power"]
    total = sum(e["power"] for e in front["elements"])
    assert front["total"] == pytest.approx(total, rel=1e3 * bound)
    assert data["tolerance"]["samples"] == 20
    runs = data["nonlinear"]["runs"]
    assert [r["current_limit"] for r in runs] == [None, 5.0]
    assert runs[1]["peak_current"] <= 5.0 + 1e-12
    assert runs[0]["peak_current"] > 5.0  # the limit acts in this run


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["--motor", "lead=1"], "missing kt, ke"),
        (["--load", "damper(1)"], "electrical"),
        (["--samples", "0"], "--samples"),
        (["--duration", "100"], "at most 60"),
        (["--current-limit", "abc"], "--current-limit"),
        (["--coulomb", "-1"], "--coulomb"),
        (["--temperature", "80"], "LOW,HIGH"),
        (["--tolerance", "widget=0.1"], "unknown element kind"),
        (["--seed", "-1"], "--seed"),
    ],
)
def test_hardware_refuses_bad_values(args, match) -> None:
    res = CliRunner().invoke(app, ["vehicle", "hardware", *SMALL, *args])
    assert res.exit_code == 3, res.output
    assert match in res.output
    assert "Traceback" not in res.output
