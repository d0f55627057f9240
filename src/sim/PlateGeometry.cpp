// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/sim/PlateGeometry.h>

#include <vservo/camera/CameraProjection.h>

namespace vservo {

std::array<vpColVector, 4> simulator_corners(const Plate &plate)
{
  const double right = plate.artwork_size.width - 1.0;
  const double bottom = plate.artwork_size.height - 1.0;
  return {plate_point(plate, {0, 0}), plate_point(plate, {right, 0}), plate_point(plate, {right, bottom}),
          plate_point(plate, {0, bottom})};
}

bool project_plate_point(const vpCameraParameters &camera, const vpHomogeneousMatrix &camera_T_plate,
                         const vpColVector &point_in_plate, cv::Point2d &pixel)
{
  vpColVector homogeneous(4);
  for (unsigned i = 0; i < 3; ++i)
    homogeneous[i] = point_in_plate[i];
  homogeneous[3] = 1.0;
  const vpColVector in_camera = camera_T_plate * homogeneous;
  return project_to_pixel(camera, in_camera, pixel.x, pixel.y);
}

cv::Matx33d artwork_to_image(const vpCameraParameters &camera, const vpHomogeneousMatrix &camera_T_plate,
                             const Plate &plate)
{
  const cv::Matx33d K = camera_matrix(camera);
  // A point (x, y, 0) of the plate maps to K [r1 r2 t] (x, y, 1).
  const cv::Matx33d Rt(camera_T_plate[0][0], camera_T_plate[0][1], camera_T_plate[0][3],  //
                       camera_T_plate[1][0], camera_T_plate[1][1], camera_T_plate[1][3],  //
                       camera_T_plate[2][0], camera_T_plate[2][1], camera_T_plate[2][3]);
  const cv::Matx33d H = K * Rt * artwork_to_plate(plate);
  return H * (1.0 / H(2, 2));
}

}  // namespace vservo
