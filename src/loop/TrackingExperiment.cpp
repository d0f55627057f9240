// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/TrackingExperiment.h>

#include <stdexcept>

#include <vservo/camera/CameraProjection.h>
#include <vservo/loop/ExactProjections.h>
#include <vservo/sim/Scene.h>

namespace vservo {

ServoedPoints tracked_servoed_points(int count)
{
  ServoedPoints points;
  for (const vpPoint &p : tracked_marker_points(count)) {
    points.names.push_back("t" + std::to_string(points.names.size() + 1));
    points.in_marker.push_back(vpColVector({p.get_oX(), p.get_oY(), p.get_oZ()}));
  }
  return points;
}

ServoLoopOptions tracking_loop_options(const TrackingOptions &options)
{
  ServoLoopOptions loop;
  loop.camera = options.camera;
  loop.dt = options.dt;
  loop.tau = 0;
  loop.robot = options.robot;
  loop.predict = Prediction::none;
  loop.depth = options.true_depth ? DepthSource::truth : DepthSource::fixed;
  loop.z = options.z;
  loop.model = PointModel::features;
  loop.joint_weights = JointWeights::equal;
  loop.step.iterations = 1;  // one image-Jacobian step per pose
  loop.step.gain = 1;
  loop.step.damping = options.damping / options.camera.parameters.get_px();  // px/rad -> normalised units
  loop.step.limit = options.limit;
  loop.step.joint_limit_avoidance = false;
  loop.lost_px = options.lost_px;
  loop.lost_rule = LostRule::stop;
  return loop;
}

LoopRun run_tracking(const MarkerMotion &motion, const TrackingOptions &options,
                     const std::function<void(std::size_t)> &progress)
{
  if (!(options.dt > 0) || !std::isfinite(options.dt))
    throw std::invalid_argument("time step dt must be a finite number > 0 s");
  if (!(options.z > 0) || !std::isfinite(options.z))
    throw std::invalid_argument("image Jacobian depth z must be a finite number > 0 m");
  if (!(options.lost_px > 0))
    throw std::invalid_argument("the lost-tracking bound must be > 0 px");
  if (motion.world_T_marker.empty())
    throw std::invalid_argument("motion " + motion.name + " has no poses");
  check_pinhole_camera(options.camera, "tracking experiment");
  const ServoedPoints points = tracked_servoed_points(options.points);
  ServoRobot robot = make_robot(options.robot, pa10_start_configuration());
  const vpHomogeneousMatrix camera_T_marker = robot.state().world_T_camera.inverse() * motion.world_T_marker.front();
  if (!project_object_points(options.camera, camera_T_marker, points.in_marker).in_image)
    throw std::runtime_error("motion " + motion.name + ": the tracked points are not all in view at the first pose");
  ExactProjections projections(motion, options.camera, points);
  ServoLoop loop(projections, robot, points, tracking_loop_options(options));
  return run_servo_loop(loop, [&](const LoopFrame &frame) {
    if (progress)
      progress(static_cast<std::size_t>(frame.step) + 1);
  });
}

}  // namespace vservo
