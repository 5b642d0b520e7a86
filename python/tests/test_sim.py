"""uuvtrack.sim against the simulator's own output: summary.json of `uuvsim run`, and a
controller stepped from Python against the bound plant."""
import inspect
import json
import math
import pathlib
import subprocess

import numpy as np
import pytest

import uuvtrack
import uuvtrack.sim

# Fields of summary.json that may differ between two runs of the same scenario:
#  - solver.wall_s: the wall time of the loop;
#  - scenario_file: the path as given (the CLI and this test may spell it differently).
IGNORED = {("solver", "wall_s"), ("scenario_file",)}


def compare(expected, actual, path=()):
    """Asserts two JSON documents equal: same keys in the same order, same strings, booleans,
    nulls and integers, floats within 1e-12 (absolute, or relative to their size)."""
    if path in IGNORED:
        return
    where = ".".join(path) or "(document)"
    if isinstance(expected, dict):
        assert isinstance(actual, dict), where
        assert list(expected) == list(actual), where
        for k in expected:
            compare(expected[k], actual[k], path + (k,))
    elif isinstance(expected, list):
        assert isinstance(actual, list) and len(expected) == len(actual), where
        for i, (e, a) in enumerate(zip(expected, actual)):
            compare(e, a, path + (str(i),))
    elif isinstance(expected, bool) or expected is None or isinstance(expected, str):
        assert expected == actual, where
    elif isinstance(expected, int) and isinstance(actual, int):
        assert expected == actual, where
    else:
        assert isinstance(actual, (int, float)), where
        assert math.isclose(expected, actual, rel_tol=1e-12, abs_tol=1e-12), \
            f"{where}: {expected!r} != {actual!r}"


@pytest.mark.parametrize("scenario,controller,fast", [
    ("scenarios/scenario1.yaml", "edlismc", False),
    ("scenarios/scenario2.yaml", "pid", False),
    ("scenarios/scenario2.yaml", "edlismc", True),  # uuvsim run --solver fast
])
def test_summary_equals_uuvsim_run(source_dir, uuvsim, tmp_path, scenario, controller, fast):
    subprocess.run([uuvsim, "run", scenario, "--controller", controller, "--out", str(tmp_path),
                    "--solver", "fast" if fast else "scenario"],
                   cwd=source_dir, check=True, capture_output=True)
    name = pathlib.Path(scenario).stem
    with open(tmp_path / name / controller / "summary.json") as f:
        expected = json.load(f)
    result = uuvtrack.sim.run(str(source_dir / scenario), controller, fast_solver=fast)
    actual = result.summary
    compare(expected, actual)
    # The figures the done-when names, restated so a broken compare() cannot hide them.
    assert actual["triggers"] == expected["triggers"]
    assert actual["samples"] == expected["samples"] == 1000
    for figure, stats in expected["errors"].items():
        for k in ("rms", "final_max"):
            assert abs(actual["errors"][figure][k] - stats[k]) <= 1e-12


def test_timeseries_equals_csv(source_dir, uuvsim, tmp_path):
    subprocess.run([uuvsim, "run", "scenarios/scenario1.yaml", "-c", "dlismc", "--out",
                    str(tmp_path)], cwd=source_dir, check=True, capture_output=True)
    csv = tmp_path / "scenario1" / "dlismc" / "timeseries.csv"
    header = csv.read_text().splitlines()[0].split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    result = uuvtrack.sim.run(str(source_dir / "scenarios/scenario1.yaml"), "dlismc")
    ts = result.timeseries
    # The CSV's names without the unit bracket, the bracket's unit in `units`.
    assert list(ts) == list(result.units) == [split_unit(h)[0] for h in header]
    assert list(result.units.values()) == [split_unit(h)[1] for h in header]
    for i, name in enumerate(ts):
        assert ts[name].shape == (1000,)
        # The CSV holds 10 significant digits.
        np.testing.assert_allclose(ts[name], data[:, i], rtol=1e-9, atol=1e-9, err_msg=name)


