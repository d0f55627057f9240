// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Exact projections as the servo loop's image source: no image and no detector, the servoed
// points' exact image coordinates through the true camera, optionally with pixel noise and
// dropped frames (single drops and bursts), all drawn from one seeded generator so a run repeats
// exactly.

#include <random>

#include <vservo/features/ServoedPoints.h>
#include <vservo/loop/ImageSource.h>
#include <vservo/sim/MotionFile.h>

namespace vservo {

/// What spoils the exact measurement. The defaults spoil nothing.
struct MeasurementNoise {
  double pixel_sigma = 0;      ///< Gaussian noise added to u and v of every point, pixels
  double drop_probability = 0; ///< a frame is dropped with this probability
  double burst_probability = 0;  ///< a burst of dropped frames starts with this probability per frame
  int burst_min = 10;          ///< a burst drops from burst_min to burst_max frames (uniform)
  int burst_max = 39;
  unsigned seed = 0;
};

class ExactProjections final : public ImageSource {
public:
  /// Frame k is the marker at pose k of `motion` (one frame per pose) seen through `camera`:
  /// each of `points` projected (noise is added in pixels, then the camera's intrinsics are
  /// removed), a frame with a point behind the camera not measured. The first frame, which
  /// gives the desired features, is never dropped. `motion` must outlive it.
  ExactProjections(const MarkerMotion &motion, const CameraModel &camera, const ServoedPoints &points,
                   const MeasurementNoise &noise = {});

  std::optional<Acquisition> acquire(std::size_t k, const vpHomogeneousMatrix &world_T_camera) override;
  std::size_t expected_frames() const override { return motion_.world_T_marker.size(); }
  std::string name() const override { return motion_.name; }

  int dropped_frames() const { return dropped_; }  ///< by the noise (not those behind the camera)

private:
  bool dropped();

  const MarkerMotion &motion_;
  CameraModel camera_;
  std::vector<vpColVector> points_;
  MeasurementNoise noise_;
  std::mt19937 rng_;
  int burst_left_ = 0;
  int dropped_ = 0;
};

}  // namespace vservo
