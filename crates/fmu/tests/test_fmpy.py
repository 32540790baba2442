"""The FMUs of `cargo xtask fmu` under a real importer, FMPy (run by `.ci/run`).

- `fmpy.validate_fmu` reports no problem for any of the three;
- the damper FMU, driven along a sine stroke at a constant voltage, gives the force of
  `mrdamp damper` on the same samples, and the quarter-car FMU on the thesis bump the signals
  of `mrdamp simulate`, both within 1e-9 relative RMS. The importer gives the inputs at every
  RK4 stage through FMI 3.0's intermediate update (`intermediate_update=` of
  `fmpy.simulation.instantiate_fmu`, then `fmpy.simulate_fmu(fmu_instance=...)`); the same run
  with the inputs only at the communication points is also measured and printed, as what an
  importer without the intermediate update gets;
- the controller FMU, stepped along the quarter-car FMU's own sensor signals, commands the
  voltage the closed loop commanded;
- with faults (the `faults` parameter, `;`-separated, the grammar of `mrdamp simulate
  --fault`): the quarter-car FMU matches `mrdamp simulate --fault` on the same steps within the
  same bound, fail-safe flag included, the controller FMU commands what that faulty loop
  commanded, and a fault text that does not parse fails initialisation with an FMI error
  naming it.

Paths: `CARGO_TARGET_DIR` (default `<repo>/target`) holds `fmu/*.fmu` and `debug/mrdamp`.
"""

import csv
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from fmpy.simulation import instantiate_fmu

ROOT = Path(__file__).resolve().parents[3]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
FMU_DIR = TARGET / "fmu"
MRDAMP = Path(os.environ.get("MRDAMP", TARGET / "debug" / "mrdamp"))
NAMES = ["mrdamp-damper", "mrdamp-controller", "mrdamp-quarter-car"]
TOLERANCE = 1e-9  # relative RMS, the bound
DT = 1e-3


def fmu_path(name):
    path = FMU_DIR / f"{name}.fmu"
    assert path.is_file(), f"{path} missing: run `cargo xtask fmu` first"
    return str(path)


def relative_rms(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape, (a.shape, b.shape)
    return float(np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(b**2)))


def read_csv(text):
    rows = list(csv.reader(text.splitlines()))
    header, data = rows[0], np.array(rows[1:], float)
    return {name: data[:, i] for i, name in enumerate(header)}


def run_cli(*args):
    assert MRDAMP.is_file(), f"{MRDAMP} missing: cargo build -p mrdamp-cli"
    return subprocess.run([str(MRDAMP), *args], check=True, capture_output=True, text=True).stdout


def simulate(name, inputs, stop_time, start_values, outputs, stage_inputs=None):
    """`fmpy.simulate_fmu` on the table `inputs` (`{name: f(t)}` sampled every DT); with
    `stage_inputs` (`{name: f(t)}`), those are also given at every intermediate update."""
    path = fmu_path(name)
    md = read_model_description(path)
    unzipdir = extract(path)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    t = np.arange(round(stop_time / DT) + 1) * DT
    signals = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in inputs])
    signals["time"] = t
    for n, f in inputs.items():
        signals[n] = [f(x) for x in t]
    holder = {}
    calls = [0]

    def intermediate_update(env, time, set_requested, get_allowed, finished, can_return, req, req_time):
        if set_requested and stage_inputs:
            calls[0] += 1
            names = list(stage_inputs)
            holder["fmu"].setFloat64([vrs[n] for n in names], [stage_inputs[n](time) for n in names])

    fmu = instantiate_fmu(unzipdir, md, intermediate_update=intermediate_update)
    holder["fmu"] = fmu
    try:
        result = simulate_fmu(
            unzipdir,
            model_description=md,
            fmu_instance=fmu,
            start_time=0.0,
            stop_time=stop_time,
            output_interval=DT,
            input=signals,
            start_values=start_values,
            output=outputs,
        )
    finally:
        fmu.freeInstance()
    if stage_inputs:
        assert calls[0] > 0, "the FMU never asked for intermediate inputs"
    return result


@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validates_every_fmu(name):
    problems = validate_fmu(fmu_path(name))
    print(f"validate_fmu({name}.fmu): {problems}")
    assert problems == []


# The stroke: x = A sin(2πft), the formula of `mrdamp_sim::Sine`.
AMPLITUDE, FREQUENCY, VOLTAGE, STROKE_TIME = 0.01, 2.0, 1.5, 1.0
OMEGA = 2.0 * math.pi * FREQUENCY


def stroke_x(t):
    return AMPLITUDE * math.sin(OMEGA * t)


def stroke_xdot(t):
    return AMPLITUDE * OMEGA * math.cos(OMEGA * t)


