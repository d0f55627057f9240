// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/MarkerPlate.h>

namespace vservo {

cv::Matx33d artwork_to_plate(const Plate &plate)
{
  const double sx = plate.width_m / plate.artwork_size.width;
  const double sy = plate.height_m / plate.artwork_size.height;
  // Artwork x = -0.5 is the plate's edge at -x, artwork y = -0.5 its edge at +y.
  return {sx, 0,   (0.5 - plate.artwork_size.width / 2.0) * sx,    //
          0,  -sy, -(0.5 - plate.artwork_size.height / 2.0) * sy,  //
          0,  0,   1};
}

vpColVector plate_point(const Plate &plate, const cv::Point2d &a)
{
  const cv::Vec3d p = artwork_to_plate(plate) * cv::Vec3d(a.x, a.y, 1.0);
  vpColVector point(3);
  point[0] = p[0];
  point[1] = p[1];
  point[2] = 0.0;
  return point;
}

}  // namespace vservo
