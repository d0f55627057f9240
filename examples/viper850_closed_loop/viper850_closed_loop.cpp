// SPDX-License-Identifier: GPL-2.0-or-later
// The closed loop on ViSP's simulated Viper 850, through the adapter that drives any vpRobot:
// the arm is vpSimulatorViper850 (headless, stepped by vservo::SynchronousSimulator so that each
// command moves it by exactly its duration), planned on its own vpViper850 model. Its camera
// starts where the PA10's camera is at q0, so it sees the marker exactly as the PA10 does.
// Prints the true tracking error every 10 steps and in summary; exits with 1 when tracking was
// lost or a velocity exceeded the Viper's limit. The simulator runs in real time.
//
//   viper850_closed_loop MOTION_FILE

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <visp3/core/vpException.h>
#include <visp3/robot/vpSimulatorViper850.h>
#include <visp3/robot/vpViper850.h>

#include <vservo/camera/CameraModel.h>
#include <vservo/control/SynchronousSimulator.h>
#include <vservo/control/ViSPArmModel.h>
#include <vservo/control/VpRobotActuator.h>
#include <vservo/features/DetectorFactory.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/SceneRenderer.h>

namespace {

const char *const usage = "usage: viper850_closed_loop MOTION_FILE\n"
                          "  MOTION_FILE: the marker's poses (the simulator takes about 0.05 s per pose)\n";

}  // namespace

int main(int argc, char **argv)
{
  if (argc != 2 || std::string(argv[1]) == "--help") {
    (argc == 2 ? std::cout : std::cerr) << usage;
    return argc == 2 ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  try {
    const vservo::MarkerMotion motion = vservo::load_motion_file(argv[1]);
    const vservo::CameraModel camera = vservo::course_camera();
    const vservo::MarkerArtwork artwork = vservo::make_marker_artwork(vservo::MarkerKind::color);
    vservo::SceneRenderer renderer(camera, artwork.image, vservo::draw_default_background());
    const std::unique_ptr<vservo::MarkerDetector> detector = vservo::make_detector("color");

    // The robot: any vpRobot behind vservo::VpRobotActuator, with its ViSP kinematic model.
    vservo::SynchronousSimulator<vpSimulatorViper850> viper;  // headless, constant sampling time
    // Its rest position with the wrist raised (ViSP's inverse kinematics puts it there at once).
    viper.set_fMo(viper.get_fMc(vpColVector({0, -M_PI / 2, M_PI, 0, 0.7, 0})));
    viper.initialiseCameraRelativeToObject(vpHomogeneousMatrix());
    vservo::ServoRobot robot;
    robot.actuator = std::make_unique<vservo::VpRobotActuator>(viper, viper.timing());
    // Its reference frame placed so that its camera, where the simulator starts, is the PA10's at q0.
    const vpHomogeneousMatrix world_T_camera =
        vservo::make_robot(vservo::RobotKind::pa10, vservo::pa10_start_configuration()).state().world_T_camera;
    const vpHomogeneousMatrix reference_T_camera = viper.get_fMc(robot.actuator->getPosition().joints);
    // Planned within the simulator's limits, 1e-3 rad off each end of the joints' ranges.
    robot.model = std::make_shared<const vservo::ViSPArmModel<vpViper850>>(
        viper, world_T_camera * reference_T_camera.inverse(), viper.getMaxRotationVelocity(), 1e-3);

    // The library's defaults, with a fixed detection delay of 3 ms (the move takes dt - tau).
    vservo::ClosedLoopOptions options;
    options.camera = camera;
    options.robot = vservo::RobotKind::viper850;
    options.tau = 0.003;
    const vservo::LoopRun run = vservo::run_closed_loop(motion, artwork, renderer, *detector, robot, options);

    for (const vservo::LoopStep &step : run.steps) {
      if (step.step % 10 == 0)
        std::cout << "t = " << step.t << " s: " << (step.found ? "found" : "NOT FOUND") << ", error "
                  << step.err_max_px << " px, max |qd|/limit " << step.velocity_ratio << std::endl;
    }
    const vservo::LoopSummary &s = run.summary;
    std::cout << "Viper 850 on " << s.motion << " (" << run.steps.size() << " steps): max error " << s.max_err_px
              << " px, rms " << s.rms_err_px << " px, lost frames " << s.lost_frames << ", max |qd|/limit "
              << s.max_velocity_ratio << ", " << (s.tracked ? "tracked" : "LOST") << std::endl;
    return s.tracked && s.max_velocity_ratio <= 1 + 1e-9 ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch (const vpException &e) {
    std::cerr << "ViSP error: " << e.getMessage() << std::endl;
  } catch (const std::exception &e) {
    std::cerr << "Error: " << e.what() << std::endl;
  }
  return EXIT_FAILURE;
}
