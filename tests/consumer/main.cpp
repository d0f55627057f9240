// SPDX-License-Identifier: GPL-2.0-or-later
// The installed vservo's colour-marker detector, with the installed parameter file, on a marker
// drawn here at a known place: exits 0 when it finds the four disc centres where they were drawn.
// It also takes the default camera (module camera, which features brings along).
// usage: vservo_consumer <prefix>/share/vservo/config/color.yml

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>

#include <opencv2/imgproc.hpp>

#include <vservo/Version.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/features/color/ColorMarkerLayout.h>
#include <vservo/features/DetectorFactory.h>

namespace {

// The artwork (250 x 250 px) scaled and shifted into a 640 x 480 frame.
constexpr double kScale = 1.6;
const cv::Point2d kOffset(150.5, 40.25);

cv::Point2d to_image(const cv::Point2d &artwork) { return kOffset + kScale * artwork; }

// A disc drawn with 8 fractional bits, so its centre is not rounded to a pixel.
void draw_disc(cv::Mat &image, const cv::Point2d &centre, double radius, const cv::Scalar &bgr)
{
  constexpr int kShift = 8;
  const double unit = 1 << kShift;
  cv::circle(image, cv::Point(cvRound(centre.x * unit), cvRound(centre.y * unit)), cvRound(radius * unit), bgr,
             cv::FILLED, cv::LINE_AA, kShift);
}

cv::Mat draw_marker()
{
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(image, to_image({0, 0}), to_image({250, 250}), cv::Scalar(40, 160, 40), cv::FILLED);
  const auto &points = vservo::color_marker::kArtworkPoints;
  for (size_t i = 0; i < points.size(); ++i) {
    const cv::Scalar colour = (i == 0) ? cv::Scalar(40, 40, 200) : cv::Scalar(200, 60, 40);  // red p1, blue p2..p4
    draw_disc(image, to_image(points[i]), kScale * vservo::color_marker::kDiscRadius, colour);
  }
  return image;
}

}  // namespace

int main(int argc, char **argv)
{
  if (argc != 2) {
    std::fprintf(stderr, "usage: vservo_consumer <color.yml>\n");
    return 2;
  }
  try {
    std::printf("vservo %s\n", VSERVO_VERSION_STRING);
    const vservo::CameraModel camera = vservo::course_camera();
    vservo::check_pinhole_camera(camera, "vservo_consumer");
    std::printf("course camera: %d x %d px\n", camera.image_size.width, camera.image_size.height);
    const std::unique_ptr<vservo::MarkerDetector> detector = vservo::make_detector("color", argv[1]);
    const vservo::MarkerDetection detection = detector->detect(draw_marker());
    if (!detection.found || detection.points.size() != 4) {
      std::fprintf(stderr, "vservo_consumer: the drawn colour marker was not found\n");
      return 1;
    }
    constexpr double kTolerancePx = 0.5;
    int wrong = 0;
    for (size_t i = 0; i < 4; ++i) {
      const cv::Point2d drawn = to_image(vservo::color_marker::kArtworkPoints[i]);
      const double error = std::hypot(detection.points[i].get_u() - drawn.x, detection.points[i].get_v() - drawn.y);
      std::printf("p%zu: detected (%.2f, %.2f), drawn (%.2f, %.2f), error %.3f px\n", i + 1,
                  detection.points[i].get_u(), detection.points[i].get_v(), drawn.x, drawn.y, error);
      wrong += error > kTolerancePx ? 1 : 0;
    }
    if (wrong > 0) {
      std::fprintf(stderr, "vservo_consumer: %d of 4 points more than %.1f px from where they were drawn\n", wrong,
                   kTolerancePx);
      return 1;
    }
    return 0;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "vservo_consumer: error: %s\n", e.what());
    return 1;
  }
}
