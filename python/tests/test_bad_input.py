"""Bad input raises TypeError or ValueError with a message naming the argument, never a crash or
a NaN result."""

import numpy as np
import pytest

import puma560


@pytest.mark.parametrize(
    "q, error, message",
    [
        ([0] * 5, ValueError, r"q must have shape \(6,\) or \(N, 6\), got \(5,\)"),
        (np.zeros((3, 7)), ValueError, r"got \(3, 7\)"),
        (np.zeros((2, 3, 6)), ValueError, r"got \(2, 3, 6\)"),
        ([0, 0, float("nan"), 0, 0, 0], ValueError, r"q\[2\] is nan"),
        (np.array([[0] * 6, [0, 0, 0, 0, np.inf, 0]]), ValueError, r"q\[1, 4\] is inf"),
        ("000000", TypeError, "q must be an array of real numbers"),
        (None, TypeError, "q must be an array of real numbers"),
        ([0, 0, "a", 0, 0, 0], TypeError, "cannot be converted"),
        (np.zeros(6, dtype=complex), TypeError, "dtype complex128"),
        ([[0] * 6, [0] * 5], TypeError, "cannot be converted"),
    ],
)
def test_bad_joint_vectors_raise(model, q, error, message):
    for f in (model.fk, model.jacobian, model.inertia, model.gravity):
        with pytest.raises(error, match=message):
            f(q)


def test_batch_arguments_must_agree(model):
    with pytest.raises(ValueError, match="qd has 3 items and q 2"):
        model.inverse_dynamics(np.zeros((2, 6)), np.zeros((3, 6)), np.zeros(6))


def test_bad_options_raise(model):
    with pytest.raises(ValueError, match="frame must be 'base'"):
        model.jacobian([0] * 6, frame="world")
    with pytest.raises(ValueError, match="point must be 'tool'"):
        model.jacobian([0] * 6, point="elbow")
    with pytest.raises(ValueError, match="seed_metric must be"):
        model.ik(np.eye(4), seed_metric="l1")
    with pytest.raises(ValueError):
        model.with_options(tool_length_m=float("nan"))


def test_bad_poses_raise(model):
    T = model.fk([0.1, -0.5, 1.0, 0.2, 0.6, 0.3])
    with pytest.raises(ValueError, match=r"T must have shape \(4, 4\) or \(N, 4, 4\)"):
        model.ik(T[:3])
    bad = T.copy()
    bad[3, 0] = 0.5
    with pytest.raises(ValueError, match="bottom row must be"):
        model.ik(bad)
    skew = T.copy()
    skew[0, 0] += 1e-3
    with pytest.raises(ValueError, match="orthonormal"):
        model.ik(skew)
    with pytest.raises(ValueError, match=r"T\[1, 0, 3\] is nan"):
        model.ik(np.stack([T, np.where(np.arange(16).reshape(4, 4) == 3, np.nan, T)]))
    with pytest.raises(ValueError, match="seed"):
        model.ik(T, seed=[1e6, 0, 0, 0, 0, 0])


def test_overflowing_input_raises_instead_of_returning_nan(model):
    with pytest.raises(ValueError, match="not finite"):
        model.inverse_dynamics([0] * 6, [1e200] * 6, [0] * 6)


def test_bad_model_file_names_the_file_and_key(tmp_path, source_dir):
    text = (source_dir / "lib" / "puma560" / "model" / "puma560_akb.json").read_text()
    path = tmp_path / "model.json"
    path.write_text(text.replace('"gravity_m_s2": 9.81', '"gravity_m_s2": -1'))
    with pytest.raises(puma560.ModelError, match="gravity_m_s2") as e:
        puma560.Model.load(path)
    assert str(path) in str(e.value)
    with pytest.raises(puma560.ModelError, match="nothing_here"):
        puma560.Model.load(tmp_path / "nothing_here.json")
    assert puma560.Model.load(str(source_dir / "lib" / "puma560" / "model" / "puma560_akb.json")).name
