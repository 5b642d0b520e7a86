"""uuvtrack.Controller on a scenario's own vehicle: Scenario.controller_params(kind) of a
general-model scenario carries that vehicle (general model, thrusters), and
uuvtrack.Controller(dict) builds it through the simulator's builder (sim::makeController),
so it is uuvtrack.sim.Controller(scenario, kind) command for command. And uuvtrack.sim.run
on a scenario with an `estimator:` section is `uuvsim run` on it."""
import json
import math
import subprocess
import warnings

import numpy as np
import pytest

import uuvtrack
import uuvtrack.sim

from test_sim import compare, split_unit

KINDS = ["edlismc", "dlismc", "pid", "dlpid"]
HELIX = "scenarios/bluerov2_helix.yaml"
NAV = "scenarios/bluerov2_helix_nav.yaml"
# |cos theta| below cos(80 deg): the simulator's warning band around the Euler singularity
# (sim::kCosThetaWarning, src/run/run.hpp).
COS_THETA_WARNING = math.cos(math.radians(80))


@pytest.fixture(scope="module")
def helix(source_dir):
    return uuvtrack.sim.load(str(source_dir / HELIX))


@pytest.mark.parametrize("kind", KINDS)
def test_params_carry_the_scenario_vehicle(helix, kind):
    """The dict holds the vehicle under the scenario file's own keys, with the values the
    scenario has (its to_dict()), and no warning: the dict is that vehicle's controller."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        p = helix.controller_params(kind)
    doc = helix.to_dict()
    assert p["kind"] == kind and p["vehicle_model"] == "general"
    assert p["controller_model"] == doc["controller_model"]
    assert p["thrusters"] == doc["thrusters"] and p["thrusters"]["count"] == 8
    assert p["control_period"] == doc["control_period"]
    assert p["thrust_limit"] == doc["thrust_limit"]
    own = {k: v for k, v in p.items()
           if k not in ("kind", "vehicle_model", "controller_model", "thrusters",
                        "control_period", "thrust_limit")}
    assert own == doc["controllers"][kind]
    # Read back: the same dict, from check_params and from the controller it builds.
    assert uuvtrack.check_params(p) == p
    ctrl = uuvtrack.Controller(p)
    assert ctrl.params == p and ctrl.kind == kind and ctrl.vehicle_model == "general"
    assert "vehicle_model='general' thrusters=8" in repr(ctrl)


def drive(controllers, sc, samples, seed=1):
    """Steps every controller on the same inputs: the plant's state under the first one's
    command, with a small seeded perturbation of the measurement (so that the gate and the
    integrators see varied inputs), and the scenario's reference. Returns the commands, one
    (samples, 6) array per controller, and their statuses and thruster states at the end."""
    rng = np.random.default_rng(seed)
    plant = uuvtrack.sim.Plant(sc)
    x = plant.initial_state
    T = sc.control_period
    out = [[] for _ in controllers]
    for k in range(samples):
        t = k * T
        eta = x[:6] + rng.normal(0, 1e-3, 6)
        nu = x[6:] + rng.normal(0, 1e-3, 6)
        ref = sc.reference(t)
        for c, o in zip(controllers, out):
            o.append(c.update(t, eta, nu, ref))
        x = plant.advance(t, (k + 1) * T, out[0][-1], x)
    return [np.array(o) for o in out]


@pytest.mark.parametrize("kind", KINDS)
def test_round_trip_is_the_simulators_controller(helix, kind):
    """Controller(sc.controller_params(kind)) and sim.Controller(sc, kind) give bit-identical
    commands, statuses and thruster states over 15 s of the BlueROV2 helix, and after reset()
    the same commands again from a fresh start."""
    ours = uuvtrack.Controller(helix.controller_params(kind))
    sims = uuvtrack.sim.Controller(helix, kind)
    a, b = drive([ours, sims], helix, 150)
    assert np.abs(b).max() > 1.0  # the thrust is not trivially zero
    assert np.array_equal(a, b)
    for sa, sb in ((ours.thrusters, sims.thrusters), (ours.status, sims.status)):
        assert list(sa) == list(sb)
        for key in sa:
            assert np.array_equal(np.asarray(sa[key]), np.asarray(sb[key])), key
    ours.reset()
    fresh = uuvtrack.sim.Controller(helix, kind)
    again, first = drive([ours, fresh], helix, 30, seed=2)
    assert np.array_equal(again, first)


def test_round_trip_without_thrusters(helix):
    """A general vehicle without thrusters (the dict without `thrusters`): the ISMC kinds
    with the general model in the speed loop, as sim.Controller builds them."""
    d = helix.to_dict()
    del d["thrusters"]
    sc = uuvtrack.sim.load(d)
    p = sc.controller_params("edlismc")
    assert "thrusters" not in p and p["vehicle_model"] == "general"
    ours = uuvtrack.Controller(p)
    assert ours.thrusters is None
    a, b = drive([ours, uuvtrack.sim.Controller(sc, "edlismc")], sc, 100)
    assert np.array_equal(a, b)


def fly_helix(helix, params):
    """The helix closed in Python: Controller(params) on sim.Plant for the whole duration.
    Returns the time the controller's gimbal-lock guard acted or the plant failed (None when
    neither did), the smallest |cos theta| and the largest position error of the last 20 s."""
    ctrl = uuvtrack.Controller(params)
    plant = uuvtrack.sim.Plant(helix)
    x = plant.initial_state
    T = helix.control_period
    worst_cos, final_error = 1.0, 0.0
    for k in range(helix.samples):
        t = k * T
        tau = ctrl.update(t, x[:6], x[6:], helix.reference(t))
        if ctrl.status["near_gimbal_lock"]:
            return t, worst_cos, final_error
        worst_cos = min(worst_cos, abs(math.cos(x[4])))
        if t >= helix.duration - 20:
            e = x[:3] - helix.reference(t).eta_d[:3]
            final_error = max(final_error, np.abs(e).max())
        try:
            x = plant.advance(t, (k + 1) * T, tau, x)
        except RuntimeError:  # the plant's own guard on |cos theta|
            return t, worst_cos, final_error
    return None, worst_cos, final_error


def test_closed_loop_helix_stays_off_the_gimbal_lock_guard(helix):
    """The BlueROV2 Heavy's helix closed in Python with Controller(controller_params): the
    whole 100 s, the pitch never near the singularity, and the vehicle on its path at the
    end: within the scenario's own claim on the position error over the last 20 s. The same
    gains on the paper's vehicle model (the dict without its vehicle, what
    controller_params gave before) do not get through: the check is not vacuous."""
    params = helix.controller_params("edlismc")
    failed, worst_cos, final_error = fly_helix(helix, params)
    assert failed is None, f"guard at t = {failed:.1f} s"
    assert worst_cos > COS_THETA_WARNING
    assert final_error <= helix.to_dict()["claims"]["position_m"]
    paper = {k: v for k, v in params.items()
             if k not in ("vehicle_model", "controller_model", "thrusters")}
    failed, _, _ = fly_helix(helix, paper)
    assert failed is not None


def test_sim_run_takes_the_dict_and_the_controller(source_dir, helix):
    """sim.run with the dict, or with the controller built from it, is sim.run with the
    kind's name: the same parameters, so the same run."""
    path = str(source_dir / HELIX)
    base = uuvtrack.sim.run(path, "edlismc").summary
    p = helix.controller_params("edlismc")
    for controller in (p, uuvtrack.Controller(p)):
        s = uuvtrack.sim.run(path, controller).summary
        assert s["triggers"] == base["triggers"]
        assert s["thrusters"]["triggers"] == base["thrusters"]["triggers"]
        assert s["errors"] == base["errors"]
    # The dict's thresholds are used: a looser per-thruster gate sends fewer commands.
    looser = dict(p, thrusters=dict(p["thrusters"], sigma=0.2))
    s = uuvtrack.sim.run(path, looser).summary
    assert sum(s["thrusters"]["triggers"]) < sum(base["thrusters"]["triggers"])
    # A general vehicle's dict on the paper vehicle is refused.
    with pytest.raises(uuvtrack.ParameterError, match="vehicle_model"):
        uuvtrack.sim.run(str(source_dir / "scenarios/scenario1.yaml"), p)


