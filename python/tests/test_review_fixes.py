"""The findings of the adversarial review of the module (issue 21), one test each: bad bytes in
messages, NUL bytes in paths, the model folder of an edited dict, simulate_many's errors, the
regressor and the model's options, early checks of controller, tool length and argument types,
numpy values in scenario dicts, errors that are not conversion errors."""

import json
import os
import re
import subprocess

import numpy as np
import pytest

import puma560
from conftest import MODEL_FILE, SOURCE_DIR
from kdl_oracle import KdlPuma


def short(source_dir, end_time_s=0.05):
    d = puma560.load_scenario(source_dir / "scenarios" / "planar_dnl_case1.json").to_dict()
    d["simulation"]["end_time_s"] = end_time_s
    return d


# 1. Bytes that are not UTF-8 in a file or a path: the message, with those bytes escaped.
def test_invalid_utf8_in_a_scenario_file_gives_the_message_of_puma_sim(tmp_path):
    path = tmp_path / "u.json"
    path.write_bytes(b'{"name":"\xff"}')
    with pytest.raises(puma560.ScenarioError) as e:
        puma560.load_scenario(path)
    message = str(e.value)
    assert message.startswith(f"{path}: not valid JSON: ") and "ill-formed UTF-8" in message
    assert message.endswith("last read: '\"\\xff'")
    # puma sim prints the same text, the byte raw where the module writes \xff.
    program = os.environ.get("PUMA_CLI", str(SOURCE_DIR / "build" / "bin" / "puma"))
    r = subprocess.run([program, "sim", str(path)], capture_output=True)
    assert r.returncode == 2
    assert r.stderr.decode(errors="backslashreplace") == f"puma sim: invalid scenario: {message}\n"


def test_invalid_utf8_in_a_model_file_or_path_is_named(tmp_path):
    path = tmp_path / "m.json"
    path.write_bytes(b'{"format":"\xff"}')
    with pytest.raises(puma560.ModelError, match=r"m\.json: not valid JSON: .*ill-formed UTF-8"):
        puma560.Model.load(path)
    missing = bytes(tmp_path) + b"/\xff.json"
    with pytest.raises(puma560.ModelError, match=r"\\xff\.json: cannot open the model data file"):
        puma560.Model.load(missing)
    with pytest.raises(puma560.ScenarioError, match=r"\\xff\.json: cannot open the scenario file"):
        puma560.load_scenario(missing)


# 2. A NUL byte would cut the name: another file would be read.
def test_a_nul_byte_in_a_path_is_refused(source_dir):
    real = str(source_dir / "scenarios" / "planar_dnl_case1.json")
    for load in (puma560.load_scenario, puma560.Model.load):
        with pytest.raises(ValueError, match="path: embedded null byte"):
            load(real + "\0.txt")
        with pytest.raises(ValueError, match="path: embedded null byte"):
            load(real.encode() + b"\0.txt")


# 3. to_dict() -> from_dict() keeps the model file the scenario names.
def test_a_dict_of_a_scenario_keeps_its_relative_model_file(source_dir, tmp_path, monkeypatch):
    sub = tmp_path / "sub"
    sub.mkdir()
    model = json.loads(MODEL_FILE.read_text())
    model["gravity_m_s2"] = 9.0  # a model distinguishable from the embedded one
    (sub / "mymodel.json").write_text(json.dumps(model))
    d = short(source_dir)
    d["model"] = "mymodel.json"
    (sub / "s.json").write_text(json.dumps(d))
    other = tmp_path / "elsewhere"
    other.mkdir()
    monkeypatch.chdir(other)  # a relative path would now be looked for here
    s = puma560.load_scenario(sub / "s.json")
    assert json.loads(s.to_json())["model"] == "mymodel.json"  # the file's text is kept
    d2 = s.to_dict()
    assert d2["model"] == str(sub / "mymodel.json")
    again = puma560.simulate(puma560.Scenario.from_dict(d2))
    first = puma560.simulate(s)
    assert again.status == "completed"
    assert again.summary == first.summary
    # base_dir= takes a relative model path of a hand-written dict from that folder.
    from_base = puma560.simulate(puma560.Scenario.from_dict(d, base_dir=sub))
    assert from_base.summary == first.summary
    with pytest.raises(puma560.ModelError, match="key 'model': mymodel.json: cannot open"):
        puma560.simulate(puma560.Scenario.from_dict(d))


# 4. simulate_many names the scenario that cannot run.
def test_simulate_many_names_the_index_and_name_of_a_scenario_that_cannot_run(source_dir):
    d = short(source_dir)
    good = puma560.Scenario.from_dict(d)
    d["task"]["centre_x_m"] = 5.0
    d["name"] = "far_away"
    bad = puma560.Scenario.from_dict(d)
    with pytest.raises(puma560.ScenarioError,
                       match=r"^scenarios\[1\] \('far_away'\): <dict>: .*not reachable"):
        puma560.simulate_many([good, bad, good], threads=2)


