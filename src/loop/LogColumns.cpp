// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/LogColumns.h>

#include <algorithm>

#include <vservo/robot/Pa10Model.h>

namespace vservo {
namespace {

// The first columns of servo's summary.csv and limits.csv: which run the row is.
CsvColumns servo_run_key_columns()
{
  return {{"marker", "", "the marker (--marker)"},
          {"motion", "", "the motion file's name without folder and extension (standard input for --motion -)"},
          {"dt", "s", "time step per pose"},
          {"tau", "s", "detection delay (with --tau frame: the mean of the frames' delays)"},
          {"predict", "", "delay compensation (--predict)"},
          {"points", "", "servoed points (--points)"}};
}

// A pose in world: x, y, z in metres, then roll, pitch, yaw in radians (R = Rz(roll) Ry(pitch) Rx(yaw)).
void add_pose_columns(CsvColumns &columns, const std::string &prefix, const std::string &what)
{
  for (const char *axis : {"x", "y", "z"})
    columns.push_back({prefix + axis, "m", std::string(axis) + " of the " + what + "'s position in world"});
  for (const char *angle : {"roll", "pitch", "yaw"})
    columns.push_back({prefix + angle, "rad", std::string(angle) + " of the " + what +
                                                  "'s orientation in world, R = Rz(roll) Ry(pitch) Rx(yaw)"});
}

const char *robot_meaning() { return "the robot: pa10, camera (--robot free-camera), viper850 or afma6"; }

// The camera twist of the step's executed velocity, in the camera frame.
void add_camera_twist_columns(CsvColumns &columns)
{
  for (const char *axis : {"x", "y", "z"})
    columns.push_back({std::string("v") + axis, "m/s",
                       std::string("camera velocity along its ") + axis + " axis (executed, camera frame)"});
  for (const char *axis : {"x", "y", "z"})
    columns.push_back({std::string("w") + axis, "rad/s",
                       std::string("camera rotation rate about its ") + axis + " axis (executed, camera frame)"});
}

}  // namespace

CsvColumns servo_step_columns()
{
  CsvColumns columns{
      {"step", "", "step number, from 0"},
      {"t", "s", "time of the step's image (step x dt)"},
      {"found", "", "1 when the detector found the marker in the frame, else 0"},
      {"detect_ms", "ms", "the detector's measured wall time on the frame"},
      {"err_max_px", "px", "true error: the worst servoed point's exact projection against its target (empty when "
                           "a point is behind the camera)"},
      {"det_err_max_px", "px", "detector error: the worst servoed point, detected against its exact projection "
                               "(empty when not found)"}};
  add_numbered_columns(columns, "q", kPa10Joints, "rad", "angle of joint",
                       ", when the image was taken (empty for the free camera)");
  add_numbered_columns(columns, "qd", kPa10Joints, "rad/s", "rate of joint",
                       ", executed during dt - tau (empty for the free camera)");
  columns.push_back({"tau_ms", "ms", "the delay this step's move waited for"});
  columns.push_back({"unpainted_px", "", "count of the frame's pixels the renderer left unpainted"});
  add_camera_twist_columns(columns);
  return columns;
}

CsvColumns servo_summary_columns()
{
  CsvColumns columns = servo_run_key_columns();
  columns.insert(columns.end(),
                 {{"max_err_px", "px", "largest err_max_px of steps.csv"},
                  {"rms_err_px", "px", "root mean square over the steps of err_max_px"},
                  {"lost_frames", "", "frames in which the detector did not find the marker"},
                  {"tracked", "", "1 when no frame was lost and every servoed point stayed in the image within "
                                  "the lost limit, else 0"},
                  {"robot", "", robot_meaning()},
                  {"rms_err_px_after5", "px", "root mean square of err_max_px over the steps after the first 5 "
                                              "(empty for a run of 5 steps or fewer)"}});
  return columns;
}

CsvColumns servo_limits_columns()
{
  CsvColumns columns = servo_run_key_columns();
  columns.insert(columns.end(),
                 {{"joint_limit_avoidance", "", "on or off (--joint-limit-avoidance)"},
                  {"min_joint_margin", "fraction", "smallest distance of a joint to its nearer limit, as a fraction "
                                                   "of its range (0..0.5; stdout prints it in %)"},
                  {"min_margin_joint", "", "the joint of min_joint_margin, 1..7 (0 for the free camera)"},
                  {"max_velocity_ratio", "fraction", "largest abs(qd_i) / qd_max_i over the executed steps (<= 1)"},
                  {"mean_detect_ms", "ms", "mean of detect_ms over the steps"}});
  return columns;
}

CsvColumns servo_point_columns()
{
  return {{"point", "", "the servoed point's name (c, p1..p4)"},
          {"x_m", "m", "x of the point in the plate frame"},
          {"y_m", "m", "y of the point in the plate frame"},
          {"z_m", "m", "z of the point in the plate frame"}};
}

CsvColumns joint_limit_columns()
{
  return {{"joint", "", "joint number, 1..7"},
          {"q_min", "rad", "the joint's lower position limit"},
          {"q_max", "rad", "the joint's upper position limit"},
          {"qd_max", "rad/s", "the joint's velocity limit"}};
}

CsvColumns target_columns()
{
  return {{"point", "", "the point's name (c, p1..p4 for servo; the tracked points for track)"},
          {"u_px", "px", "u of the desired feature, as the first frame gave it"},
          {"v_px", "px", "v of the desired feature"},
          {"exact_u_px", "px", "u of the same point's exact projection in the first frame"},
          {"exact_v_px", "px", "v of the same point's exact projection"}};
}

CsvColumns tracking_step_columns()
{
  CsvColumns columns{{"step", "", "step number, from 0"}, {"t", "s", "time of the step (step x dt)"}};
  add_numbered_columns(columns, "q", kPa10Joints, "rad", "angle of joint",
                       ", after the step's move (empty for the free camera)");
  add_pose_columns(columns, "tool_", "tool (the camera, for the free camera)");
  add_pose_columns(columns, "cam_", "camera");
  columns.insert(columns.end(),
                 {{"err_max_px", "px", "the worst point's distance to its target once the marker moved, before the "
                                       "robot's move (empty when a point is behind the camera)"},
                  {"err_after_max_px", "px", "the same after the robot's move"},
                  {"vel_ratio_max", "fraction", "largest abs(dq_i) / (dt qd_max_i) of the requested step, before "
                                                "limiting (0 for the free camera)"},
                  {"saturated", "", "1 when the velocity limit shaped the step, else 0"}});
  add_camera_twist_columns(columns);
  return columns;
}

CsvColumns tracking_summary_columns()
{
  return {{"motion", "", "the motion file's name without folder and extension (standard input for --motion -)"},
          {"points", "", "tracked points (--points)"},
          {"dt", "s", "time step per pose"},
          {"max_err_px", "px", "largest err_max_px of the steps"},
          {"rms_err_px", "px", "root mean square over the steps of err_max_px"},
          {"max_err_after_px", "px", "largest err_after_max_px of the steps"},
          {"saturated_steps", "", "steps that the velocity limit shaped"},
          {"tracked", "", "1 when tracking was never lost (see vservo sweep in docs/cli.md), else 0"},
          {"robot", "", "the robot: pa10 or camera (--robot free-camera)"}};
}

CsvColumns sweep_columns()
{
  CsvColumns columns = tracking_summary_columns();
  columns.erase(std::remove_if(columns.begin(), columns.end(),
                               [](const CsvColumn &c) { return c.name == "max_err_after_px"; }),
                columns.end());
  return columns;
}

}  // namespace vservo