def split_unit(column):
    """'sent_u[N]' -> ('sent_u', 'N'), 'trig_u' -> ('trig_u', '')."""
    name, _, unit = column.partition("[")
    return name, unit.rstrip("]")


def python_loop(scenario, kind, seconds):
    """The simulator's loop (src/run/run.cpp, runWith) in Python: the controller sampled
    every T on the true state, the bound plant in between with the thrust held."""
    ctrl = uuvtrack.Controller(scenario.controller_params(kind))
    plant = uuvtrack.sim.Plant(scenario)
    x = plant.initial_state
    T = scenario.control_period
    sent = []
    for k in range(int(round(seconds / T))):
        t = k * T
        tau = ctrl.update(t, x[:6], x[6:], scenario.reference(t))
        sent.append(tau)
        x = plant.advance(t, (k + 1) * T, tau, x)
    return np.array(sent)


SENT = ["sent_u", "sent_v", "sent_w", "sent_p", "sent_q", "sent_r"]


@pytest.mark.parametrize("file,kind,solver", [("scenario1.yaml", "edlismc", None),
                                              ("scenario2.yaml", "edlismc", "erk"),
                                              ("scenario1.yaml", "dlpid", "erk")])
def test_python_loop_matches_simulator(source_dir, file, kind, solver):
    scenario = uuvtrack.sim.load(str(source_dir / "scenarios" / file))
    if solver is not None:  # through the dict form: the same scenario, another integrator
        d = scenario.to_dict()
        d["solver"] = {"method": solver, "rtol": 1e-7, "atol": 1e-8}
        scenario = uuvtrack.sim.load(d)
    n = int(round(25.0 / scenario.control_period))
    ts = uuvtrack.sim.run(scenario, kind).timeseries
    expected = np.column_stack([ts[c][:n] for c in SENT])
    actual = python_loop(scenario, kind, 25.0)
    assert actual.shape == expected.shape == (250, 6)
    assert np.abs(expected).max() > 1.0  # the thrust is not trivially zero
    np.testing.assert_allclose(actual, expected, rtol=0, atol=1e-9)


def test_run_with_controller_params_and_object(source_dir):
    path = str(source_dir / "scenarios/scenario1.yaml")
    base = uuvtrack.sim.run(path, "edlismc").summary
    params = uuvtrack.sim.load(path).controller_params("edlismc")
    params["trigger"]["sigma"] = 0.2  # a looser gate sends fewer updates
    looser = uuvtrack.sim.run(path, params).summary
    assert sum(looser["triggers"].values()) < sum(base["triggers"].values())
    same = uuvtrack.sim.run(path, uuvtrack.Controller(
        uuvtrack.sim.load(path).controller_params("edlismc"))).summary
    assert same["triggers"] == base["triggers"]
    assert same["errors"] == base["errors"]


def test_montecarlo_deterministic(source_dir):
    path = str(source_dir / "scenarios/scenario1.yaml")
    a = uuvtrack.sim.montecarlo(path, runs=2, seed=3, controllers=["edlismc"], duration=10.0)
    b = uuvtrack.sim.montecarlo(path, runs=2, seed=3, controllers=["edlismc"], duration=10.0,
                                jobs=2)
    assert [r["run"] for r in a["records"]] == [0, 1]
    assert a["records"] == b["records"]
    c = uuvtrack.sim.montecarlo(path, runs=2, seed=4, controllers=["edlismc"], duration=10.0)
    assert c["records"][0]["draws"] != a["records"][0]["draws"]
    with pytest.raises(uuvtrack.sim.MonteCarloConfigError, match="runs"):
        uuvtrack.sim.montecarlo(path, runs=0)


