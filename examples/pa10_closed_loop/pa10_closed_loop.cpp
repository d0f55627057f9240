// SPDX-License-Identifier: GPL-2.0-or-later
// The PA10 closed loop: the arm's camera sees the rendered marker move along a motion file, the
// marker's detector finds its points, and a vpServo task moves the seven joints to keep them
// where the first frame saw them. Prints the true tracking error (exact projections against
// their targets) every 10 steps and in summary; exits with 1 when tracking was lost (a frame
// without the marker, a point out of view, or one further than options.lost_px off target).
//
//   pa10_closed_loop [MARKER [MOTION_FILE [STEPS]]]
//
// MARKER: color (default), thinline, thickline, texture, apriltag. MOTION_FILE: the marker's
// poses (default: vservo's motions/fast.txt, from <prefix>/share/vservo installed, from the source
// tree's data/ in vservo's build). STEPS: the first STEPS poses only.

#include <charconv>
#include <cstddef>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <visp3/core/vpException.h>

#include <vservo/features/DetectorFactory.h>
#include <vservo/loop/ClosedLoop.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/MotionFile.h>
#include <vservo/sim/SceneRenderer.h>

namespace {

const char *const usage = "usage: pa10_closed_loop [MARKER [MOTION_FILE [STEPS]]]\n"
                          "  MARKER: color (default), thinline, thickline, texture, apriltag\n"
                          "  MOTION_FILE: the marker's poses (default: vservo's motions/fast.txt)\n"
                          "  STEPS: run the first STEPS poses only (a whole number >= 1)\n";

std::size_t parse_steps(const std::string &text)
{
  std::size_t steps = 0;
  const char *const end = text.data() + text.size();
  const std::from_chars_result parsed = std::from_chars(text.data(), end, steps);
  if (parsed.ec != std::errc() || parsed.ptr != end || steps == 0)
    throw std::invalid_argument("STEPS must be a whole number >= 1, got '" + text + "'");
  return steps;
}

}  // namespace

int main(int argc, char **argv)
{
  if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::cout << usage;
    return EXIT_SUCCESS;
  }
  if (argc > 4) {
    std::cerr << usage;
    return EXIT_FAILURE;
  }
  try {
    const std::string marker = argc > 1 ? argv[1] : "color";
    const std::string motion_file = argc > 2 ? argv[2] : VSERVO_EXAMPLE_DATA_DIR "/motions/fast.txt";
    vservo::MarkerMotion motion = vservo::load_motion_file(motion_file);
    const std::size_t steps = argc > 3 ? parse_steps(argv[3]) : motion.world_T_marker.size();
    if (steps < motion.world_T_marker.size()) {
      motion.poses.resize(steps);
      motion.world_T_marker.resize(steps);
    }

    // The project's camera: 1024 x 768 pixels, f = 823 px, principal point at the image centre.
    const vservo::CameraModel camera = vservo::course_camera();
    const vservo::MarkerArtwork artwork = vservo::make_marker_artwork(vservo::parse_marker_kind(marker));
    vservo::SceneRenderer renderer(camera, artwork.image, vservo::draw_default_background());
    const std::unique_ptr<vservo::MarkerDetector> detector = vservo::make_detector(marker);

    // The library's defaults: the PA10 from its start configuration, 4 points, dt = 0.05 s per
    // pose, no detection delay, the features' depth 0.5 m.
    vservo::ClosedLoopOptions options;
    options.camera = camera;
    options.robot = vservo::RobotKind::pa10;
    const vservo::LoopRun run = vservo::run_closed_loop(motion, artwork, renderer, *detector, options);

    for (const vservo::LoopStep &step : run.steps) {
      if (step.step % 10 == 0)
        std::cout << "t = " << step.t << " s: " << (step.found ? "found" : "NOT FOUND") << ", error "
                  << step.err_max_px << " px, max |qd|/limit " << step.velocity_ratio << std::endl;
    }
    const vservo::LoopSummary &s = run.summary;
    std::cout << s.marker << " marker on " << s.motion << " (" << run.steps.size() << " steps): max error "
              << s.max_err_px << " px, rms " << s.rms_err_px << " px, lost frames " << s.lost_frames << ", "
              << (s.tracked ? "tracked" : "LOST") << std::endl;
    return s.tracked ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch (const vpException &e) {
    std::cerr << "ViSP error: " << e.getMessage() << std::endl;
  } catch (const std::exception &e) {
    std::cerr << "Error: " << e.what() << std::endl;
  }
  return EXIT_FAILURE;
}