def test_damper_fmu_matches_mrdamp_damper_on_a_sine_stroke():
    cli = read_csv(
        run_cli(
            "damper", "--model", "modified-bouc-wen", "--amplitude", str(AMPLITUDE), "--frequency",
            str(FREQUENCY), "--voltage", str(VOLTAGE), "--duration", str(STROKE_TIME), "--dt", str(DT),
            "--format", "csv",
        )
    )
    inputs = {"x": stroke_x, "xdot": stroke_xdot, "voltage": lambda t: VOLTAGE}
    stages = {"x": stroke_x, "xdot": stroke_xdot}
    exact = simulate("mrdamp-damper", inputs, STROKE_TIME, {}, ["force"], stage_inputs=stages)
    held = simulate("mrdamp-damper", inputs, STROKE_TIME, {}, ["force"])
    e_exact = relative_rms(exact["force"], cli["force"])
    e_held = relative_rms(held["force"], cli["force"])
    print(f"damper: relative RMS {e_exact:.3e} (inputs at the RK4 stages), {e_held:.3e} (at the samples only)")
    assert np.allclose(exact["time"], cli["t"], rtol=0, atol=1e-12)
    assert e_exact <= TOLERANCE
    # A tunable parameter reaches the model: α_b halved lowers the force.
    softer = simulate("mrdamp-damper", inputs, STROKE_TIME, {"alpha_b": 19215.0}, ["force"], stage_inputs=stages)
    assert relative_rms(softer["force"], cli["force"]) > 1e-3


# The thesis bump (eq 6.22, `mrdamp_road::Bump`): a = 0.035 m, d = 0.8 m, V0 = 0.856 m/s, t0 = 0.5 s.
BUMP_A, BUMP_D, BUMP_V, BUMP_T0 = 0.035, 0.8, 0.856, 0.5
BUMP_W = 2.0 * math.pi * BUMP_V / BUMP_D
BUMP_END = BUMP_T0 + BUMP_D / BUMP_V
BUMP_TIME = 2.0
QC_SIGNALS = ["sws", "body_acceleration", "dynamic_tyre_load", "body_displacement", "damper_force", "voltage",
              "desired_force"]
SYSTEMS = ["smc", "skyhook", "groundhook", "hybrid"]
DAMPERS = ["cs", "hsf", "sfm", "inverse-rnn"]


def bump(t):
    if not (BUMP_T0 <= t <= BUMP_END):
        return 0.0
    return BUMP_A * (1.0 - math.cos(BUMP_W * (t - BUMP_T0)))


def quarter_car(system, damper, stage_inputs, faults=""):
    start = {"system": SYSTEMS.index(system) + 1, "damper_controller": DAMPERS.index(damper) + 1}
    if faults:
        start["faults"] = faults
    outputs = QC_SIGNALS + ["fail_safe", "x_b", "xdot_b", "x_w", "xdot_w"]
    return simulate("mrdamp-quarter-car", {"xr": bump}, BUMP_TIME, start, outputs,
                    stage_inputs={"xr": bump} if stage_inputs else None)


@pytest.mark.parametrize("suspension", ["smc+inverse-rnn", "skyhook+cs"])
def test_quarter_car_fmu_matches_mrdamp_simulate_on_the_thesis_bump(suspension, tmp_path):
    out = tmp_path / "simulate.csv"
    run_cli("simulate", "--plant", "quarter-car", "--road", "bump", "--suspension", suspension, "--duration",
            str(BUMP_TIME), "--dt", str(DT), "--out", str(out))
    cli = read_csv(out.read_text())
    system, damper = suspension.split("+")
    exact = quarter_car(system, damper, stage_inputs=True)
    held = quarter_car(system, damper, stage_inputs=False)
    assert np.allclose(exact["time"], cli["t"], rtol=0, atol=1e-12)
    worst = 0.0
    for name in QC_SIGNALS:
        e_exact = relative_rms(exact[name], cli[name])
        e_held = relative_rms(held[name], cli[name])
        print(f"quarter car {suspension} {name}: relative RMS {e_exact:.3e} (road at the RK4 stages), "
              f"{e_held:.3e} (at the samples only)")
        worst = max(worst, e_exact)
    assert worst <= TOLERANCE


# Two faults of `mrdamp simulate --fault`, on the bump (0.5 to 1.43 s): the coil's supply lost
# from 0.7 to 0.8 s, and the stroke sensor stuck from 1.2 s (found frozen 20 samples later,
# passive latched from then).
FAULTS = "power:loss@0.7-0.8;sws:stuck@1.2"


def fault_flags(faults):
    return [arg for fault in faults.split(";") for arg in ("--fault", fault)]


