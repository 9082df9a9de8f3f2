"""Scenarios and the simulation against `puma sim`: the same summary.json, the same trace.csv
(our columns printed as it prints them, %.9g), the same error messages."""

import csv
import json

import numpy as np
import pytest

import puma560


def short(source_dir, name="planar_dnl_case1.json", end_time_s=0.25):
    d = puma560.load_scenario(source_dir / "scenarios" / name).to_dict()
    d["simulation"]["end_time_s"] = end_time_s
    return d


def csv_number(x):
    # lib/puma560/output/number_format: 9 significant digits, -0 printed as 0.
    return format(0.0 if x == 0 else x, ".9g")


@pytest.mark.parametrize("name", ["planar_dnl_case1.json", "sphere_passive_case1.json"])
def test_simulation_matches_puma_sim_to_the_last_bit(source_dir, puma_cli, tmp_path, name):
    d = short(source_dir, name)
    path = tmp_path / "scenario.json"
    path.write_text(json.dumps(d))
    puma_cli("sim", path, "--out", tmp_path / "out", "--quiet")
    run = puma560.simulate(puma560.load_scenario(path))
    assert run.status == "completed"
    assert run.summary == json.loads((tmp_path / "out" / "summary.json").read_text())
    with open(tmp_path / "out" / "trace.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == puma560.TRACE_COLUMNS == list(run.trace)
    assert len(rows) - 1 == len(run.trace["t_s"]) > 100
    for k, name in enumerate(rows[0]):
        column = run.trace[name]
        assert column.dtype == np.float64
        assert [csv_number(x) for x in column] == [r[k] for r in rows[1:]], name


def test_a_scenario_from_a_dict_is_the_file(source_dir):
    s = puma560.load_scenario(source_dir / "scenarios" / "planar_dnl_case1.json")
    again = puma560.Scenario.from_dict(s.to_dict())
    assert again.to_json() == s.to_json()
    assert s.name == "planar_dnl_case1" and s.origin.endswith("planar_dnl_case1.json")


def test_force_gain_edited_in_the_dict_changes_the_contact_phase_only(source_dir):
    d = short_contact(source_dir, K_f=100.0, k_e_N_m=2000.0)
    base = puma560.simulate(puma560.Scenario.from_dict(d))
    d["controller"]["gains"]["K_f"] = 4 * d["controller"]["gains"]["K_f"]
    stiffer = puma560.simulate(puma560.Scenario.from_dict(d))
    assert base.status == stiffer.status == "completed"
    t = base.trace["t_s"]
    free = base.trace["mode"] == 0
    assert free.any() and (~free).any()
    np.testing.assert_array_equal(base.trace["q2_rad"][free], stiffer.trace["q2_rad"][free])
    assert not np.array_equal(base.trace["F_measured_N"][~free], stiffer.trace["F_measured_N"][~free])
    assert t[-1] == 0.6


def test_default_scenario_is_the_library_default(source_dir):
    s = puma560.Scenario.default("sphere", "passive_pid")
    d = s.to_dict()
    assert d["task"]["kind"] == "sphere" and d["controller"]["type"] == "passive_pid"
    with pytest.raises(ValueError, match="task must be 'planar' or 'sphere'"):
        puma560.Scenario.default("cube")


def cli_error(puma_cli, path):
    r = puma_cli("sim", path, check=False)
    assert r.returncode == 2
    return r.stderr


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda d: d["controller"]["gains"]["Kp"].__setitem__(2, -1.0), "controller.gains.Kp[2]"),
        (lambda d: d["simulation"].__setitem__("step_s", "fast"), "simulation.step_s"),
        (lambda d: d["environment"].__setitem__("colour", "red"), "environment.colour"),
        (lambda d: d.pop("task"), "task"),
    ],
)
def test_errors_are_the_messages_of_puma_sim(source_dir, puma_cli, tmp_path, edit, key):
    d = short(source_dir)
    edit(d)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    with pytest.raises(puma560.ScenarioError) as from_file:
        puma560.load_scenario(path)
    message = str(from_file.value)
    assert key in message and str(path) in message
    assert message in cli_error(puma_cli, path)
    # The same message from a dict, with the dict's origin instead of the file.
    with pytest.raises(puma560.ScenarioError) as from_dict:
        puma560.Scenario.from_dict(d, origin=str(path))
    assert str(from_dict.value) == message


