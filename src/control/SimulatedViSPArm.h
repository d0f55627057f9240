// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// One of ViSP's simulated arms (vpSimulatorViper850, vpSimulatorAfma6) as a ServoRobot: the
// simulator stepped by SynchronousSimulator, driven through the generic VpRobotActuator and
// planned on its own ViSP kinematic model, its reference frame placed so that its camera starts
// at a given pose in the world.

#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/control/ServoRobot.h>
#include <vservo/control/SynchronousSimulator.h>
#include <vservo/control/ViSPArmModel.h>
#include <vservo/control/VpRobotActuator.h>

namespace vservo {

/// While alive, std::cout goes nowhere: ViSP's simulators announce their camera and each change
/// of control mode on it, which would mix with vservo's own output.
class QuietCout {
public:
  QuietCout() : saved_(std::cout.rdbuf(sink_.rdbuf())) {}
  ~QuietCout() { std::cout.rdbuf(saved_); }
  QuietCout(const QuietCout &) = delete;
  QuietCout &operator=(const QuietCout &) = delete;

private:
  std::ostringstream sink_;
  std::streambuf *saved_;
};

/// The simulator and the adapter that drives it, owned together. `Kinematics` is the ViSP model
/// class the simulator derives from (vpViper850 for vpSimulatorViper850).
template <class Simulator, class Kinematics>
class SimulatedViSPArm final : public RobotActuator {
public:
  explicit SimulatedViSPArm(std::string name) : name_(std::move(name)), actuator_(started(simulator_), simulator_.timing()) {}

  vpColVector setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration) override
  {
    return actuator_.setVelocity(frame, velocity, duration);
  }
  RobotConfiguration getPosition() const override { return actuator_.getPosition(); }

  /// Puts the arm at `q` at once (ViSP's own inverse kinematics from the camera pose there).
  void start_at(const vpColVector &q)
  {
    const QuietCout quiet;
    simulator_.set_fMo(simulator_.get_fMc(q));
    if (!simulator_.initialiseCameraRelativeToObject(vpHomogeneousMatrix()))
      throw std::runtime_error(name_ + ": the start configuration is out of the simulator's reach");
  }
  const Kinematics &kinematics() const { return simulator_; }
  Simulator &simulator() { return simulator_; }

private:
  static vpRobot &started(Simulator &simulator)
  {
    const QuietCout quiet;
    simulator.setRobotState(vpRobot::STATE_VELOCITY_CONTROL);
    return simulator;
  }

  std::string name_;
  SynchronousSimulator<Simulator> simulator_;
  VpRobotActuator actuator_;
};

/// The arm started at `start_q`, planned on its model with `max_joint_velocities` (one per joint,
/// as its simulator saturates) and `limit_margin` kept free at each end of the joints' ranges,
/// its reference frame placed so that its camera there is at `world_T_camera`.
template <class Simulator, class Kinematics, class Limits>
ServoRobot make_simulated_visp_arm(const std::string &name, const vpColVector &start_q,
                                   const vpHomogeneousMatrix &world_T_camera, const Limits &max_joint_velocities,
                                   double limit_margin)
{
  std::unique_ptr<SimulatedViSPArm<Simulator, Kinematics>> arm;
  {
    const QuietCout quiet;
    arm = std::make_unique<SimulatedViSPArm<Simulator, Kinematics>>(name);
  }
  arm->start_at(start_q);
  const vpHomogeneousMatrix reference_T_camera = arm->kinematics().get_fMc(arm->getPosition().joints);
  auto model = std::make_shared<const ViSPArmModel<Kinematics>>(
      arm->kinematics(), world_T_camera * reference_T_camera.inverse(), max_joint_velocities(arm->simulator()),
      limit_margin);
  return {std::move(model), std::move(arm)};
}

}  // namespace vservo
