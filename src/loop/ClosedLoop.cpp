// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/loop/ClosedLoop.h>

#include <stdexcept>

#include <vservo/loop/RenderedScene.h>

namespace vservo {

LoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                        MarkerDetector &detector, const ClosedLoopOptions &options, const LoopObserver &observer)
{
  ServoRobot robot = make_robot(options.robot, options.start_q);
  return run_closed_loop(motion, artwork, renderer, detector, robot, options, observer);
}

LoopRun run_closed_loop(const MarkerMotion &motion, const MarkerArtwork &artwork, SceneRenderer &renderer,
                        MarkerDetector &detector, ServoRobot &robot, const ClosedLoopOptions &options,
                        const LoopObserver &observer)
{
  if (options.camera.image_size != renderer.image_size())
    throw std::invalid_argument("closed loop: the loop's camera takes " + std::to_string(options.camera.image_size.width) +
                                " x " + std::to_string(options.camera.image_size.height) + " px images, the renderer's " +
                                std::to_string(renderer.image_size().width) + " x " +
                                std::to_string(renderer.image_size().height) +
                                " px (ClosedLoopOptions::camera unset? course_camera() is the course's)");
  if (motion.world_T_marker.empty())
    throw std::invalid_argument("motion '" + motion.name + "' has no poses");
  RenderedScene scene(motion, renderer);
  const ServoedPoints points = servoed_marker_points(artwork, renderer.marker_plate(), options.points);
  ServoLoop loop(scene, robot, points, options, LoopDetector{detector, artwork, renderer.marker_plate()});
  return run_servo_loop(loop, observer);
}

}  // namespace vservo