# 5. Y @ parameters() is the model's inverse dynamics, for its motor_inertia either way.
@pytest.mark.parametrize("motor_inertia", [True, False])
def test_regressor_follows_the_motor_inertia_option(model, rng, motor_inertia):
    m = model.with_options(tool_length_m=0.1, friction=False, motor_inertia=motor_inertia)
    kdl = KdlPuma(MODEL_FILE, 0.1, rotor_inertia=motor_inertia)
    q = rng.uniform(-2, 2, (5, 6))
    qd, qdd = rng.uniform(-2, 2, (5, 6)), rng.uniform(-5, 5, (5, 6))
    Y, chi = m.regressor(q, qd, qdd), m.parameters()
    ia = chi[10::11]
    assert np.all(ia > 0) if motor_inertia else np.all(ia == 0)
    for i in range(5):
        np.testing.assert_allclose(Y[i] @ chi, kdl.inverse_dynamics(q[i], qd[i], qdd[i]),
                                   rtol=0, atol=1e-10)
        np.testing.assert_allclose(Y[i] @ chi, m.inverse_dynamics(q[i], qd[i], qdd[i]),
                                   rtol=0, atol=1e-10)


@pytest.mark.parametrize("motor_inertia", [True, False])
def test_regressor_refuses_a_model_with_friction(model, motor_inertia):
    m = model.with_options(friction=True, motor_inertia=motor_inertia)
    with pytest.raises(ValueError, match=r"regressor: the model's friction is on.*friction=False"):
        m.regressor([0.1] * 6, [1.0] * 6, [0.0] * 6)


# 6. An unknown controller is refused when the scenario is made, like an unknown task.
def test_default_scenario_refuses_an_unknown_controller():
    with pytest.raises(ValueError, match="controller must be 'dnl_pid' or 'passive_pid', got 'foo'"):
        puma560.Scenario.default("planar", "foo")
    assert puma560.Scenario.default("sphere", "passive_pid").name == "sphere_passive_pid_default"


# 7. The tool length has the range of `puma --tool`.
def test_tool_length_has_the_range_of_puma_tool(model, puma_cli):
    for bad, message in [(5.5, r"expected a length in \[-5, 5\] m, got 5.5"),
                         (-100.0, r"got -100.0"), (1e300, r"got 1e\+300"),
                         (float("nan"), "nan is not a finite number"),
                         (float("inf"), "inf is not a finite number")]:
        with pytest.raises(ValueError, match=r"^tool_length_m: .*" + message):
            model.with_options(tool_length_m=bad)
    assert "[-5, 5] m" in puma_cli("fk", "--q", "0,0,0,0,0,0", "--tool", "5.5", check=False).stderr
    for ok in (-5.0, 5.0, 0.25):
        assert model.with_options(tool_length_m=ok).tool_length_m == ok


# 8. simulate() of something that is not a Scenario.
@pytest.mark.parametrize("arg", ["scenarios/planar_dnl_case1.json", {"name": "x"}, None])
def test_simulate_takes_a_scenario_only(arg):
    with pytest.raises(TypeError, match=r"simulate\(\) takes a Scenario .*got "):
        puma560.simulate(arg)
    with pytest.raises(TypeError, match=r"simulate_many\(\): scenarios\[1\] takes a Scenario"):
        puma560.simulate_many([puma560.Scenario.default(), arg])
    with pytest.raises(TypeError, match="Scenario.from_dict"):
        puma560.Scenario(arg)


# 9. numpy values in a dict, and a NaN named by its key.
def test_numpy_values_in_a_scenario_dict_are_their_numbers(source_dir):
    d = short(source_dir)
    gains = d["controller"]["gains"]
    plain = puma560.Scenario.from_dict(d).to_dict()
    gains["K_f"] = np.arange(0, 300, 100)[1]  # np.int64
    gains["K_fv"] = np.float32(gains["K_fv"])
    gains["Kp"] = np.array(gains["Kp"])
    d["controller"]["friction_compensation"] = np.bool_(d["controller"]["friction_compensation"])
    assert puma560.Scenario.from_dict(d).to_dict() == plain | {
        "controller": plain["controller"] | {"gains": plain["controller"]["gains"] | {"K_f": 100}}}


@pytest.mark.parametrize("value", [float("nan"), np.float32("inf"), np.array([1.0, np.nan, 2.0])])
def test_a_non_finite_number_in_a_dict_names_its_key(source_dir, value):
    d = short(source_dir)
    d["controller"]["gains"]["Kp"] = value
    key = re.escape("controller.gains.Kp[1]" if np.ndim(value) else "controller.gains.Kp")
    with pytest.raises(puma560.ScenarioError, match=rf"^<dict>: key '{key}': .* is not a finite"):
        puma560.Scenario.from_dict(d)


# 10. Only conversion errors are "not an array of real numbers".
def test_errors_other_than_conversion_pass_unchanged(model):
    class Boom:
        def __array__(self, *args, **kwargs):
            raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        model.fk(Boom())
    with pytest.raises(MemoryError):
        model.fk(np.broadcast_to(np.zeros(6), (10**10, 6)))  # a float64 copy of 447 GiB
    with pytest.raises(TypeError, match="cannot be converted"):
        model.fk([[0] * 6, [0] * 5])


# Review item 8: a pose of a batch that the solver refuses is named by its index.
def test_a_non_orthonormal_pose_of_a_batch_is_named(model):
    T = model.fk([0.1, -0.5, 1.0, 0.2, 0.4, 0.3])
    bad = T.copy()
    bad[0, 0] += 1e-6
    with pytest.raises(ValueError, match=r"^T\[2\]: pose rotation is not orthonormal"):
        model.ik(np.stack([T, T, bad, T]))
    with pytest.raises(ValueError, match=r"^pose rotation is not orthonormal"):
        model.ik(bad)  # one pose: no index
