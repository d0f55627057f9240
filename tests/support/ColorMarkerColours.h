// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The colours of the colour marker as the RoVi1 course's camera measures them, for the tests that paint
// its plate and discs.

#include <opencv2/core.hpp>

namespace vservo::test {

inline const cv::Vec3b kPlate(79, 105, 70), kRed(30, 48, 130), kBlue(60, 31, 27), kFoam(120, 180, 200);  // BGR

}  // namespace vservo::test