def test_missing_file_and_nan_in_a_dict(source_dir, tmp_path):
    with pytest.raises(puma560.ScenarioError, match="no_such.json"):
        puma560.load_scenario(tmp_path / "no_such.json")
    d = short(source_dir)
    d["simulation"]["step_s"] = float("nan")
    with pytest.raises(puma560.ScenarioError,
                       match="<dict>: key 'simulation.step_s': nan is not a finite number"):
        puma560.Scenario.from_dict(d)
    assert issubclass(puma560.ScenarioError, ValueError)


def test_simulate_many_is_simulate_of_each(source_dir):
    d = short(source_dir, end_time_s=0.05)
    scenarios = []
    for k_f in (50.0, 100.0, 200.0):
        d["controller"]["gains"]["K_f"] = k_f
        scenarios.append(puma560.Scenario.from_dict(d))
    many = puma560.simulate_many(scenarios, threads=2)
    for s, r in zip(scenarios, many):
        one = puma560.simulate(s)
        assert r.summary == one.summary
        for name in puma560.TRACE_COLUMNS:
            np.testing.assert_array_equal(r.trace[name], one.trace[name])


def short_contact(source_dir, K_f, k_e_N_m, contact="unilateral", end_time_s=0.6):
    """The planar DNL case 1 with contact from t = 0.4 s (a 2 cm semicircle, clock entry)."""
    d = short(source_dir, end_time_s=end_time_s)
    d["task"].update(radius_m=0.02, free_duration_s=0.4, free_acceleration_time_s=0.1,
                     sliding_duration_s=1.0, sliding_acceleration_time_s=0.25, sliding_end_r_m=-0.02)
    d["controller"]["contact_entry"] = {"rule": "clock", "force_ramp_s": 0.05}
    d["controller"]["gains"]["K_f"] = K_f
    d["simulation"]["controller_sample_period_s"] = 1e-3
    d["environment"].update(standoff_m=0.0, contact=contact)
    d["environment"]["k_e"]["initial_N_m"] = k_e_N_m
    return d


def test_a_diverging_run_is_a_result_with_the_summary_of_puma_sim(source_dir, puma_cli, tmp_path):
    d = short_contact(source_dir, K_f=400.0, k_e_N_m=2e5, contact="bilateral")
    path = tmp_path / "diverging.json"
    path.write_text(json.dumps(d))
    r = puma_cli("sim", path, "--out", tmp_path / "out", "--quiet", check=False)
    assert r.returncode == 1  # diverged
    run = puma560.simulate(puma560.load_scenario(path))
    assert run.status == "diverged" and run.summary["simulation"]["message"]
    assert run.summary == json.loads((tmp_path / "out" / "summary.json").read_text())
    assert np.all(np.isfinite(np.array(list(run.trace.values()))))  # never a NaN trace


def test_an_unreachable_task_raises_the_message_of_puma_sim(source_dir, puma_cli, tmp_path):
    d = short(source_dir)
    d["task"]["centre_x_m"] = 1.5
    path = tmp_path / "far.json"
    path.write_text(json.dumps(d))
    s = puma560.load_scenario(path)
    with pytest.raises(puma560.ScenarioError, match="not reachable") as e:
        puma560.simulate(s)
    assert str(e.value) in cli_error(puma_cli, path)
    with pytest.raises(puma560.ScenarioError, match="not reachable"):
        puma560.simulate_many([s, s], threads=2)
