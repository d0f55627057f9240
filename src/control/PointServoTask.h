// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// An image-based visual-servoing task on point features, held by ViSP's vpServo: the error
// e = s - s*, the interaction matrix L and the task Jacobian J = L cVe eJe all come from it.

#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

namespace vservo {

class PointServoTask {
public:
  /// `type`: vpServo::EYEINHAND_L_cVe_eJe (an arm) or vpServo::EYEINHAND_CAMERA (a free
  /// camera). The interaction matrix is computed at the current features with their depth Z
  /// (vpServo::CURRENT), the course's image Jacobian.
  PointServoTask(const std::vector<vpFeaturePoint> &desired, vpServo::vpServoType type);
  // vpServo keeps pointers to the features below.
  PointServoTask(const PointServoTask &) = delete;
  PointServoTask &operator=(const PointServoTask &) = delete;

  /// Sets the current features (same count and order as the desired ones) and the robot's
  /// cVe, eJe, then runs vpServo::computeControlLaw with lambda = 1: returns -J^+ e.
  vpColVector update(const std::vector<vpFeaturePoint> &current, const vpVelocityTwistMatrix &cVe,
                     const vpMatrix &eJe);

  /// Of the last update: s - s* (normalised image coordinates) and J (per unit of robot velocity).
  vpColVector error() const { return servo_.getError(); }
  vpMatrix task_jacobian() const { return servo_.getTaskJacobian(); }

  std::size_t feature_count() const { return desired_.size(); }
  const std::vector<vpFeaturePoint> &desired() const { return desired_; }

private:
  vpServo servo_;
  std::vector<vpFeaturePoint> current_;
  std::vector<vpFeaturePoint> desired_;
};

}  // namespace vservo