def test_montecarlo_general_vehicle_and_refusals(source_dir):
    """A general vehicle (the BlueROV2 Heavy) is perturbed by the general set, reproducibly;
    what cannot run raises ValueError before any run."""
    path = str(source_dir / "scenarios/bluerov2_helix.yaml")
    small = dict(runs=2, seed=5, duration=2.0, controllers=["edlismc", "dlismc"],
                 cg_cb_offset=0.005)
    a = uuvtrack.sim.montecarlo(path, **small)
    b = uuvtrack.sim.montecarlo(path, jobs=2, **small)
    assert a["records"] == b["records"]
    assert all(r["ok"] for r in a["records"])
    assert {"added_mass", "cg_offset", "cb_offset"} <= set(a["records"][0]["draws"])
    t = uuvtrack.sim.montecarlo(path, thruster_gain_spread=0.1, thruster_lag_max=0.05, **small)
    gains = t["records"][0]["draws"]["thruster_gain"]
    assert len(gains) == 8 and all(0.9 <= g < 1.1 for g in gains)
    assert t["records"] != a["records"]
    with pytest.raises(ValueError, match="of memory"):
        uuvtrack.sim.montecarlo(path, runs=10**8)
    with pytest.raises(ValueError, match="thrust_limit_scale"):
        uuvtrack.sim.montecarlo(path, thrust_limit_scale=0.5, **small)
    with pytest.raises(ValueError, match="jobs"):
        uuvtrack.sim.montecarlo(path, jobs=0, **small)
    with pytest.raises(ValueError, match="cg_cb_offset"):
        uuvtrack.sim.montecarlo(str(source_dir / "scenarios/scenario1.yaml"), runs=1,
                                cg_cb_offset=0.01)
    for name in ("thruster_gain_spread", "thruster_lag_max"):
        with pytest.raises(ValueError, match=name):
            uuvtrack.sim.montecarlo(str(source_dir / "scenarios/scenario1.yaml"), runs=1,
                                    **{name: 0.05})
    with pytest.raises(ValueError, match="seed"):
        uuvtrack.sim.montecarlo(path, runs=1, seed=-1)
    with pytest.raises(ValueError, match="seed"):
        uuvtrack.sim.montecarlo(path, runs=1, seed=2**64)


def test_montecarlo_keywords_are_the_described_options(source_dir, uuvsim):
    """Every member of the study's description is a keyword with its default (the signature
    shows them), an option of `uuvsim montecarlo` and a row of docs/parameters.md."""
    defaults = uuvtrack.sim.montecarlo_defaults()
    assert {"runs", "seed", "controllers", "param_spread", "noise_eta"} <= set(defaults)
    params = list(inspect.signature(uuvtrack.sim.montecarlo).parameters.values())
    assert [p.name for p in params[:2]] == ["scenario", "jobs"]
    assert {p.name: p.default for p in params[2:]} == defaults
    assert all(p.kind == inspect.Parameter.KEYWORD_ONLY for p in params[1:])
    cli_help = subprocess.run([uuvsim, "montecarlo", "--help"], capture_output=True, text=True,
                              check=True).stdout
    table = (source_dir / "docs/parameters.md").read_text()
    for key in defaults:
        option = "--" + key.replace("_", "-")
        assert option in cli_help, key
        assert f"| `{key}` | `{option}` |" in table, key
        assert key in uuvtrack.sim.montecarlo.__doc__, key


def altered(defaults):
    """Another admissible value for every option, by its type (as the C++ test's
    AlterVisitor): numbers halved, integers one more, flags negated, one controller."""
    out = {}
    for key, value in defaults.items():
        if isinstance(value, bool):
            out[key] = not value
        elif isinstance(value, int):
            out[key] = value + 1
        elif isinstance(value, float):
            out[key] = value / 2
        elif key == "controllers":
            out[key] = ["dlpid"]
        else:
            out[key] = [v / 2 for v in value]
    return out


def option_args(options):
    args = []
    for key, value in options.items():
        option = "--" + key.replace("_", "-")
        if isinstance(value, bool):
            args.append(option if value else "--no-" + option[2:])
        elif isinstance(value, list):
            args += [option, ",".join(repr(v) if isinstance(v, float) else str(v)
                                      for v in value)]
        else:
            args += [option, repr(value)]
    return args


