// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Where the servoed points will be when the next image is taken: the delay compensation.
// The points are kept in the world frame, so the arm's own motion between two images does not
// look like motion of the target.

#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPoint.h>
#include <visp3/visual_features/vpFeaturePoint.h>

#include <vservo/control/AdaptivePrediction.h>

namespace vservo {

/// none: the points stay where this image saw them. ff (feed-forward): each point moves on by
/// its displacement since the previous image. pose: the point set moves on rigidly by the
/// motion it made since the previous image (a constant-velocity extrapolation of the marker's
/// pose: R_next = R R_prev^T R, as for a constant rotation rate about a fixed axis). adaptive:
/// the constant-velocity or the constant-acceleration extrapolation of the point set's rigid
/// motion, whichever has predicted the recent images better (AdaptivePrediction.h).
enum class Prediction { none, feed_forward, pose, adaptive };

std::vector<std::string> prediction_names();  ///< "none", "ff", "pose", "adaptive"
Prediction parse_prediction(const std::string &name);
std::string prediction_name(Prediction prediction);

/// The 3-D points behind features seen from `world_T_camera`: each feature's normalised (x, y)
/// back-projected to its depth Z, as world-frame vpPoints (oX, oY, oZ).
std::vector<vpPoint> world_points(const std::vector<vpFeaturePoint> &features, const vpHomogeneousMatrix &world_T_camera);

class TargetPredictor {
public:
  explicit TargetPredictor(Prediction prediction) : prediction_(prediction) {}

  /// The points (world frame) expected one image period after `seen`, which are this image's
  /// points in a fixed order. The first call, and the first after forget(), returns `seen`.
  std::vector<vpPoint> predict(const std::vector<vpPoint> &seen);

  /// Drops the history (the marker was lost: its last motion says nothing of the next).
  void forget()
  {
    previous_.clear();
    adaptive_.forget();
  }

private:
  Prediction prediction_;
  std::vector<vpPoint> previous_;
  AdaptivePrediction adaptive_;
};

}  // namespace vservo
