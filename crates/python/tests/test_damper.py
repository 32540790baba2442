"""Damper models, identification and evaluation from arrays, against the CLI."""

import csv
import io
import json

import numpy as np
import pytest

import mrdamp
from conftest import ROOT


def cli_csv(text):
    rows = list(csv.reader(io.StringIO(text)))
    return {name: np.array([float(r[j]) for r in rows[1:]]) for j, name in enumerate(rows[0])}


@pytest.mark.parametrize("model", ["modified-bouc-wen", "bouc-wen", "bingham"])
@pytest.mark.parametrize("voltage", [0.0, 1.5])
def test_damper_force_matches_mrdamp_damper(model, voltage, cli):
    code, out, err = cli(
        "damper", "--model", model, "--amplitude", 0.01, "--frequency", 2.0, "--voltage", voltage,
        "--duration", 1.0, "--format", "csv",
    )
    assert code == 0, err
    rec = cli_csv(out)
    # The CLI drives the analytic sine with (at least) 10 sub-steps, cut finer where the
    # model is stiff; here the motion is the cubic Hermite through the samples with 40 fixed
    # sub-steps. Both integrate the same ODE: the forces agree to 1e-4 of their range.
    force = mrdamp.damper_force(model, rec["x"], rec["xdot"], rec["voltage"], 1e-3, substeps=40)
    assert force.shape == rec["force"].shape
    span = np.ptp(rec["force"])
    assert span > 100.0
    # `mrdamp damper` starts with the coil unpowered (the voltage is switched on at t = 0);
    # damper_force, like identify's replay, starts at rest with the coil's filter at
    # voltage[0]. So at 0 V they agree from the first sample, at 1.5 V after the start-up
    # transient (the first cycle, 0.5 s).
    start = 0 if voltage == 0.0 else 500
    assert np.abs(force - rec["force"])[start:].max() < 1e-4 * span
    if voltage > 0.0:
        assert np.abs(force - rec["force"])[:50].max() > 1e-2 * span


def test_damper_force_takes_a_scalar_voltage_and_parameter_overrides():
    t = np.arange(0, 0.5, 1e-3)
    x, xdot = 0.01 * np.sin(2 * np.pi * 2 * t), 0.01 * 2 * np.pi * 2 * np.cos(2 * np.pi * 2 * t)
    base = mrdamp.damper_force("bingham", x, xdot, 1.0, 1e-3)
    same = mrdamp.damper_force("bingham", x, xdot, np.full_like(t, 1.0), 1e-3)
    np.testing.assert_array_equal(base, same)
    softer = mrdamp.damper_force("bingham", x, xdot, 1.0, 1e-3, params={"c0a": 100.0})
    assert np.abs(softer).max() < np.abs(base).max()
    with pytest.raises(ValueError, match="not a parameter of bingham"):
        mrdamp.damper_force("bingham", x, xdot, 1.0, 1e-3, params={"nope": 1.0})
    with pytest.raises(ValueError, match="model"):
        mrdamp.damper_force("linear", x, xdot, 1.0, 1e-3)
    with pytest.raises(ValueError, match="must equal"):
        mrdamp.damper_force("bingham", x, xdot[:-1], 1.0, 1e-3)
    with pytest.raises(FileNotFoundError):
        mrdamp.damper_force(None, x, xdot, 1.0, 1e-3, params="/nonexistent/params.json")
    spencer = ROOT / "fixtures/parameters/spencer-1997.json"
    from_file = mrdamp.damper_force(None, x, xdot, 1.0, 1e-3, params=spencer)
    assert np.isfinite(from_file).all()


def synthetic_record():
    """A Bingham damper's force over a two-tone motion with a stepped voltage (known truth)."""
    dt = 1e-3
    t = np.arange(0, 3.0, dt)
    x = 0.008 * np.sin(2 * np.pi * 1.5 * t) + 0.003 * np.sin(2 * np.pi * 4.0 * t)
    xdot = 0.008 * 2 * np.pi * 1.5 * np.cos(2 * np.pi * 1.5 * t) + 0.003 * 2 * np.pi * 4 * np.cos(2 * np.pi * 4.0 * t)
    voltage = np.where(t % 1.0 < 0.5, 0.5, 2.0)
    force = mrdamp.damper_force("bingham", x, xdot, voltage, dt)
    return dt, x, xdot, voltage, force


