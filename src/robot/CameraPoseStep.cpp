#include "robot/CameraPoseStep.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <visp3/core/vpThetaUVector.h>

#include "robot/Pa10Kinematics.h"
#include "robot/ServoLaw.h"

namespace vservo {
namespace {

// The wanted pose in the current camera frame as a 6-vector (t, theta u).
vpColVector pose_error(const vpHomogeneousMatrix &world_T_camera_now, const vpHomogeneousMatrix &world_T_camera_wanted)
{
  const vpHomogeneousMatrix now_T_wanted = world_T_camera_now.inverse() * world_T_camera_wanted;
  const vpThetaUVector rotation(now_T_wanted.getRotationMatrix());
  vpColVector e(6);
  for (unsigned i = 0; i < 3; ++i) {
    e[i] = now_T_wanted[i][3];
    e[3 + i] = rotation[i];
  }
  return e;
}

}  // namespace

JointVector joint_step_to_camera_pose(const Pa10Model &model, const JointVector &q,
                                      const vpHomogeneousMatrix &world_T_camera_wanted,
                                      const CameraPoseStepOptions &options)
{
  if (options.iterations < 1)
    throw std::invalid_argument("camera pose step: at least one Gauss-Newton iteration, got " +
                                std::to_string(options.iterations));
  const vpColVector weights = options.weights.size() ? options.weights : vpColVector(kPa10Joints, 1.0);
  JointVector reached = q;
  for (int it = 0; it < options.iterations; ++it) {
    const vpColVector e = pose_error(world_T_camera(model, reached), world_T_camera_wanted);
    // The camera-frame Jacobian's linear rows are the origin's velocity in the camera frame:
    // for small steps they match the translation part of e, its angular rows theta u.
    const vpColVector dq =
        weighted_damped_least_norm_solve(camera_jacobian_camera(model, reached), e, options.damping, weights);
    for (int i = 0; i < kPa10Joints; ++i)
      reached[i] += dq[i];
  }
  JointVector step{};
  for (int i = 0; i < kPa10Joints; ++i)
    step[i] = reached[i] - q[i];
  return step;
}

std::pair<double, double> camera_pose_error(const Pa10Model &model, const JointVector &q,
                                            const vpHomogeneousMatrix &world_T_camera_wanted)
{
  const vpColVector e = pose_error(world_T_camera(model, q), world_T_camera_wanted);
  return {std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]), std::sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5])};
}

}  // namespace vservo