def test_montecarlo_keywords_equal_the_options(source_dir, uuvsim, tmp_path):
    """Every option set to another value by keyword gives the document of the same options on
    the command line; None keeps a default."""
    options = altered(uuvtrack.sim.montecarlo_defaults())
    options.update(runs=2, duration=1.0)
    path = str(source_dir / "scenarios/scenario1.yaml")
    out = tmp_path / "mc.json"
    subprocess.run([uuvsim, "montecarlo", path, *option_args(options), "--out", str(out)],
                   check=True, capture_output=True)
    expected = json.loads(out.read_text())
    actual = uuvtrack.sim.montecarlo(path, **options)
    for key in ("config", "summary", "records"):
        compare(expected[key], actual[key], (key,))
    assert actual["config"]["controllers"] == ["dlpid"]
    assert actual["config"]["solver"]["integrator"] == "CVODE"
    small = dict(runs=1, duration=1.0, controllers="pid")
    assert (uuvtrack.sim.montecarlo(path, noise_eta=None, **small)["records"]
            == uuvtrack.sim.montecarlo(path, **small)["records"])


def test_montecarlo_bad_keywords_are_named(source_dir):
    path = str(source_dir / "scenarios/scenario1.yaml")
    small = dict(runs=1, duration=1.0, controllers="pid")
    for key, value in uuvtrack.sim.montecarlo_defaults().items():
        options = dict(small)
        # A value of the wrong type, then one outside the range.
        options[key] = "x" if key != "controllers" else ["x"]
        with pytest.raises(uuvtrack.sim.MonteCarloConfigError, match=f"montecarlo: {key}\\b"):
            uuvtrack.sim.montecarlo(path, **options)
        if isinstance(value, (bool, str)):
            continue
        if isinstance(value, list) and key != "controllers":
            options[key] = [value[0], 1e30]
        elif isinstance(value, float):
            options[key] = 1e30
        elif isinstance(value, int):
            options[key] = -1
        else:
            options[key] = []
        option = "--" + key.replace("_", "-")
        with pytest.raises(uuvtrack.sim.MonteCarloConfigError, match=f"{key}.*{option}|{key}: "):
            uuvtrack.sim.montecarlo(path, **options)
    with pytest.raises(TypeError, match="unexpected keyword argument 'param_sprad'"):
        uuvtrack.sim.montecarlo(path, param_sprad=0.1, **small)


def test_montecarlo_thrust_limit_scale(source_dir):
    """The option added in two edits (member and describe line) is a keyword, echoed in the
    document and checked by its name."""
    path = str(source_dir / "scenarios/scenario1.yaml")
    small = dict(runs=2, duration=20.0, controllers="pid")
    assert uuvtrack.sim.montecarlo_defaults()["thrust_limit_scale"] == 1.0
    one = uuvtrack.sim.montecarlo(path, **small)
    weak = uuvtrack.sim.montecarlo(path, thrust_limit_scale=0.05, **small)
    assert weak["config"]["thrust_limit_scale"] == 0.05
    assert weak["records"][0]["draws"] == one["records"][0]["draws"]
    assert weak["records"][0]["final_max"] != one["records"][0]["final_max"]
    with pytest.raises(uuvtrack.sim.MonteCarloConfigError,
                       match=r"thrust_limit_scale \(--thrust-limit-scale\) must be in \(0, 10\]"):
        uuvtrack.sim.montecarlo(path, thrust_limit_scale=0, **small)
    with pytest.raises(uuvtrack.sim.MonteCarloConfigError, match="thrust_limit_scale: expected"):
        uuvtrack.sim.montecarlo(path, thrust_limit_scale="half", **small)


