// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/FreeCameraModel.h>

#include <limits>
#include <stdexcept>
#include <string>

#include <visp3/core/vpExponentialMap.h>

namespace vservo {
namespace {

RobotLimits unbounded()
{
  const double inf = std::numeric_limits<double>::infinity();
  return {vpColVector(6, inf), vpColVector(6, -inf), vpColVector(6, inf)};
}

}  // namespace

FreeCameraModel::FreeCameraModel() : limits_(unbounded()) {}

RobotState FreeCameraModel::state_at(const RobotConfiguration &configuration) const
{
  if (configuration.joints.size() != 0)
    throw std::invalid_argument("free camera: a configuration without joints, got " +
                                std::to_string(configuration.joints.size()));
  RobotState state;
  state.configuration = configuration;
  state.world_T_camera = configuration.world_T_camera;
  state.world_T_end_effector = configuration.world_T_camera;
  state.eJe.eye(6);
  return state;
}

RobotMotion FreeCameraModel::moved(const RobotConfiguration &from, const vpColVector &velocity, double duration) const
{
  if (velocity.size() != 6)
    throw std::invalid_argument("free camera: a velocity twist has 6 components, got " +
                                std::to_string(velocity.size()));
  if (!(duration > 0))
    throw std::invalid_argument("free camera: a velocity needs a duration > 0 s, got " + std::to_string(duration));
  return {free_camera_configuration(from.world_T_camera * vpExponentialMap::direct(velocity, duration)), velocity};
}

vpColVector FreeCameraModel::velocity_between(const RobotConfiguration &from, const RobotConfiguration &to,
                                              double duration) const
{
  return vpExponentialMap::inverse(from.world_T_camera.inverse() * to.world_T_camera, duration);
}

RobotConfiguration free_camera_configuration(const vpHomogeneousMatrix &world_T_camera)
{
  RobotConfiguration configuration;
  configuration.world_T_camera = world_T_camera;
  return configuration;
}

void check_camera_twist_command(const std::string &actuator, vpRobot::vpControlFrameType frame,
                                const vpColVector &velocity, double duration)
{
  if (frame != vpRobot::CAMERA_FRAME)
    throw std::invalid_argument(actuator + ": velocities are camera twists (vpRobot::CAMERA_FRAME)");
  if (velocity.size() != 6)
    throw std::invalid_argument(actuator + ": a velocity twist has 6 components, got " + std::to_string(velocity.size()));
  if (!(duration > 0))
    throw std::invalid_argument(actuator + ": a velocity needs a duration > 0 s, got " + std::to_string(duration));
}

}  // namespace vservo
