// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/robot/Pa10Kinematics.h>

namespace vservo {

Pa10Frames forward_kinematics(const Pa10Model &model, const JointVector &q)
{
  Pa10Frames frames;
  vpHomogeneousMatrix current;  // the base frame
  for (int i = 0; i < kPa10Joints; ++i) {
    vpHomogeneousMatrix joint_rotation;
    joint_rotation.buildFrom(0, 0, 0, 0, 0, q[i]);  // Rz(q_i) as a theta-u vector along z
    current = current * model.joint_offset[i] * joint_rotation;
    frames.base_T_joint[i] = current;
  }
  frames.base_T_tool = current;
  frames.base_T_camera = current * model.tool_T_camera;
  return frames;
}

vpHomogeneousMatrix world_T_tool(const Pa10Model &model, const JointVector &q)
{
  return model.world_T_base * forward_kinematics(model, q).base_T_tool;
}

vpHomogeneousMatrix world_T_camera(const Pa10Model &model, const JointVector &q)
{
  return model.world_T_base * forward_kinematics(model, q).base_T_camera;
}

namespace {

// Geometric Jacobian of the frame whose origin is `point`, in the base frame.
vpMatrix point_jacobian_base(const Pa10Frames &frames, const vpTranslationVector &point)
{
  vpMatrix J(6, kPa10Joints);
  for (int i = 0; i < kPa10Joints; ++i) {
    // A revolute joint turns about its frame's z axis through its frame's origin.
    const vpHomogeneousMatrix &joint = frames.base_T_joint[i];
    const vpTranslationVector axis(joint[0][2], joint[1][2], joint[2][2]);
    const vpTranslationVector lever = point - joint.getTranslationVector();
    const vpTranslationVector linear = vpTranslationVector::cross(axis, lever);
    for (int r = 0; r < 3; ++r) {
      J[r][i] = linear[r];
      J[r + 3][i] = axis[r];
    }
  }
  return J;
}

}  // namespace

vpMatrix camera_jacobian_base(const Pa10Model &model, const JointVector &q)
{
  const Pa10Frames frames = forward_kinematics(model, q);
  return point_jacobian_base(frames, frames.base_T_camera.getTranslationVector());
}

vpMatrix base_to_frame_twist_rotation(const vpHomogeneousMatrix &base_T_frame)
{
  const vpRotationMatrix Rt = base_T_frame.getRotationMatrix().t();
  vpMatrix S(6, 6, 0.0);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      S[r][c] = Rt[r][c];
      S[r + 3][c + 3] = Rt[r][c];
    }
  }
  return S;
}

vpMatrix camera_jacobian_camera(const Pa10Frames &frames)
{
  return base_to_frame_twist_rotation(frames.base_T_camera) *
         point_jacobian_base(frames, frames.base_T_camera.getTranslationVector());
}

vpMatrix camera_jacobian_camera(const Pa10Model &model, const JointVector &q)
{
  return camera_jacobian_camera(forward_kinematics(model, q));
}

vpMatrix tool_jacobian_tool(const Pa10Frames &frames)
{
  return base_to_frame_twist_rotation(frames.base_T_tool) *
         point_jacobian_base(frames, frames.base_T_tool.getTranslationVector());
}

}  // namespace vservo
