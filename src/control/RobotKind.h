// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Which robot carries the camera: `--robot pa10|camera|viper850|afma6|none`.

#include <string>
#include <vector>

#include <vservo/control/ServoRobot.h>
#include <vservo/robot/Pa10Model.h>

namespace vservo {

/// pa10: the arm, with its kinematics and limits. camera: a free-flying camera without joints
/// or limits, starting where the arm's camera is at the same configuration. viper850: ViSP's
/// simulated Viper 850 (vpSimulatorViper850 on its vpViper850 model), its camera starting there
/// too; it moves in real time, one sampling time per command. afma6: ViSP's simulated Afma6
/// gantry (vpSimulatorAfma6 on its vpAfma6 model), in the same way. none: no robot, the dry run:
/// a camera that stays where the arm's camera is and reports every twist it is given as
/// executed (StillCamera).
enum class RobotKind { pa10, camera, viper850, afma6, none };

std::vector<std::string> robot_kind_names();  ///< "pa10", "camera", "viper850", "afma6", "none"
RobotKind parse_robot_kind(const std::string &name);
std::string robot_kind_name(RobotKind kind);

/// The robot of `kind` with its camera where the PA10's camera is at `start_q`.
ServoRobot make_robot(RobotKind kind, const JointVector &start_q);

}  // namespace vservo