def test_montecarlo_equals_uuvsim(source_dir, uuvsim, tmp_path):
    out = tmp_path / "mc.json"
    subprocess.run([uuvsim, "montecarlo", "scenarios/scenario2.yaml", "--runs", "3", "--seed",
                    "7", "-c", "edlismc,pid", "--duration", "20", "-j", "1", "--out", str(out)],
                   cwd=source_dir, check=True, capture_output=True)
    expected = json.loads(out.read_text())
    actual = uuvtrack.sim.montecarlo(str(source_dir / "scenarios/scenario2.yaml"), runs=3, seed=7,
                                     controllers=["edlismc", "pid"], duration=20.0)
    assert len(actual["records"]) == 6
    # info holds wall time and threads; config.scenario_file the path as given.
    for key in ("kind", "version", "summary", "records"):
        compare(expected[key], actual[key], (key,))
    expected["config"].pop("scenario_file")
    actual["config"].pop("scenario_file")
    compare(expected["config"], actual["config"])


def test_thruster_vehicle_summary_and_columns(source_dir, uuvsim, tmp_path):
    """A BlueROV2 Heavy scenario (general model, 8 thrusters): the same summary.json as
    `uuvsim run`, with its per-thruster block, and the thruster columns of timeseries.csv."""
    scenario = "scenarios/bluerov2_station.yaml"
    subprocess.run([uuvsim, "run", scenario, "-c", "edlismc", "--out", str(tmp_path)],
                   cwd=source_dir, check=True, capture_output=True)
    with open(tmp_path / "bluerov2_station" / "edlismc" / "summary.json") as f:
        expected = json.load(f)
    result = uuvtrack.sim.run(str(source_dir / scenario), "edlismc")
    compare(expected, result.summary)
    th = result.summary["thrusters"]
    assert th["count"] == 8 and len(th["triggers"]) == 8
    assert th["triggers"] == expected["thrusters"]["triggers"]
    # At most 20 %: the target the BlueROV2 gains were chosen for (docs/vehicles.md); more
    # than the first sample's commands (it sends every thruster): the gate is not stuck.
    assert 1 / result.summary["samples"] < th["command_fraction"] <= 0.20
    ts = result.timeseries
    sent = sum(int(ts[f"trig_t{i}"].sum()) for i in range(1, 9))
    assert sent == sum(th["triggers"])
    csv = tmp_path / "bluerov2_station" / "edlismc" / "timeseries.csv"
    header = csv.read_text().splitlines()[0].split(",")
    assert list(ts) == [split_unit(h)[0] for h in header]
    assert "u8[N]" in header and "thrust1[N]" in header
    assert result.units["u8"] == result.units["thrust1"] == "N" and result.units["trig_t1"] == ""
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    for i, name in enumerate(ts):
        np.testing.assert_allclose(ts[name], data[:, i], rtol=1e-9, atol=1e-9, err_msg=name)


def test_scenario_controller_with_thrusters_in_a_python_loop(source_dir):
    """sim.Controller (the simulator's controller of a scenario's vehicle: with thrusters the
    allocation and the per-thruster gate) stepped against sim.Plant gives the sent forces of
    sim.run over the first 10 s. The plant here takes B u_sent; the simulator's thrusters
    turn u through the inverse curve and back (identical but for rounding), hence 1e-6."""
    path = str(source_dir / "scenarios/bluerov2_helix.yaml")
    sc = uuvtrack.sim.load(path)
    ctrl = uuvtrack.sim.Controller(sc, "dlismc")
    plant = uuvtrack.sim.Plant(sc)
    x = plant.initial_state
    T = sc.control_period
    sent, commands = [], []
    for k in range(100):
        t = k * T
        tau = ctrl.update(t, x[:6], x[6:], sc.reference(t))
        sent.append(tau)
        commands.append(ctrl.thrusters["u_sent"])
        x = plant.advance(t, (k + 1) * T, tau, x)
    ts = uuvtrack.sim.run(path, "dlismc").timeseries
    expected = np.column_stack([ts[c][:100] for c in SENT])
    np.testing.assert_allclose(np.array(sent), expected, rtol=1e-6, atol=1e-6)
    expected_u = np.column_stack([ts[f"u{i}"][:100] for i in range(1, 9)])
    np.testing.assert_allclose(np.array(commands), expected_u, rtol=1e-6, atol=1e-6)
    assert ctrl.thrusters["commands"] == [100] * 8  # time-triggered: every thruster, every sample
    # The status's per-DoF events are the DoF columns of sim.run (changes of B u_sent).
    assert ctrl.status["trigger_count"] == [int(ts[f"trig_{c}"][:100].sum()) for c in "uvwpqr"]
    # The paper vehicle has no thrusters.
    assert uuvtrack.sim.Controller(str(source_dir / "scenarios/scenario1.yaml")).thrusters is None


