"""Scenario files, ISO 8608 roads, the cars and ISO 2631-1 comfort, against the CLI."""

import json

import numpy as np
import pytest

import mrdamp
from conftest import ROOT
from test_simulate import flags

CARS_AND_ROADS = [
    dict(plant="quarter-car", road="iso8608:C", suspension="skyhook+cs", duration=2.0, seed=4),
    dict(plant="half-car", road="iso8608:gd=6.4e-5,w=2", suspension="groundhook+cs", duration=1.0),
    dict(plant="full-car", road="band-limited", suspension="modal-skyhook+cs", duration=0.5, speed=15.0),
    dict(plant="quarter-car", road="random", suspension="smc+cs", duration=1.0, smc_lambda=80.0, smc_mu=1.5),
]


@pytest.mark.parametrize("kwargs", CARS_AND_ROADS, ids=lambda k: f"{k['plant']}-{k['road']}")
def test_cars_iso_roads_and_smc_flags_equal_the_cli_json(kwargs, cli_json):
    expected = cli_json("simulate", *flags(kwargs))
    got = mrdamp.simulate(**kwargs, signals=False)
    assert got == expected
    assert got["comfort"]["weighting"] == "wk" and got["comfort"]["body"]["a_w"] > 0.0


def test_a_saved_scenario_reruns_to_the_same_result(cli, cli_json, tmp_path):
    kwargs = dict(plant="seat", road="iso8608:D", suspension="smc+inverse-rnn", base="skyhook+cs", duration=1.0)
    saved = tmp_path / "run.toml"
    code, _, err = cli("simulate", *flags(kwargs), "--save-scenario", saved)
    assert code == 0, err
    first = mrdamp.simulate(**kwargs, signals=False)
    assert mrdamp.scenario_toml(first["scenario"]) == saved.read_text()
    assert mrdamp.simulate(scenario=saved, signals=False) == first
    assert mrdamp.simulate(scenario=first["scenario"], signals=False) == first
    assert cli_json("simulate", "--scenario", saved) == first
    # A flag given overrides the base, as on the command line.
    other = mrdamp.simulate(scenario=saved, seed=9, signals=False)
    assert other["scenario"]["road"]["seed"] == 9
    assert other == cli_json("simulate", "--scenario", saved, "--seed", 9)


def test_a_bad_scenario_file_names_the_file_and_field(cli, tmp_path):
    good = mrdamp.simulate(plant="quarter-car", road="bump", suspension="passive", signals=False)
    bad = tmp_path / "bad.toml"
    bad.write_text(mrdamp.scenario_toml(good["scenario"]).replace("substeps = 10", "substeps = -3"))
    code, _, err = cli("simulate", "--scenario", bad)
    assert code == 2 and f"--scenario {bad}: line" in err and "sim.substeps" in err, err
    with pytest.raises(ValueError, match="sim.substeps"):
        mrdamp.simulate(scenario=bad)
    with pytest.raises(FileNotFoundError):
        mrdamp.simulate(scenario=tmp_path / "missing.toml")


def test_iso8608_roads_are_seeded_and_have_their_class_rms():
    a = mrdamp.road("iso8608:C", seed=1, duration=10.0)
    assert a["spec"] == {"kind": "iso8608", "profile": "C", "seed": 1, "speed": 20.0}
    b = mrdamp.road("iso8608:C", seed=2, duration=10.0)
    assert not np.array_equal(a["displacement"], b["displacement"])
    d = mrdamp.road("iso8608:D", seed=1, duration=10.0)
    # Class D has 4x the displacement PSD of class C: twice the RMS (within sampling noise).
    ratio = np.std(d["displacement"]) / np.std(a["displacement"])
    assert 1.6 < ratio < 2.5, ratio
    with pytest.raises(ValueError, match="^road = iso8608:Z"):
        mrdamp.road("iso8608:Z")


def test_comfort_equals_the_cli(cli, tmp_path):
    kwargs = dict(plant="quarter-car", road="random", suspension="passive", duration=3.0)
    out = tmp_path / "run.csv"
    code, _, err = cli("simulate", *flags(kwargs), "--out", out)
    assert code == 0, err
    acc = mrdamp.simulate(**kwargs)["signals"]["body_acceleration"]
    for weighting in ("wk", "wd", "wf"):
        code, text, err = cli(
            "comfort", "--data", out, "--column", "body_acceleration", "--weighting", weighting, "--format", "json"
        )
        assert code == 0, err
        assert mrdamp.comfort(acc, 1e-3, weighting) == json.loads(text)
    w = mrdamp.weighted(acc, 1e-3, "wk")
    assert w.shape == acc.shape
    assert np.sqrt(np.mean(w**2)) == pytest.approx(mrdamp.comfort(acc, 1e-3)["a_w"], rel=1e-12)
    # A 1 Hz sine of 1 m/s^2 RMS: Wk's gain there is 0.482 (ISO 2631-1 Table 3, within 2 %).
    t = np.arange(0, 20, 1e-3)
    sine = np.sqrt(2) * np.sin(2 * np.pi * 1.0 * t)
    assert mrdamp.comfort(sine, 1e-3)["a_w"] == pytest.approx(0.482, rel=0.03)
    with pytest.raises(ValueError, match="weighting = wz"):
        mrdamp.comfort(acc, 1e-3, "wz")


def test_shipped_networks_are_in_the_package():
    assert "inverse-rnn" in mrdamp.SHIPPED_NETWORKS
    net = mrdamp.shipped_network("inverse-rnn")
    assert net.dt == 1e-3
    shipped = json.loads(net.to_json())
    on_disk = json.loads((ROOT / "fixtures/networks/inverse-rnn.json").read_text())
    # The file's stop reasons are in the older wording ("iteration cap"), which the reader
    # accepts and the writer renames ("iteration-cap"); everything else is the same network.
    for d in (shipped, on_disk):
        for stage in d["provenance"]["stages"]:
            stage.pop("stop")
    assert shipped == on_disk
    with pytest.raises(ValueError, match="name = nope"):
        mrdamp.shipped_network("nope")
