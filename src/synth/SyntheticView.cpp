// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/synth/SyntheticView.h>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpRxyzVector.h>

#include <vservo/camera/CameraProjection.h>
#include <vservo/robot/Pa10Kinematics.h>
#include <vservo/robot/Pa10Model.h>
#include <vservo/sim/PlateGeometry.h>

namespace vservo {
namespace {

vpRotationMatrix about_x(double rad) { return vpRotationMatrix(vpRxyzVector(rad, 0, 0)); }
vpRotationMatrix about_y(double rad) { return vpRotationMatrix(vpRxyzVector(0, rad, 0)); }
vpRotationMatrix about_z(double rad) { return vpRotationMatrix(vpRxyzVector(0, 0, rad)); }

bool inside_with_margin(const cv::Size &image, const cv::Point2d &p)
{
  return p.x >= -0.5 + kVisibleMarginPx && p.x <= image.width - 0.5 - kVisibleMarginPx &&
         p.y >= -0.5 + kVisibleMarginPx && p.y <= image.height - 0.5 - kVisibleMarginPx;
}

}  // namespace

vpHomogeneousMatrix camera_T_marker(const MarkerView &view, const vpCameraParameters &camera)
{
  // Upright and facing the camera: plate x = camera x, plate y = -camera y (the artwork's y
  // runs along the plate's -y, see Plate), plate z towards the camera.
  const vpRotationMatrix upright = about_x(M_PI);
  const vpRotationMatrix R = about_z(vpMath::rad(view.roll_deg)) * about_x(vpMath::rad(view.tilt_x_deg)) *
                             about_y(vpMath::rad(view.tilt_y_deg)) * upright;
  const double z = view.distance_m;
  return vpHomogeneousMatrix(vpTranslationVector(point_at_depth(camera, view.centre_px, z)), R);
}

vpHomogeneousMatrix synthetic_world_T_camera()
{
  return world_T_camera(make_pa10_model(), pa10_start_configuration()) *
         vpHomogeneousMatrix(0.0, 0.0, -1.0, 0.0, 0.0, 0.0);
}

GroundTruthFrame exact_ground_truth(const std::string &frame, const MarkerArtwork &artwork, const CameraModel &camera,
                                    const vpHomogeneousMatrix &camera_T_plate)
{
  const Plate plate{cv::Size(static_cast<int>(artwork.image.getWidth()), static_cast<int>(artwork.image.getHeight())),
                    kMarkerPlateSizeM, kMarkerPlateSizeM};
  GroundTruthGeometry g;
  g.artwork_to_image = artwork_to_image(camera.parameters, camera_T_plate, plate);
  g.center = apply_homography(g.artwork_to_image, artwork.center);
  bool visible = true;
  for (std::size_t k = 0; k < 4; ++k) {
    const cv::Point2d &a = artwork.reference_points.at(k);
    cv::Point2d projected;
    // In front of the camera (where H alone would also map points behind it) and in view.
    visible = project_plate_point(camera.parameters, camera_T_plate, plate_point(plate, a), projected) && visible;
    g.points[k] = apply_homography(g.artwork_to_image, a);
    visible = visible && inside_with_margin(camera.image_size, g.points[k]);
  }
  GroundTruthFrame truth;
  truth.frame = frame;
  truth.visible = visible;
  truth.trusted = visible;
  truth.geometry = g;
  return truth;
}

}  // namespace vservo
