"""The dynamics against PyKDL (friction off, since KDL has none; the rotor inertia Jm G^2 as
KDL's joint inertia), and the algorithms against each other where KDL has no counterpart."""

import json

import numpy as np
import pytest

import puma560
from conftest import MODEL_FILE, random_configurations
from kdl_oracle import KdlPuma


@pytest.fixture(scope="module")
def rigid(model):
    """The model without friction (KDL's), tool l6 = 0.1 m, rotor inertia on."""
    return model.with_options(tool_length_m=0.1, friction=False)


@pytest.fixture(scope="module")
def kdl():
    return KdlPuma(MODEL_FILE, 0.1, rotor_inertia=True)


def states(rng, model, n):
    q = random_configurations(rng, n, model)
    return q, rng.uniform(-2, 2, (n, 6)), rng.uniform(-5, 5, (n, 6))


def test_inverse_dynamics_matches_kdl(rigid, kdl, rng):
    q, qd, qdd = states(rng, rigid, 30)
    for i in range(30):
        np.testing.assert_allclose(rigid.inverse_dynamics(q[i], qd[i], qdd[i]),
                                   kdl.inverse_dynamics(q[i], qd[i], qdd[i]), rtol=0, atol=1e-10)


def test_inverse_dynamics_with_a_tool_wrench_matches_kdl(rigid, kdl, rng):
    q, qd, qdd = states(rng, rigid, 10)
    F = rng.uniform(-20, 20, (10, 6))
    tau = rigid.inverse_dynamics(q, qd, qdd, wrench=F)
    assert tau.shape == (10, 6)
    for i in range(10):
        np.testing.assert_allclose(tau[i], kdl.inverse_dynamics(q[i], qd[i], qdd[i], F[i]), atol=1e-10)
    # The wrench enters as + J_0E^T F_e (1.82).
    J = rigid.jacobian(q)
    np.testing.assert_allclose(tau - rigid.inverse_dynamics(q, qd, qdd),
                               np.einsum("nji,nj->ni", J, F), atol=1e-10)


def test_inertia_coriolis_and_gravity_match_kdl(rigid, kdl, rng):
    q, qd, _ = states(rng, rigid, 20)
    for i in range(20):
        np.testing.assert_allclose(rigid.inertia(q[i]), kdl.inertia(q[i]), rtol=0, atol=1e-12)
        np.testing.assert_allclose(rigid.coriolis_matrix(q[i], qd[i]) @ qd[i],
                                   kdl.coriolis_torque(q[i], qd[i]), rtol=0, atol=1e-11)
        np.testing.assert_allclose(rigid.gravity(q[i]), kdl.gravity(q[i]), rtol=0, atol=1e-11)


def test_without_motor_inertia_the_inertia_loses_the_rotor_diagonal(rigid, rng):
    no_rotor = rigid.with_options(motor_inertia=False)
    kdl_no_rotor = KdlPuma(MODEL_FILE, 0.1, rotor_inertia=False)
    q = random_configurations(rng, 5, rigid)
    for i in range(5):
        np.testing.assert_allclose(no_rotor.inertia(q[i]), kdl_no_rotor.inertia(q[i]), atol=1e-12)


def test_coriolis_matrix_makes_a_dot_minus_2c_skew_symmetric(rigid, rng):
    # The property the passive law relies on: A_dot - 2C is skew-symmetric, A_dot by central
    # differences of inertia() along qd.
    q, qd, _ = states(rng, rigid, 5)
    h = 1e-6
    for i in range(5):
        A_dot = (rigid.inertia(q[i] + h * qd[i]) - rigid.inertia(q[i] - h * qd[i])) / (2 * h)
        N = A_dot - 2 * rigid.coriolis_matrix(q[i], qd[i])
        np.testing.assert_allclose(N, -N.T, atol=1e-6)


def test_forward_dynamics_inverts_kdl_inverse_dynamics(model, rng):
    kdl = KdlPuma(MODEL_FILE, 0.0, rotor_inertia=True)
    rigid = model.with_options(friction=False)
    q, qd, qdd = states(rng, model, 10)
    tau = np.array([kdl.inverse_dynamics(q[i], qd[i], qdd[i]) for i in range(10)])
    np.testing.assert_allclose(rigid.forward_dynamics(q, qd, tau), qdd, rtol=0, atol=1e-8)


def test_friction_is_in_the_inverse_dynamics_by_default(model, rng):
    q, qd, qdd = states(rng, model, 5)
    with_friction = model.inverse_dynamics(q, qd, qdd)
    without = model.with_options(friction=False).inverse_dynamics(q, qd, qdd)
    # Link-side viscous + Coulomb friction opposes the motion: the difference has qd's sign.
    assert np.all(np.sign(with_friction - without) == np.sign(qd))


def test_regressor_times_the_parameters_is_the_kdl_inverse_dynamics(rigid, kdl, rng):
    q, qd, qdd = states(rng, rigid, 10)
    Y = rigid.regressor(q, qd, qdd)
    assert Y.shape == (10, 6, 66)
    chi = rigid.parameters()
    assert chi.shape == (66,) and len(puma560.parameter_names()) == 66
    for i in range(10):
        np.testing.assert_allclose(Y[i] @ chi, kdl.inverse_dynamics(q[i], qd[i], qdd[i]), atol=1e-10)


def test_a_single_vector_is_used_for_every_item_of_a_batch(model, rng):
    q, qd, qdd = states(rng, model, 4)
    tau = model.inverse_dynamics(q, qd[0], np.zeros(6))
    for i in range(4):
        np.testing.assert_array_equal(tau[i], model.inverse_dynamics(q[i], qd[0], np.zeros(6)))


def test_dynamics_match_the_cli_to_the_last_bit(model, puma_cli, rng):
    q, qd, qdd = states(rng, model, 2)
    F = rng.uniform(-5, 5, 6)
    for i in range(2):
        vec = lambda v: " ".join(repr(float(x)) for x in v)  # noqa: E731
        out = json.loads(puma_cli("dyn", "--q", vec(q[i]), "--qd", vec(qd[i]), "--qdd", vec(qdd[i]),
                                  "--wrench", vec(F), "--json").stdout)
        np.testing.assert_array_equal(model.inverse_dynamics(q[i], qd[i], qdd[i], F), out["tau"])
        np.testing.assert_array_equal(model.inertia(q[i]), out["M"])
        np.testing.assert_array_equal(model.coriolis_matrix(q[i], qd[i]), out["C"])
        np.testing.assert_array_equal(model.gravity(q[i]), out["g"])
