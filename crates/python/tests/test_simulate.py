"""mrdamp.simulate against `mrdamp simulate --format json`, and its errors."""

import csv
import io
import json
import re

import numpy as np
import pytest

import mrdamp
from conftest import ROOT

# Each case: simulate's keywords; the CLI gets them as flags.
CASES = [
    dict(plant="quarter-car", road="bump", suspension="passive"),
    dict(plant="quarter-car", road="random", suspension="skyhook+cs", seed=3, duration=2.0, speed=15.0),
    dict(plant="quarter-car", road="band-limited", suspension="groundhook+hsf", duration=1.5, dt=2e-3, substeps=20),
    dict(plant="seat", road="bump", suspension="smc+inverse-rnn", base="skyhook+cs", duration=1.0),
    dict(
        plant="quarter-car",
        road="bump",
        suspension="mr-passive",
        duration=1.0,
        substeps=40,
        damper_params=ROOT / "fixtures/parameters/spencer-1997.json",
    ),
]


def flags(kwargs):
    out = []
    for k, v in kwargs.items():
        out += ["--" + k.replace("_", "-"), v]
    return out


@pytest.mark.parametrize("kwargs", CASES, ids=lambda k: f"{k['plant']}-{k['road']}-{k['suspension']}")
def test_scenario_and_metrics_equal_the_cli_json(kwargs, cli_json):
    expected = cli_json("simulate", *flags(kwargs))
    got = mrdamp.simulate(**kwargs)
    assert got["scenario"] == expected["scenario"]
    assert got["metrics"] == expected["metrics"]
    # Same JSON text once serialised alike: no float was rounded on the way.
    assert json.dumps(got["scenario"], sort_keys=True) == json.dumps(expected["scenario"], sort_keys=True)


def test_controller_params_reach_the_run_as_in_the_cli(cli_json, tmp_path):
    gains = tmp_path / "gains.json"
    gains.write_text('{ "skyhook": { "c_sky": 5000 }, "cs": { "g": 0.002 } }')
    kwargs = dict(plant="quarter-car", road="bump", suspension="skyhook+cs", duration=1.0, controller_params=gains)
    got = mrdamp.simulate(**kwargs, signals=False)
    assert got == cli_json("simulate", *flags(kwargs))
    assert got["scenario"]["controllers"]["skyhook"]["c_sky"] == 5000.0
    preset = mrdamp.simulate(**{k: v for k, v in kwargs.items() if k != "controller_params"}, signals=False)
    assert got["metrics"] != preset["metrics"]


def test_signals_equal_the_cli_csv(cli, tmp_path):
    kwargs = dict(plant="quarter-car", road="random", suspension="skyhook+cs", duration=1.0)
    out = tmp_path / "run.csv"
    code, _, err = cli("simulate", *flags(kwargs), "--out", out)
    assert code == 0, err
    rows = list(csv.reader(io.StringIO(out.read_text())))
    header, values = rows[0], np.array(rows[1:], dtype=float)
    got = mrdamp.simulate(**kwargs)["signals"]
    assert list(got) == header
    for j, name in enumerate(header):
        assert got[name].dtype == np.float64
        np.testing.assert_array_equal(got[name] + 0.0, values[:, j], err_msg=name)
    assert len(got["t"]) == 1001 and got["t"][1] == 1e-3


def test_defaults_are_the_cli_defaults(cli_json):
    got = mrdamp.simulate(plant="quarter-car", road="random", suspension="passive", signals=False)
    assert "signals" not in got
    sim = got["scenario"]["sim"]
    assert (sim["dt"], sim["substeps"], sim["duration"]) == (1e-3, 10, 10.0)
    assert got["scenario"]["road"] == {"kind": "random", "seed": 1, "speed": 20.0, "duration": 10.0}
    assert got == cli_json("simulate", "--plant", "quarter-car", "--road", "random", "--suspension", "passive")


def cli_error(cli, kwargs):
    code, _, err = cli("simulate", *flags(kwargs))
    assert code == 2, err
    return err.strip().removeprefix("error: ")


def in_keywords(cli_message):
    """The CLI's message with the setting it names as a keyword (`--smc-m0` -> `smc_m0`)."""
    flag, rest = re.match(r"--([a-z0-9-]+)(.*)", cli_message, re.S).groups()
    return flag.replace("-", "_") + rest


