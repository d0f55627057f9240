# SPDX-License-Identifier: GPL-2.0-or-later
"""vservo.render and vservo.reference_points: each marker's rendered view is detected where the
default camera's pinhole projection of its reference points says."""

import numpy as np
import pytest

import vservo

F, U0, V0 = 823.0, 512.0, 384.0
MARKERS = ["color", "thinline", "thickline", "texture", "apriltag"]


def face_on(distance, roll=0.0):
    """The plate facing the camera (its +z towards it: Rx(pi)) at `distance` on the optical axis,
    turned by `roll` in its plane."""
    c, s = np.cos(roll), np.sin(roll)
    pose = np.eye(4)
    pose[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.diag([1.0, -1.0, -1.0])
    pose[2, 3] = distance
    return pose


def project(pose, points):
    camera = (pose[:3, :3] @ points.T).T + pose[:3, 3]
    return np.column_stack([U0 + F * camera[:, 0] / camera[:, 2], V0 + F * camera[:, 1] / camera[:, 2]])


@pytest.mark.parametrize("marker", MARKERS)
def test_each_marker_is_detected_where_its_reference_points_project(marker):
    pose = face_on(0.55, roll=0.3)
    view = vservo.render(marker, pose)
    assert view.shape == (768, 1024, 3) and view.dtype == np.uint8
    d = vservo.detect(view, marker=marker)
    assert d.found, marker
    expected = project(pose, vservo.reference_points(marker))
    np.testing.assert_allclose(d.points, expected, rtol=0, atol=0.1, err_msg=marker)


def test_the_back_of_the_plate_is_not_drawn():
    back = face_on(0.5) @ np.diag([1.0, -1.0, -1.0, 1.0])  # +z away from the camera
    assert not vservo.detect(vservo.render("color", back), marker="color").found


def test_a_pose_that_is_no_rigid_transform_raises_value_error():
    pose = face_on(0.5)
    pose[0, 0] = 2
    with pytest.raises(ValueError, match="rigid"):
        vservo.render("color", pose)
    with pytest.raises(ValueError, match="4x4"):
        vservo.render("color", np.eye(3))
