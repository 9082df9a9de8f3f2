"""The inverse kinematics against the `puma ik --json` output (the same library call, so the
same numbers to the last bit, statuses, labels and flags), and against forward kinematics."""

import json

import numpy as np
import pytest

import puma560
from conftest import random_configurations


def pose_args(T):
    return ["--pose", " ".join(repr(float(x)) for x in np.asarray(T)[:3].ravel())]


def assert_same_as_cli(result, cli):
    assert result.status == cli["status"]
    assert result.singularities == cli["singularities"]
    assert result.rejected_by_limits == cli["rejected_by_limits"]
    assert len(result.solutions) == len(cli["solutions"])
    for s, c in zip(result.solutions, cli["solutions"]):
        assert s.branch == c["config"]
        assert s.flags == c["flags"]
        np.testing.assert_array_equal(s.q, c["q"])
        assert s.residual == c["residual"]
        assert s.position_error_m == c["position_error"]
        assert s.rotation_error_rad == c["rotation_error"]


def test_eight_solutions_each_reproducing_the_pose(model, rng):
    for q in random_configurations(rng, 20, model):
        T = model.fk(q)
        r = model.ik(T)
        assert r.status == "regular" and len(r.solutions) == 8
        assert len({s.branch for s in r.solutions}) == 8
        for s in r.solutions:
            np.testing.assert_allclose(model.fk(s.q), T, atol=1e-9)
            assert 0 <= s.residual < 1e-9


def test_ik_matches_the_cli(model, puma_cli, rng):
    robot = model.with_options(tool_length_m=0.1)
    for q in random_configurations(rng, 3, model):
        T = robot.fk(q)
        cli = json.loads(puma_cli("ik", *pose_args(T), "--tool", "0.1", "--json").stdout)
        assert_same_as_cli(robot.ik(T), cli)
        seed = q + 0.01
        cli = json.loads(puma_cli("ik", *pose_args(T), "--tool", "0.1", "--limits", "--seed",
                                  " ".join(repr(float(x)) for x in seed), "--seed-metric", "linf",
                                  "--json").stdout)
        assert_same_as_cli(robot.ik(T, limits=True, seed=seed, seed_metric="linf"), cli)


@pytest.mark.parametrize(
    "T, status",
    [
        (None, "singular"),  # qz: sin(theta5) = 0, a wrist singularity
        (np.array([[1, 0, 0, 2.0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]]), "unreachable_elbow"),
        (np.array([[1, 0, 0, 0.0], [0, 1, 0, 0.01], [0, 0, 1, 0.5], [0, 0, 0, 1]]), "unreachable_shoulder"),
    ],
)
def test_special_statuses_match_the_cli_and_carry_no_nan(model, puma_cli, T, status):
    if T is None:
        T = model.fk(puma560.qz())
    r = model.ik(T)
    assert r.status == status
    assert_same_as_cli(r, json.loads(puma_cli("ik", *pose_args(T), "--json").stdout))
    for s in r.solutions:
        assert np.all(np.isfinite(s.q))
    if status == "singular":
        assert "wrist" in r.singularities and r.infinitely_many
    else:
        assert len(r) == 0


def test_limits_outside_every_solution(model, puma_cli):
    # q6 inside its own limits but q5 beyond its range: no alias of any solution fits.
    q = np.array([0.3, -0.6, 1.0, 0.2, 0.5, 0.1])
    T = model.fk(q)
    r = model.ik(T, limits=True)
    assert r.status in puma560.IK_STATUSES
    assert_same_as_cli(r, json.loads(puma_cli("ik", *pose_args(T), "--limits", "--json").stdout))
    for s in r.solutions:
        assert "within_limits" in s.flags
        assert np.all(s.q >= model.lower_limits_rad - 1e-12) and np.all(s.q <= model.upper_limits_rad + 1e-12)


def test_batch_ik_is_the_single_ik_of_each_pose(model, rng):
    Q = random_configurations(rng, 40, model)
    T = model.fk(Q)
    T[5, :3, 3] = [2.0, 0, 0.5]  # unreachable
    T[6] = model.fk(puma560.qz())  # singular
    b = model.ik(T, seed=Q)
    assert b.q.shape == (40, 8, 6) and b.residual.shape == (40, 8) and b.status.shape == (40,)
    assert not np.any(np.isnan(b.q)) and not np.any(np.isnan(b.residual))
    for i in range(40):
        r = model.ik(T[i], seed=Q[i])
        assert b.status[i] == r.status and b.count[i] == len(r.solutions)
        assert puma560.IK_STATUSES[b.status_code[i]] == r.status
        assert list(b.valid[i]) == [k < len(r) for k in range(8)]
        for k, s in enumerate(r.solutions):
            np.testing.assert_array_equal(b.q[i, k], s.q)
            assert b.branch[i, k] == s.branch and b.residual[i, k] == s.residual
            assert [n for bit, n in enumerate(puma560.IK_FLAG_NAMES) if b.flags[i, k] >> bit & 1] == s.flags
        assert all(b.branch[i, len(r):] == "")
    assert b.status[5] == "unreachable_elbow" and b.count[5] == 0
    assert b.status[6] == "singular" and b.singularities[6] & puma560.SINGULAR_WRIST
    # With the seed, the first solution is the configuration itself.
    np.testing.assert_allclose(b.q[0, 0], Q[0], atol=1e-9)