@pytest.mark.parametrize(
    "bad",
    [
        dict(suspension="skyhook+xx"),
        dict(suspension="sky"),
        dict(duration=-1.0),
        dict(dt=0.0),
        dict(road="gravel"),
        dict(road="band-limited", speed=3.0),
        dict(base="passive"),
        dict(damper_params=ROOT / "fixtures/networks/summary.json", suspension="mr-passive"),
    ],
)
def test_bad_input_raises_value_error_with_the_cli_message_in_keywords(bad, cli):
    kwargs = dict(plant="quarter-car", road="bump", suspension="passive", **{})
    kwargs.update(bad)
    message = cli_error(cli, kwargs)
    with pytest.raises(ValueError) as info:
        mrdamp.simulate(**kwargs)
    assert str(info.value) == in_keywords(message)
    assert not str(info.value).startswith("--")


@pytest.mark.parametrize(
    "missing",
    [
        dict(road="csv:/nonexistent/road.csv"),
        dict(suspension="mr-passive", damper_params="/nonexistent/params.json"),
        dict(suspension="smc+inverse-rnn", network="/nonexistent/net.json"),
    ],
)
def test_a_missing_file_raises_os_error_with_the_cli_message_in_keywords(missing, cli):
    kwargs = dict(plant="quarter-car", road="bump", suspension="passive", duration=0.1)
    kwargs.update(missing)
    code, _, err = cli("simulate", *flags(kwargs))
    assert code != 0
    with pytest.raises(FileNotFoundError) as info:
        mrdamp.simulate(**kwargs)
    assert isinstance(info.value, OSError) and info.value.filename.startswith("/nonexistent/")
    message = err.strip().removeprefix("error: ")
    assert info.value.strerror == (in_keywords(message) if message.startswith("--") else message)


def test_csv_road_runs_from_a_profile(tmp_path, cli_json):
    road = mrdamp.road("bump", duration=1.0)
    path = tmp_path / "profile.csv"
    lines = ["t,x"] + [f"{float(t)!r},{float(x)!r}" for t, x in zip(road["t"], road["displacement"])]
    path.write_text("\n".join(lines) + "\n")
    kwargs = dict(plant="quarter-car", road=f"csv:{path}", suspension="skyhook+sfm")
    got = mrdamp.simulate(**kwargs, signals=False)
    assert got["scenario"]["sim"]["duration"] == 1.0
    assert got == cli_json("simulate", *flags(kwargs))


def test_roads():
    bump = mrdamp.road("bump")
    assert bump["spec"] == {"kind": "bump", "speed": 0.856}
    assert len(bump["t"]) == 5001 and bump["displacement"].max() > 0.0
    a = mrdamp.road("random", seed=1, duration=2.0)
    b = mrdamp.road("random", seed=2, duration=2.0)
    assert a["spec"] == {"kind": "random", "seed": 1, "speed": 20.0, "duration": 2.0}
    assert not np.array_equal(a["displacement"], b["displacement"])
    np.testing.assert_array_equal(a["displacement"], mrdamp.road("random", seed=1, duration=2.0)["displacement"])
    # The bump's velocity is its displacement's derivative (central differences, 1 ms).
    v = np.gradient(bump["displacement"], 1e-3)
    assert np.abs(v - bump["velocity"])[1:-1].max() < 0.01 * np.abs(bump["velocity"]).max()
    with pytest.raises(ValueError, match="^plant = bus: must be one of"):
        mrdamp.simulate(plant="bus", road="bump", suspension="passive")
    # Each name is parsed once, where the keyword is read, and named by the keyword.
    with pytest.raises(ValueError, match="^road = bus: must be one of"):
        mrdamp.simulate(plant="quarter-car", road="bus", suspension="passive")
    with pytest.raises(ValueError, match="^base = sky: must be passive"):
        mrdamp.simulate(plant="seat", road="bump", suspension="passive", base="sky")
    with pytest.raises(ValueError, match="^road = iso8608:Q"):
        mrdamp.road("iso8608:Q")
    with pytest.raises(ValueError, match=r"^plant = \(none\): is required"):
        mrdamp.simulate(road="bump", suspension="passive")
    with pytest.raises(ValueError, match="^smc_m0 = -1"):
        mrdamp.simulate(plant="quarter-car", road="bump", suspension="smc+cs", smc_m0=-1.0)
    with pytest.raises(ValueError, match="^speed = 1: applies only to the bump"):
        mrdamp.road("band-limited", speed=1.0)
    with pytest.raises(ValueError, match="^dt = 0"):
        mrdamp.road("bump", dt=0.0)
