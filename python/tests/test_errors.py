"""Bad parameters and bad scenarios raise exceptions that name the field."""
import subprocess

import pytest

import uuvtrack
import uuvtrack.sim


@pytest.mark.parametrize("params,key,fragment", [
    ({"kind": "edlismc", "location": {"alpha9": 1}}, "location.alpha9", "unknown key"),
    ({"kind": "edlismc", "bogus": 1}, "bogus", "unknown key"),
    ({"kind": "edlismc", "location": {"alpha1": [1, 1, -1, 1, 1, 1]}}, "location.alpha1[2]",
     "must be > 0"),
    ({"kind": "edlismc", "trigger": {"sigma": 1.5}}, "trigger.sigma", "must be in [0, 1)"),
    ({"kind": "edlismc", "trigger": {"policy": {"kind": "sometimes"}}}, "trigger.policy.kind",
     "'sometimes' is not one of: static, dynamic, filtered, confirmed"),
    ({"kind": "edlismc", "trigger": {"policy": {"theta": 0}}}, "trigger.policy.theta",
     "must be > 0"),
    ({"kind": "pid", "kp": [1, 2, 3]}, "kp", "expected 6 values, got 3"),
    ({"kind": "pid", "ki": "high"}, "ki", "expected a number or a list of 6 numbers"),
    ({"kind": "pid", "trigger": {}}, "trigger", "unknown key"),  # pid has no gate
    ({"kind": "dlpid", "control_period": 0}, "control_period", "must be > 0"),
    ({"kind": "dlpid", "thrust_limit": float("inf")}, "thrust_limit", "must be finite"),
    ({"kind": "dlismc", "compensate_reaction_torque": 1}, "compensate_reaction_torque",
     "expected true or false"),
    ({"kind": "dlismc", "controller_model": {"zG": 5.0}}, "controller_model.zG",
     "M must be positive definite"),
    ({"kind": "dlismc", "controller_model": {"m0": -1}}, "controller_model.m0", "must be > 0"),
    ({"kind": "edlismc", "preset": "table3"}, "preset", "is not one of"),
    ({"kind": "lqr"}, "kind", "'lqr' is not one of: edlismc, dlismc, pid, dlpid"),
    ({}, "kind", "required key missing"),
])
def test_bad_params_name_the_field(params, key, fragment):
    with pytest.raises(uuvtrack.ParameterError) as info:
        uuvtrack.Controller(params)
    message = str(info.value)
    assert f"key '{key}'" in message, message
    assert fragment in message, message
    assert isinstance(info.value, ValueError)


def test_bad_model_params():
    with pytest.raises(uuvtrack.ParameterError, match=r"key 'dt1': must be >= 0"):
        uuvtrack.Model({"dt1": -3})
    with pytest.raises(uuvtrack.ParameterError, match=r"key 'added_mass.row1'"):
        uuvtrack.GeneralModel({"added_mass": {"row1": 1.0}})  # rows need six numbers
    with pytest.raises(uuvtrack.ParameterError, match=r"'nautilus' is not one of"):
        uuvtrack.GeneralModel("nautilus")


def read_cases(source_dir):
    rows = []
    for line in (source_dir / "tests/badinput/cases.tsv").read_text().splitlines():
        if line and not line.startswith("#"):
            file, lineno, key, fragment = line.split("\t")
            rows.append((file, int(lineno), key, fragment))
    return rows


def test_bad_scenario_files_same_message_as_uuvsim(source_dir, uuvsim):
    """Every file of tests/badinput: uuvtrack.sim.load raises ScenarioError with the message
    `uuvsim validate` prints (FILE:LINE: key 'KEY': ...), as tests/badinput/cases.tsv says."""
    cases = read_cases(source_dir)
    assert len(cases) > 50
    for file, lineno, key, fragment in cases:
        path = f"tests/badinput/{file}"
        with pytest.raises(uuvtrack.sim.ScenarioError) as info:
            uuvtrack.sim.load(str(source_dir / path))
        message = str(info.value)
        assert message.startswith(f"{source_dir / path}:{lineno}: key '{key}': "), message
        assert fragment in message, message
        cli = subprocess.run([uuvsim, "validate", path], cwd=source_dir, capture_output=True,
                             text=True)
        assert cli.returncode == 2, file
        relative = message.replace(f"{source_dir}/", "", 1)
        assert relative in cli.stderr, (file, relative, cli.stderr)


def test_bad_scenario_dict(source_dir):
    d = uuvtrack.sim.load(str(source_dir / "scenarios/scenario1.yaml")).to_dict()
    d["controllers"]["edlismc"]["location"]["alpha1"] = -1
    expected = r"^<dict>:\d+: key 'controllers.edlismc.location.alpha1': must be > 0"
    with pytest.raises(uuvtrack.sim.ScenarioError, match=expected):
        uuvtrack.sim.run(d, "edlismc")
    d = uuvtrack.sim.load(str(source_dir / "scenarios/scenario1.yaml")).to_dict()
    d["solver"]["method"] = "euler"
    with pytest.raises(uuvtrack.sim.ScenarioError, match=r"key 'solver.method': 'euler' is not"):
        uuvtrack.sim.load(d)
    with pytest.raises(uuvtrack.sim.ScenarioError, match=r"nowhere.yaml:1: key '\(document\)'"):
        uuvtrack.sim.load("nowhere.yaml")
    with pytest.raises(uuvtrack.ParameterError, match=r"key 'controller'|key 'kind'"):
        uuvtrack.sim.run(str(source_dir / "scenarios/scenario1.yaml"), "lqr")
