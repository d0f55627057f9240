// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A tiny hand-made pair of detections and ground truth whose evaluation figures are worked out
// by hand (the evaluation tests and `vservo eval`'s).

#include <string>

#include <vservo/eval/DetectionCsv.h>
#include <vservo/io/GroundTruth.h>

namespace vservo::test {

// Ground truth: four frames. a: trusted, points on a 100 px square; b: trusted; c: visible but
// not trusted; d: visible=0 (geometry present, marker partly outside).
inline std::string ground_truth_text()
{
  const std::string geometry = "1,0,0,0,1,0,0,0,1,150,150,100,100,200,100,200,200,100,200";
  return ground_truth_header() + "\n" + "a.png,1,1,0.99," + geometry + "\n" + "b.png,1,1,0.99," +
         geometry + "\n" + "c.png,1,0,0.90," + geometry + "\n" + "d.png,0,0,0.80," + geometry + "\n" +
         "e.png,1,1,0.99," + geometry + "\n";
}

// Detections: a off by (0.3, 0.4) = 0.5 px on every point; b: p3 off by 6 px (fails 5 px);
// c found; d found (visible=0: reported apart); e unreadable; x not in the ground truth.
inline std::string detections_text()
{
  return detection_header() + "\n" +
         "a.png,1,1.0,150.3,150.4,100.3,100.4,200.3,100.4,200.3,200.4,100.3,200.4\n"
         "b.png,1,3.0,150,150,100,100,200,100,206,200,100,200\n"
         "c.png,1,2.0,150,150,100,100,200,100,200,200,100,200\n"
         "d.png,1,2.0,150,150,100,100,200,100,200,200,100,200\n"
         "e.png,unreadable,,,,,,,,,,,\n"
         "x.png,0,4.0,,,,,,,,,,\n";
}

}  // namespace vservo::test
