// SPDX-License-Identifier: GPL-2.0-or-later
// Detects a marker in one image and prints its reference points p1..p4, in pixels and as the
// vpFeaturePoints (x, y, Z) a vpServo task takes. Exits with 1 when the marker is not found.
//
//   detect_marker [--no-display] [MARKER [IMAGE]]
//                                      MARKER: color (default), thinline, thickline, texture, apriltag
//
// Without IMAGE the program renders its own view with the project's renderer: the marker's
// plate 0.5 m in front of the camera, slightly turned, on the project's background. (x, y) are
// normalised with the project's camera; for another camera's images, set `camera` to its own.
// A window (vpDisplayX) shows the image with the points and waits for a click; --no-display
// runs without it (the tests do).

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/gui/vpDisplayX.h>
#include <visp3/io/vpImageIo.h>

#include <vservo/features/DetectorFactory.h>
#include <vservo/features/FeatureAdapters.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/Scene.h>
#include <vservo/sim/SceneRenderer.h>

int main(int argc, char **argv)
{
  const char *const usage = "usage: detect_marker [--no-display] [MARKER [IMAGE]]\n"
                            "  --no-display: no window (the window needs an X display)\n"
                            "  MARKER: color (default), thinline, thickline, texture, apriltag\n"
                            "  IMAGE: an image file (default: a view the program renders)\n";
  bool display = true;
  std::vector<std::string> arguments;
  for (int i = 1; i < argc; i++) {
    const std::string argument = argv[i];
    if (argument == "-h" || argument == "--help") {
      std::cout << usage;
      return EXIT_SUCCESS;
    }
    if (argument == "--no-display")
      display = false;
    else
      arguments.push_back(argument);
  }
  if (arguments.size() > 2) {
    std::cerr << usage;
    return EXIT_FAILURE;
  }
  try {
    const std::string marker = arguments.size() > 0 ? arguments[0] : "color";
    std::string image_name = arguments.size() > 1 ? arguments[1] : "";

    // The project's camera: 1024 x 768 pixels, f = 823 px, principal point at the image centre.
    const vservo::CameraModel camera = vservo::course_camera();

    vpImage<vpRGBa> I;
    if (!image_name.empty()) {
      vpImageIo::read(I, image_name);
    } else {
      const vservo::MarkerArtwork artwork = vservo::make_marker_artwork(vservo::parse_marker_kind(marker));
      vservo::SceneRenderer renderer(camera, artwork.image, vservo::draw_default_background());
      // The plate faces the camera (turned by pi about x: its normal against the optical axis),
      // then turns about its own centre.
      const vpHomogeneousMatrix cMo = vpHomogeneousMatrix(0.02, -0.01, 0.5, M_PI, 0, 0) *
                                      vpHomogeneousMatrix(0, 0, 0, vpMath::rad(10), vpMath::rad(-8), vpMath::rad(15));
      const vpHomogeneousMatrix wMo = vservo::marker_start_pose();
      renderer.render(wMo * cMo.inverse(), wMo, I);
      image_name = "the rendered view";
    }

    const std::unique_ptr<vservo::MarkerDetector> detector = vservo::make_detector(marker);
    const vservo::MarkerDetection detection = detector->detect(I);

    vpDisplayX window;
    if (display) {
      window.init(I, 0, 0, "detect_marker: " + marker);
      vpDisplay::display(I);
      for (size_t i = 0; i < detection.points.size(); i++) {
        vpDisplay::displayCross(I, detection.points[i], 20, vpColor::red, 2);
        vpDisplay::displayText(I, detection.points[i] + vpImagePoint(-12, 8), "p" + std::to_string(i + 1), vpColor::red);
      }
      vpDisplay::displayText(I, 20, 20, detection.found ? "click to quit" : "no marker found; click to quit",
                             vpColor::yellow);
      vpDisplay::flush(I);
    }
    if (!detection.found) {
      std::cout << "No " << marker << " marker in " << image_name << std::endl;
      if (display)
        vpDisplay::getClick(I);
      return EXIT_FAILURE;
    }

    // An image holds no depth: every feature carries the distance the marker is assumed at.
    const double Z = 0.5;
    const std::vector<vpFeaturePoint> features = vservo::to_feature_points(detection, camera.parameters, Z);
    std::cout << "The " << marker << " marker in " << image_name << ":" << std::endl;
    for (size_t i = 0; i < features.size(); i++) {
      std::cout << "  p" << i + 1 << "  (u, v) = (" << detection.points[i].get_u() << ", "
                << detection.points[i].get_v() << ") px   (x, y, Z) = (" << features[i].get_x() << ", "
                << features[i].get_y() << ", " << features[i].get_Z() << ")" << std::endl;
    }
    if (display)
      vpDisplay::getClick(I);
    return EXIT_SUCCESS;
  } catch (const vpException &e) {
    std::cerr << "ViSP error: " << e.getMessage() << std::endl;
  } catch (const std::exception &e) {
    std::cerr << "Error: " << e.what() << std::endl;
  }
  return EXIT_FAILURE;
}
