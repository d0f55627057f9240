# SPDX-License-Identifier: GPL-2.0-or-later
"""vservo.Pa10 against `vservo fk` and against finite differences of its own forward
kinematics."""

import numpy as np

import vservo
from conftest import run

Q0 = [0, -0.65, 0, 1.80, 0, 0.42, 0]


def xyz_rpy(pose):
    """x y z roll pitch yaw of a 4x4 pose, R = Rz(roll) Ry(pitch) Rx(yaw), as `vservo fk` prints."""
    r = pose[:3, :3]
    return np.array([*pose[:3, 3], np.arctan2(r[1, 0], r[0, 0]), np.arcsin(-r[2, 0]), np.arctan2(r[2, 1], r[2, 2])])


def test_fk_at_q0_is_the_commands(vservo_exe):
    assert vservo.Pa10.start == Q0
    pose = vservo.Pa10().fk(Q0)
    assert pose.shape == (4, 4)
    np.testing.assert_allclose(pose[3], [0, 0, 0, 1], atol=0)
    np.testing.assert_allclose(pose[:3, :3] @ pose[:3, :3].T, np.eye(3), atol=1e-12)
    printed = np.array([float(x) for x in run(vservo_exe, "fk", *map(str, Q0)).split()])
    np.testing.assert_allclose(xyz_rpy(pose), printed, rtol=0, atol=1e-12)


def test_eje_is_the_tool_frames_finite_difference():
    arm, h = vservo.Pa10(), 1e-7
    q = np.array([0.3, -0.5, 0.2, 1.2, -0.4, 0.6, 0.1])
    tool = arm.tool(q)
    jacobian = arm.eJe(q)
    assert jacobian.shape == (6, 7)
    for i in range(7):
        dq = np.zeros(7)
        dq[i] = h
        plus, minus = arm.tool(q + dq), arm.tool(q - dq)
        v = tool[:3, :3].T @ (plus[:3, 3] - minus[:3, 3]) / (2 * h)
        w_hat = tool[:3, :3].T @ (plus[:3, :3] - minus[:3, :3]) / (2 * h)
        w = np.array([w_hat[2, 1], w_hat[0, 2], w_hat[1, 0]])
        np.testing.assert_allclose(jacobian[:, i], np.concatenate([v, w]), rtol=0, atol=1e-6, err_msg=f"joint {i + 1}")


def test_limits_bound_the_start_and_are_positive():
    limits = vservo.Pa10().limits
    assert set(limits) == {"position_min", "position_max", "velocity_max"}
    for values in limits.values():
        assert values.shape == (7,)
    assert np.all(limits["position_min"] < Q0) and np.all(np.array(Q0) < limits["position_max"])
    assert np.all(limits["velocity_max"] > 0)


def test_a_wrong_number_of_joints_raises_value_error():
    import pytest
    with pytest.raises(ValueError, match="7 joint angles"):
        vservo.Pa10().fk([0, 1, 2])