def test_identify_recovers_a_known_damper_and_evaluate_scores_it():
    dt, x, xdot, voltage, force = synthetic_record()
    fit = mrdamp.identify("bingham", x, voltage, force, dt, xdot=xdot)
    assert fit["model"] == "bingham"
    assert fit["nrmse_fit"] < 1e-6 and fit["nrmse_holdout"] < 1e-6, fit
    # The truth is the Bingham preset derived from Table 4.1: eta and f0 = -k1 x0 are Table
    # 4.1's own (190 1/s, -840 N/m * 0.0245 m).
    assert fit["parameters"]["eta"] == pytest.approx(190.0, rel=1e-6)
    assert fit["parameters"]["f0"] == pytest.approx(-840.0 * 0.0245, rel=1e-6)
    score = mrdamp.evaluate(None, x, voltage, force, dt, params=fit, xdot=xdot)
    assert score["samples"] == len(x)
    assert score["nrmse"] < 1e-6
    worse = mrdamp.evaluate("bingham", x, voltage, force, dt, params={"c0a": 2.0 * fit["parameters"]["c0a"]}, xdot=xdot)
    assert worse["nrmse"] > score["nrmse"]


def test_identify_and_evaluate_equal_the_cli(cli, tmp_path):
    dt, x, xdot, voltage, force = synthetic_record()
    data = tmp_path / "record.csv"
    rows = ["t,x,xdot,voltage,force"] + [
        f"{k * dt!r},{float(a)!r},{float(b)!r},{float(c)!r},{float(d)!r}"
        for k, (a, b, c, d) in enumerate(zip(x, xdot, voltage, force))
    ]
    data.write_text("\n".join(rows) + "\n")
    out = tmp_path / "fit.json"
    code, stdout, err = cli(
        "identify", "--model", "bingham", "--data", data, "--out", out, "--format", "json",
        "--generations", 10, "--population", 16, "--seed", 4, "--holdout", 0.25,
    )
    assert code == 0, err
    expected = json.loads(out.read_text())
    t = np.array([k * dt for k in range(len(x))])
    got = mrdamp.identify(
        "bingham", x, voltage, force, dt, xdot=xdot, t0=t[0], generations=10, population=16, seed=4, holdout=0.25
    )
    for d in (expected, got):
        d.pop("wall_time", None)  # the CLI keeps wall times out of its files
        for stage in d.get("stages", []):
            stage.pop("seconds", None)
    assert got["parameters"] == expected["parameters"]
    assert got["nrmse_fit"] == expected["nrmse_fit"]
    code, stdout, err = cli("evaluate", "--params", out, "--data", data)
    assert code == 0, err
    assert mrdamp.evaluate(None, x, voltage, force, dt, params=out, xdot=xdot) == json.loads(stdout)


def test_identify_bad_input_names_the_setting():
    dt, x, xdot, voltage, force = synthetic_record()
    with pytest.raises(ValueError, match="^population = 2"):
        mrdamp.identify("bingham", x, voltage, force, dt, population=2)
    with pytest.raises(ValueError, match="^holdout = 1.5"):
        mrdamp.identify("bingham", x, voltage, force, dt, holdout=1.5)
    with pytest.raises(ValueError, match="motion"):
        mrdamp.identify("bingham", x, voltage, force, dt, motion="spline")


def test_narx_network_runs_and_reports_its_structure():
    net = mrdamp.load_network(ROOT / "fixtures/networks/direct-rnn.json")
    assert net.recurrent and net.dt == 1e-3
    assert net.spec["direction"] in ("direct", "Direct")
    dt, x, xdot, voltage, force = synthetic_record()
    free = net.free_run(voltage, x)
    assert free.shape == x.shape and np.isfinite(free).all()
    np.testing.assert_array_equal(net.predict(voltage, x), free)
    # The first output is the training mean of the force, from the file.
    assert free[0] == json.loads(net.to_json())["normalisation"]["mean"][2]
    # A direct RNN trained on this damper's kind tracks a Bingham force roughly.
    assert np.corrcoef(free[100:], force[100:])[0, 1] > 0.5
    fnn = mrdamp.NarxNetwork.load(ROOT / "fixtures/networks/direct-fnn.json")
    assert not fnn.recurrent
    with pytest.raises(ValueError, match="measured outputs"):
        fnn.predict(voltage, x)
    one = fnn.predict(voltage, x, force)
    np.testing.assert_array_equal(one, fnn.one_step(voltage, x, force))
    with pytest.raises(FileNotFoundError):
        mrdamp.load_network("/nonexistent/net.json")
    with pytest.raises(ValueError):
        net.free_run(voltage, x[:-1])
