// Detects a marker in one image and prints its reference points p1..p4, in pixels and as the
// vpFeaturePoints (x, y, Z) a vpServo task takes. Exits with 1 when the marker is not found.
//
//   detect_marker [MARKER [IMAGE]]     MARKER: color (default), thinline, thickline, texture, apriltag
//
// Without IMAGE the program renders its own view with the project's renderer: the marker's
// plate 0.5 m in front of the camera, slightly turned, on the project's background. (x, y) are
// normalised with the project's camera; for another camera's images, set `camera` to its own.

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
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
  const char *const usage = "usage: detect_marker [MARKER [IMAGE]]\n"
                            "  MARKER: color (default), thinline, thickline, texture, apriltag\n"
                            "  IMAGE: an image file (default: a view the program renders)\n";
  if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::cout << usage;
    return EXIT_SUCCESS;
  }
  if (argc > 3) {
    std::cerr << usage;
    return EXIT_FAILURE;
  }
  try {
    const std::string marker = argc > 1 ? argv[1] : "color";
    std::string image_name = argc > 2 ? argv[2] : "";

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
    if (!detection.found) {
      std::cout << "No " << marker << " marker in " << image_name << std::endl;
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
    return EXIT_SUCCESS;
  } catch (const vpException &e) {
    std::cerr << "ViSP error: " << e.getMessage() << std::endl;
  } catch (const std::exception &e) {
    std::cerr << "Error: " << e.what() << std::endl;
  }
  return EXIT_FAILURE;
}
