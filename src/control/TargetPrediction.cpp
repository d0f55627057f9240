// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/control/TargetPrediction.h>

#include <optional>

#include <opencv2/core.hpp>

#include <vservo/control/RigidMotion.h>
#include <vservo/core/NameTable.h>

namespace vservo {
namespace {

constexpr NameTable<Prediction, 4> kPredictionNames{{{Prediction::none, "none"},
                                                     {Prediction::feed_forward, "ff"},
                                                     {Prediction::pose, "pose"},
                                                     {Prediction::adaptive, "adaptive"}}};

cv::Point3d world(const vpPoint &p) { return {p.get_oX(), p.get_oY(), p.get_oZ()}; }

vpPoint point(const cv::Point3d &p) { return vpPoint(p.x, p.y, p.z); }

std::vector<vpPoint> moved_on(const std::vector<vpPoint> &previous, const std::vector<vpPoint> &seen)
{
  std::vector<vpPoint> next;
  for (std::size_t i = 0; i < seen.size(); ++i)
    next.push_back(point(2.0 * world(seen[i]) - world(previous[i])));
  return next;
}

// The rigid motion previous -> seen applied once more to `seen`. Fewer than three points, or
// collinear ones, do not fix a rotation: then each point moves on by its own displacement.
std::vector<vpPoint> moved_on_rigidly(const std::vector<vpPoint> &previous, const std::vector<vpPoint> &seen)
{
  if (const std::optional<vpHomogeneousMatrix> motion = rigid_motion(previous, seen))
    return moved_by(*motion, seen);
  return moved_on(previous, seen);
}

}  // namespace

std::vector<std::string> prediction_names() { return kPredictionNames.names(); }

Prediction parse_prediction(const std::string &name) { return kPredictionNames.parse(name, "prediction"); }

std::string prediction_name(Prediction prediction) { return kPredictionNames.name_of(prediction); }

std::vector<vpPoint> world_points(const std::vector<vpFeaturePoint> &features, const vpHomogeneousMatrix &world_T_camera)
{
  std::vector<vpPoint> points;
  for (const vpFeaturePoint &f : features) {
    const double Z = f.get_Z();
    const vpColVector in_world = world_T_camera * vpColVector({f.get_x() * Z, f.get_y() * Z, Z, 1.0});
    points.emplace_back(in_world[0], in_world[1], in_world[2]);
  }
  return points;
}

std::vector<vpPoint> TargetPredictor::predict(const std::vector<vpPoint> &seen)
{
  if (prediction_ == Prediction::adaptive)
    return adaptive_.predict(seen);
  const bool history = previous_.size() == seen.size();
  std::vector<vpPoint> next = seen;
  if (history && prediction_ == Prediction::feed_forward)
    next = moved_on(previous_, seen);
  else if (history && prediction_ == Prediction::pose)
    next = moved_on_rigidly(previous_, seen);
  previous_ = seen;
  return next;
}

}  // namespace vservo