def test_scenario_controller_thruster_fault(source_dir):
    """sim.Controller.set_thruster_health (Controller::setThrusterHealth): one dead thruster of
    the BlueROV2 Heavy (8 thrusters, 6 DoF) leaves the remaining seven producing every DoF, and
    the dead one is sent 0 from then on while the others keep being commanded."""
    path = str(source_dir / "scenarios/bluerov2_helix.yaml")
    sc = uuvtrack.sim.load(path)
    ctrl = uuvtrack.sim.Controller(sc, "dlismc")  # time-triggered: every live thruster, every sample
    plant = uuvtrack.sim.Plant(sc)
    assert ctrl.thrusters is not None and len(ctrl.thrusters["u_sent"]) == 8
    x = plant.initial_state
    T = sc.control_period
    for k in range(40):
        t = k * T
        if k == 20:
            assert ctrl.set_thruster_health(0, 0.0) is True
            at_fault = ctrl.thrusters["commands"]
        tau = ctrl.update(t, x[:6], x[6:], sc.reference(t))
        if k >= 20:
            th = ctrl.thrusters
            assert th["u_sent"][0] == 0.0 and th["u_computed"][0] == 0.0
            assert any(abs(u) > 0 for u in th["u_sent"][1:])
        x = plant.advance(t, (k + 1) * T, tau, x)
    commands = ctrl.thrusters["commands"]
    assert commands[0] == at_fault[0] == 20  # none after the fault
    assert ctrl.set_thruster_health(np.int64(0), np.float64(0)) is True  # numpy scalars taken
    assert commands[1:] == [40] * 7
    # A thruster at half its thrust keeps full rank; a second horizontal one dead does not
    # (surge, sway and yaw on two thrusters), and back in service it is full rank again.
    assert ctrl.set_thruster_health(4, 0.5) is True
    assert ctrl.set_thruster_health(1, 0.0) is False
    assert ctrl.set_thruster_health(1, 1.0) is True


@pytest.mark.parametrize("index, fraction, argument", [
    (-1, 0.0, "index"), (8, 0.0, "index"), (2**70, 0.0, "index"), (1.0, 0.0, "index"),
    (True, 0.0, "index"), (np.bool_(False), 0.0, "index"), ("0", 0.0, "index"),
    (None, 0.0, "index"),
    (0, -0.1, "fraction"), (0, 1.5, "fraction"), (0, math.nan, "fraction"),
    (0, math.inf, "fraction"), (0, "dead", "fraction"), (0, None, "fraction"),
])
def test_scenario_controller_thruster_fault_refusals(source_dir, index, fraction, argument):
    ctrl = uuvtrack.sim.Controller(str(source_dir / "scenarios/bluerov2_helix.yaml"))
    with pytest.raises(ValueError, match=rf"^sim.Controller.set_thruster_health: {argument}: "):
        ctrl.set_thruster_health(index, fraction)
    # Nothing was changed: a full-health thruster is still at full rank when set to 1.
    assert ctrl.set_thruster_health(0, 1.0) is True


def test_scenario_controller_thruster_fault_without_thrusters(source_dir):
    ctrl = uuvtrack.sim.Controller(str(source_dir / "scenarios/scenario1.yaml"))
    with pytest.raises(ValueError, match=r"index: the vehicle has no thrusters"):
        ctrl.set_thruster_health(0, 0.0)