@pytest.mark.parametrize("edit, message", [
    (lambda p: p["location"].update(alpha1=[1, 1, -1, 1, 1, 1]),
     r"^params: key 'location.alpha1\[2\]': must be > 0"),
    (lambda p: p.update(shiny=1), r"^params: key 'shiny': unknown key"),
    (lambda p: p["controller_model"].update(m=-1), r"^params: key 'controller_model.m': "),
    (lambda p: p["thrusters"].update(count=7), r"^params: key 'thrusters.list': "),
    (lambda p: p["thrusters"]["list"][0].update(dx=0, dy=0, dz=0),
     r"^params: key 'thrusters.*list\[0\].*': "),
    (lambda p: p.pop("controller_model"),
     r"^params: key 'controller_model': required key missing"),
    (lambda p: p.update(control_period=-0.1), r"^params: key 'control_period': "),
    (lambda p: p.update(trigger={"sigma": 0.1}), r"^params: key 'trigger.sigma': "),
])
def test_bad_vehicle_dicts_name_the_key(helix, edit, message):
    """A bad entry of a general vehicle's dict raises ParameterError naming the dict's own
    key (the scenario reader's message, without the line of a document the user never saw)."""
    p = helix.controller_params("edlismc")
    edit(p)
    with pytest.raises(uuvtrack.ParameterError, match=message):
        uuvtrack.Controller(p)


