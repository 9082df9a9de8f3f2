"""Forward kinematics and the Jacobian against PyKDL, one configuration and batches."""

import numpy as np
import pytest

import puma560
from conftest import MODEL_FILE, random_configurations
from kdl_oracle import KdlPuma


@pytest.mark.parametrize("tool_length_m", [0.0, 0.1])
@pytest.mark.parametrize("function, shape", [("fk", (4, 4)), ("jacobian", (6, 6))])
def test_fk_and_jacobian_match_kdl_at_random_configurations(model, rng, tool_length_m, function, shape):
    robot = model.with_options(tool_length_m=tool_length_m)
    kdl = KdlPuma(MODEL_FILE, tool_length_m)
    for q in random_configurations(rng, 50, model):
        value = getattr(robot, function)(q)
        assert value.shape == shape and value.dtype == np.float64
        np.testing.assert_allclose(value, getattr(kdl, function)(q), rtol=0, atol=1e-12)


def test_fk_at_qz_is_the_spec_pose(model):
    # SPEC.md: at qz the wrist centre (l6 = 0: the tool point) is (a2 + a3, d2 + d3, d4).
    T = model.fk([0] * 6)
    np.testing.assert_allclose(T[:3, 3], [0.4318 - 0.0203, 0.2435 - 0.0934, 0.4331], atol=1e-12)
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])


def test_fk_batch_is_the_single_fk_of_each_row_bit_for_bit(model, rng):
    Q = random_configurations(rng, 200, model)
    T = model.fk(Q)
    assert T.shape == (200, 4, 4)
    for i in range(0, 200, 17):
        np.testing.assert_array_equal(T[i], model.fk(Q[i]))


def test_fk_accepts_lists_and_integer_arrays(model):
    np.testing.assert_array_equal(model.fk([0, 0, 0, 0, 0, 0]), model.fk(np.zeros(6, dtype=np.int32)))
    # A non-contiguous view is read correctly (converted to C order).
    Q = np.zeros((6, 4))
    Q[:, 2] = [0.1, -0.2, 0.3, 0.4, -0.5, 0.6]
    np.testing.assert_array_equal(model.fk(Q[:, 2]), model.fk([0.1, -0.2, 0.3, 0.4, -0.5, 0.6]))


def test_jacobian_in_the_tool_frame_is_the_base_jacobian_rotated(model, rng):
    robot = model.with_options(tool_length_m=0.1)
    kdl = KdlPuma(MODEL_FILE, 0.1)
    for q in random_configurations(rng, 10, model):
        R_0E = kdl.fk(q)[:3, :3]
        J0 = kdl.jacobian(q)
        J_E = np.vstack([R_0E.T @ J0[:3], R_0E.T @ J0[3:]])
        np.testing.assert_allclose(robot.jacobian(q, frame="tool"), J_E, rtol=0, atol=1e-12)


def test_jacobian_at_the_wrist_is_the_kdl_jacobian_of_the_chain_without_tool(model, rng):
    robot = model.with_options(tool_length_m=0.1)
    kdl_wrist = KdlPuma(MODEL_FILE, 0.0)  # frame 6: the wrist centre of the PUMA (d6 = 0)
    for q in random_configurations(rng, 10, model):
        np.testing.assert_allclose(robot.jacobian(q, point="wrist"), kdl_wrist.jacobian(q), atol=1e-12)


def test_jacobian_batch_matches_single_calls(model, rng):
    Q = random_configurations(rng, 30, model)
    J = model.jacobian(Q, frame="tool", point="wrist")
    assert J.shape == (30, 6, 6)
    for i in (0, 13, 29):
        np.testing.assert_array_equal(J[i], model.jacobian(Q[i], frame="tool", point="wrist"))


def test_fk_and_jacobian_against_the_cli(model, puma_cli, rng):
    import json

    robot = model.with_options(tool_length_m=0.05)
    for q in random_configurations(rng, 3, model):
        args = ["--q", " ".join(repr(float(x)) for x in q), "--tool", "0.05", "--json"]
        fk = json.loads(puma_cli("fk", *args).stdout)
        np.testing.assert_array_equal(robot.fk(q).ravel(), fk["T"])
        jac = json.loads(puma_cli("jac", *args, "--frame", "tool", "--point", "wrist").stdout)
        np.testing.assert_array_equal(robot.jacobian(q, frame="tool", point="wrist"), jac["J"])


def test_named_configurations():
    np.testing.assert_array_equal(puma560.qz(), np.zeros(6))
    np.testing.assert_allclose(puma560.qr(), [0, -np.pi / 2, np.pi / 2, 0, 0, 0])
    np.testing.assert_allclose(puma560.qstretch(), [0, 0, np.pi / 2, 0, 0, 0])
