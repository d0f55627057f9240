#include <vservo/control/Viper850Robot.h>

#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <visp3/robot/vpSimulatorViper850.h>
#include <visp3/robot/vpViper850.h>

#include <vservo/control/SynchronousSimulator.h>
#include <vservo/control/ViSPArmModel.h>
#include <vservo/control/VpRobotActuator.h>

namespace vservo {
namespace {

// While alive, std::cout goes nowhere: vpSimulatorViper850 announces its camera and each
// change of control mode on it, which would mix with vservo's own output.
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

// The start: the simulator's rest position with the wrist raised, so that the camera looks
// ahead and down instead of straight down along joint 1's axis (a turn of the marker about the
// optical axis would then turn the base, whose range the simulator keeps to +-50 deg).
vpColVector start_configuration() { return {0, -M_PI / 2, M_PI, 0, 0.7, 0}; }
// rad kept free at each end of the joints' ranges (ViSPArmModel).
constexpr double kLimitMargin = 1e-3;

// The simulator and the adapter that drives it, owned together.
class SimulatedViper850 final : public RobotActuator {
public:
  SimulatedViper850() : actuator_(quietly_started(simulator_), simulator_.timing()) {}

  vpColVector setVelocity(vpRobot::vpControlFrameType frame, const vpColVector &velocity, double duration) override
  {
    return actuator_.setVelocity(frame, velocity, duration);
  }
  RobotConfiguration getPosition() const override { return actuator_.getPosition(); }
  /// Puts the arm at `q` at once (ViSP's own inverse kinematics from the camera pose there).
  void start_at(const vpColVector &q)
  {
    simulator_.set_fMo(simulator_.get_fMc(q));
    if (!simulator_.initialiseCameraRelativeToObject(vpHomogeneousMatrix()))
      throw std::runtime_error("Viper 850: the start configuration is out of the simulator's reach");
  }
  const vpViper850 &kinematics() const { return simulator_; }
  double max_joint_velocity() { return simulator_.getMaxRotationVelocity(); }

private:
  static vpRobot &quietly_started(vpSimulatorViper850 &simulator)
  {
    const QuietCout quiet;
    simulator.setRobotState(vpRobot::STATE_VELOCITY_CONTROL);
    return simulator;
  }

  SynchronousSimulator<vpSimulatorViper850> simulator_;
  VpRobotActuator actuator_;
};

std::unique_ptr<SimulatedViper850> quietly_made()
{
  const QuietCout quiet;
  return std::make_unique<SimulatedViper850>();
}

}  // namespace

ServoRobot make_viper850_robot(const vpHomogeneousMatrix &world_T_camera)
{
  std::unique_ptr<SimulatedViper850> viper = quietly_made();
  viper->start_at(start_configuration());
  const vpHomogeneousMatrix reference_T_camera = viper->kinematics().get_fMc(viper->getPosition().joints);
  auto model = std::make_shared<const ViSPArmModel<vpViper850>>(
      viper->kinematics(), world_T_camera * reference_T_camera.inverse(), viper->max_joint_velocity(), kLimitMargin);
  return {std::move(model), std::move(viper)};
}

}  // namespace vservo
