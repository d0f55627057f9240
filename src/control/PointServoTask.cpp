// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/PointServoTask.h>

#include <stdexcept>
#include <string>

namespace vservo {

PointServoTask::PointServoTask(const std::vector<vpFeaturePoint> &desired, vpServo::vpServoType type)
    : current_(desired), desired_(desired)
{
  if (desired_.empty())
    throw std::invalid_argument("servo task: no desired feature points");
  servo_.setServo(type);
  servo_.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  servo_.setLambda(1.0);
  for (std::size_t i = 0; i < desired_.size(); ++i)
    servo_.addFeature(current_[i], desired_[i]);
}

vpColVector PointServoTask::update(const std::vector<vpFeaturePoint> &current, const vpVelocityTwistMatrix &cVe,
                                   const vpMatrix &eJe)
{
  if (current.size() != current_.size())
    throw std::invalid_argument("servo task: " + std::to_string(current.size()) + " current features for " +
                                std::to_string(current_.size()) + " desired ones");
  for (std::size_t i = 0; i < current.size(); ++i)
    current_[i].buildFrom(current[i].get_x(), current[i].get_y(), current[i].get_Z());
  servo_.set_cVe(cVe);
  servo_.set_eJe(eJe);
  return servo_.computeControlLaw();
}

}  // namespace vservo
