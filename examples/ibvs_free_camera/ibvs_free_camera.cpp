// SPDX-License-Identifier: GPL-2.0-or-later
// Image-based visual servoing of a free-flying camera on a rendered marker. Each iteration
// renders what the camera (ViSP's vpSimulatorCamera) sees, the colour-marker detector finds the
// marker's four points, they become vpFeaturePoints, and a vpServo task gives the camera
// velocity that moves them to where they are seen from the desired pose, 0.5 m in front of the
// plate. Exits with 0 once the largest point error is below 0.5 px, within 100 iterations.

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/vs/vpServo.h>

#include <vservo/features/color/ColorMarkerDetector.h>
#include <vservo/features/FeatureAdapters.h>
#include <vservo/sim/BackgroundTexture.h>
#include <vservo/camera/CameraModel.h>
#include <vservo/sim/MarkerTextures.h>
#include <vservo/sim/Scene.h>
#include <vservo/sim/SceneRenderer.h>

int main()
{
  try {
    // The project's camera: 1024 x 768 pixels, f = 823 px, principal point at the image centre.
    const vservo::CameraModel camera = vservo::course_camera();
    const vservo::MarkerArtwork artwork = vservo::make_marker_artwork(vservo::MarkerKind::color);
    vservo::SceneRenderer renderer(camera, artwork.image, vservo::draw_default_background());
    vservo::ColorMarkerDetector detector;
    const vpHomogeneousMatrix wMo = vservo::marker_start_pose();  // the marker stays there

    // Desired pose: the plate 0.5 m ahead, facing the camera; start: further, aside, turned.
    const vpHomogeneousMatrix cdMo(0, 0, 0.5, M_PI, 0, 0);
    const vpHomogeneousMatrix cMo = vpHomogeneousMatrix(0.08, -0.05, 0.7, M_PI, 0, 0) *
                                    vpHomogeneousMatrix(0, 0, 0, vpMath::rad(10), vpMath::rad(-15), vpMath::rad(30));

    // The desired features: the points as detected from the desired pose.
    vpImage<vpRGBa> I;
    renderer.render(wMo * cdMo.inverse(), wMo, I);
    const vservo::MarkerDetection desired = detector.detect(I);
    if (!desired.found)
      throw vpException(vpException::fatalError, "no marker seen from the desired pose");
    const double Z = 0.5;  // every point's depth, taken as the desired one: the task needs it only roughly
    std::vector<vpFeaturePoint> pd = vservo::to_feature_points(desired, camera.parameters, Z);
    std::vector<vpFeaturePoint> p = pd;  // the current features; vpServo keeps references to both
    vpServo task;
    task.setServo(vpServo::EYEINHAND_CAMERA);
    task.setInteractionMatrixType(vpServo::CURRENT);
    task.setLambda(1.0);
    for (size_t i = 0; i < p.size(); i++)
      task.addFeature(p[i], pd[i]);

    vpSimulatorCamera robot;
    robot.setSamplingTime(0.1);
    robot.setPosition(wMo * cMo.inverse());
    for (int iter = 0; iter < 100; iter++) {
      renderer.render(robot.getPosition(), wMo, I);
      const vservo::MarkerDetection detection = detector.detect(I);
      if (!detection.found)
        throw vpException(vpException::fatalError, "marker lost at iteration %d", iter);
      const std::vector<vpFeaturePoint> s = vservo::to_feature_points(detection, camera.parameters, Z);
      double error_px = 0;
      for (size_t i = 0; i < p.size(); i++) {
        p[i].buildFrom(s[i].get_x(), s[i].get_y(), s[i].get_Z());
        error_px = std::max(error_px, vpImagePoint::distance(detection.points[i], desired.points[i]));
      }
      if (iter % 5 == 0)
        std::cout << "iteration " << iter << ": largest point error " << error_px << " px" << std::endl;
      if (error_px < 0.5) {
        const vpHomogeneousMatrix cdMc = cdMo * (robot.getPosition().inverse() * wMo).inverse();
        std::cout << "converged at iteration " << iter << " (" << error_px << " px): the camera is "
                  << 1000 * cdMc.getTranslationVector().frobeniusNorm() << " mm from the desired pose" << std::endl;
        return EXIT_SUCCESS;
      }
      robot.setVelocity(vpRobot::CAMERA_FRAME, task.computeControlLaw());
    }
    std::cout << "not converged in 100 iterations" << std::endl;
  } catch (const std::exception &e) {  // vpException is a std::exception
    std::cerr << "Error: " << e.what() << std::endl;
  }
  return EXIT_FAILURE;
}
