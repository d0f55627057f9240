#include <vservo/control/FreeCamera.h>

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

FreeCamera::FreeCamera(const vpHomogeneousMatrix &world_T_camera) : limits_(unbounded())
{
  // vpSimulatorCamera saturates at 1 m/s and 90 deg/s by default; this camera has no limits.
  camera_.setMaxTranslationVelocity(std::numeric_limits<double>::max());
  camera_.setMaxRotationVelocity(std::numeric_limits<double>::max());
  camera_.setPosition(world_T_camera);
}

std::unique_ptr<ServoRobot> FreeCamera::clone() const { return std::make_unique<FreeCamera>(camera_pose()); }

vpHomogeneousMatrix FreeCamera::camera_pose() const { return camera_.getPosition(); }

vpMatrix FreeCamera::eJe() const
{
  vpMatrix eJe;
  camera_.get_eJe(eJe);
  return eJe;
}

vpColVector FreeCamera::set_velocity(const vpColVector &velocity, double duration)
{
  if (velocity.size() != 6)
    throw std::invalid_argument("free camera: a velocity twist has 6 components, got " +
                                std::to_string(velocity.size()));
  if (!(duration > 0))
    throw std::invalid_argument("free camera: a velocity needs a duration > 0 s, got " + std::to_string(duration));
  camera_.setSamplingTime(duration);
  camera_.setVelocity(vpRobot::CAMERA_FRAME, velocity);
  return velocity;
}

vpColVector FreeCamera::velocity_to(const ServoRobot &other, double duration) const
{
  return vpExponentialMap::inverse(camera_pose().inverse() * other.camera_pose(), duration);
}

}  // namespace vservo