def test_general_controller_refuses_a_time_off_the_grid(helix):
    ctrl = uuvtrack.Controller(helix.controller_params("dlismc"))
    x = np.zeros(6)
    ref = helix.reference(0.0)
    ctrl.update(0.0, x, x, ref)
    with pytest.raises(ValueError, match="not one control period"):
        ctrl.update(0.05, x, x, ref)
    ctrl.update(0.1, x, x, ref)
    with pytest.raises(ValueError, match=r"^Controller.set_thruster_health: index: must be in"):
        ctrl.set_thruster_health(8, 0.0)
    assert ctrl.set_thruster_health(0, 0.0) is True


def test_paper_dicts_are_unchanged(source_dir):
    """A paper-model scenario's dict has no vehicle_model key and builds the six-channel
    controller, as before; it has no thrusters."""
    sc = uuvtrack.sim.load(str(source_dir / "scenarios/scenario1.yaml"))
    p = sc.controller_params("edlismc")
    assert "vehicle_model" not in p and "thrusters" not in p
    ctrl = uuvtrack.Controller(p)
    assert ctrl.vehicle_model == "paper" and ctrl.thrusters is None
    assert repr(ctrl) == "<uuvtrack.Controller kind='edlismc' control_period=0.1 s " \
                         "thrust_limit=200 N>"
    with pytest.raises(ValueError, match="no thrusters"):
        ctrl.set_thruster_health(0, 0.0)
    # vehicle_model "paper" may be said; another name is refused at that key.
    said = uuvtrack.Controller(dict(p, vehicle_model="paper"))
    assert said.params == ctrl.params
    with pytest.raises(uuvtrack.ParameterError,
                       match=r"^params: key 'vehicle_model': 'fossen' is not one of"):
        uuvtrack.Controller(dict(p, vehicle_model="fossen"))


def test_estimator_run_equals_uuvsim_run(source_dir, uuvsim, tmp_path):
    """sim.run on a scenario with an `estimator:` section runs its navigation (sensors at
    their rates, the filter) through runScenario as `uuvsim run` does: the same summary.json
    and the same timeseries.csv columns and values. The estimator acts: the controller's
    commands differ from those of the same scenario on the true state."""
    subprocess.run([uuvsim, "run", NAV, "-c", "edlismc", "--out", str(tmp_path)],
                   cwd=source_dir, check=True, capture_output=True)
    folder = tmp_path / "bluerov2_helix_nav" / "edlismc"
    with open(folder / "summary.json") as f:
        expected = json.load(f)
    result = uuvtrack.sim.run(str(source_dir / NAV), "edlismc")
    compare(expected, result.summary)
    assert result.summary["errors"] == expected["errors"]
    header = (folder / "timeseries.csv").read_text().splitlines()[0].split(",")
    ts = result.timeseries
    assert list(ts) == [split_unit(h)[0] for h in header]
    data = np.loadtxt(folder / "timeseries.csv", delimiter=",", skiprows=1)
    for i, name in enumerate(ts):
        np.testing.assert_allclose(ts[name], data[:, i], rtol=1e-9, atol=1e-9, err_msg=name)
    truth = uuvtrack.sim.run(str(source_dir / HELIX), "edlismc").timeseries
    assert not np.array_equal(ts["sent_u"], truth["sent_u"])
