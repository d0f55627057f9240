// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Exact geometry of a textured plate (features/MarkerPlate.h) seen by a camera: where a plate
// point projects, and the artwork -> image homography. This is the ground truth the renderer,
// the loop's true tracking error and the tests rely on.

#include <array>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <vservo/features/MarkerPlate.h>

namespace vservo {

/// The corners X[0..3] (top-left, top-right, bottom-right, bottom-left) that
/// vpImageSimulator::init needs: it maps them to the centres of the artwork's corner pixels.
std::array<vpColVector, 4> simulator_corners(const Plate &plate);

/// Pixel position of a point given in the plate frame; false when it lies behind the camera.
bool project_plate_point(const vpCameraParameters &camera, const vpHomogeneousMatrix &camera_T_plate,
                         const vpColVector &point_in_plate, cv::Point2d &pixel);

/// The exact homography artwork pixels -> image pixels (h33 = 1).
cv::Matx33d artwork_to_image(const vpCameraParameters &camera, const vpHomogeneousMatrix &camera_T_plate,
                             const Plate &plate);

}  // namespace vservo