def test_quarter_car_fmu_with_faults_matches_mrdamp_simulate_fault(tmp_path):
    suspension = "smc+cs"
    out = tmp_path / "simulate.csv"
    run_cli("simulate", "--plant", "quarter-car", "--road", "bump", "--suspension", suspension, "--duration",
            str(BUMP_TIME), "--dt", str(DT), *fault_flags(FAULTS), "--out", str(out))
    cli = read_csv(out.read_text())
    system, damper = suspension.split("+")
    fmu = quarter_car(system, damper, stage_inputs=True, faults=FAULTS)
    assert np.allclose(fmu["time"], cli["t"], rtol=0, atol=1e-12)
    worst = 0.0
    for name in QC_SIGNALS:
        e = relative_rms(fmu[name], cli[name])
        print(f"quarter car {suspension} --fault {FAULTS}: {name} relative RMS {e:.3e}")
        worst = max(worst, e)
    assert worst <= TOLERANCE
    flags = np.asarray(fmu["fail_safe"], float)
    assert np.array_equal(flags, cli["fail_safe"])
    # The faults reached the FMU: passive in the power-loss window and from the stuck sensor's
    # detection on, controlled (a voltage) in between.
    t, volts = fmu["time"], fmu["voltage"]
    assert not flags[t < 0.7 - 1e-9].any()
    assert flags[(t >= 0.7 - 1e-9) & (t < 0.8 - 1e-9)].all()
    assert not flags[(t >= 0.8) & (t < 1.2)].any() and volts[(t >= 0.8) & (t < 1.2)].max() > 0.0
    assert flags[t >= 1.3].all() and not volts[t >= 1.3].any()


def test_a_fault_text_that_does_not_parse_fails_initialisation_naming_it():
    path = fmu_path("mrdamp-quarter-car")
    md = read_model_description(path)
    unzipdir = extract(path)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    messages = []

    def logger(env, status, category, message):
        messages.append(message.decode())

    fmu = instantiate_fmu(unzipdir, md, logger=logger)
    try:
        fmu.setString([vrs["faults"]], ["sws:stuck@1.2; wheel:nan@1"])
        assert fmu.getString([vrs["faults"]]) == ["sws:stuck@1.2; wheel:nan@1"]
        fmu.enterInitializationMode(startTime=0.0)
        with pytest.raises(Exception):
            fmu.exitInitializationMode()
    finally:
        fmu.freeInstance()
    print(f"bad faults: {messages}")
    assert any("faults = wheel:nan@1" in m and "unknown target" in m for m in messages), messages


@pytest.mark.parametrize("suspension,faults", [("skyhook+cs", ""), ("groundhook+hsf", ""), ("hybrid+sfm", ""),
                                               ("skyhook+inverse-rnn", ""), ("skyhook+cs", FAULTS)])
def test_controller_fmu_commands_what_the_closed_loop_commanded(suspension, faults):
    """The controller FMU stepped along the quarter car's true signals (ideal sensors, as in
    the loop, or the same faults) gives the loop's voltage and fail-safe flag at every sample
    (controllers without a reference model; the sliding mode integrates one between samples,
    which sees the sensors only at the samples here)."""
    system, damper = suspension.split("+")
    loop = quarter_car(system, damper, stage_inputs=True, faults=faults)
    path = fmu_path("mrdamp-controller")
    md = read_model_description(path)
    unzipdir = extract(path)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    fmu = instantiate_fmu(unzipdir, md)
    inputs = ["x_b", "xdot_b", "xddot_b", "x_w", "xdot_w", "x", "xdot", "force"]

    def sensed(k):
        return [loop["x_b"][k], loop["xdot_b"][k], loop["body_acceleration"][k], loop["x_w"][k], loop["xdot_w"][k],
                loop["sws"][k], loop["xdot_b"][k] - loop["xdot_w"][k], loop["damper_force"][k]]

    voltage, flags = [], []
    try:
        fmu.setInt64([vrs["system"], vrs["damper_controller"]], [SYSTEMS.index(system) + 1, DAMPERS.index(damper) + 1])
        fmu.setString([vrs["faults"]], [faults])
        fmu.enterInitializationMode(startTime=0.0)
        fmu.setFloat64([vrs[n] for n in inputs], sensed(0))
        fmu.exitInitializationMode()
        for k in range(len(loop["time"])):
            fmu.setFloat64([vrs[n] for n in inputs], sensed(k))
            voltage.append(fmu.getFloat64([vrs["voltage"]])[0])
            flags.append(fmu.getBoolean([vrs["fail_safe"]])[0])
            fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
        fmu.terminate()
    finally:
        fmu.freeInstance()
    voltage = np.array(voltage)
    assert np.all((voltage >= 0.0) & (voltage <= 10.0))
    e = relative_rms(voltage, loop["voltage"])
    print(f"controller {suspension} faults '{faults}': relative RMS of the voltage against the loop's {e:.3e}")
    assert e <= TOLERANCE
    assert np.array_equal(np.asarray(flags, float), np.asarray(loop["fail_safe"], float))
    assert any(flags) == bool(faults)
