// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// DIR/conditions.csv of `vservo synth`: what each synthetic frame shows, beside its ground truth.
// frame,visible,u_px,v_px,distance_m,roll_deg,tilt_x_deg,tilt_y_deg,gain,gradient,gamma,
// blur_sigma_px,motion_blur_px,noise_sigma,jpeg_quality,occluded,out_of_view,plate_in_view,
// occluded_fraction (the fractions of the plate's projected area inside the image and under occluders)

#include <ostream>

#include <string>

#include <vservo/io/CsvColumns.h>
#include <vservo/io/GroundTruth.h>
#include <vservo/io/OutputFiles.h>
#include <vservo/synth/SequencePlan.h>

namespace vservo {

/// The columns of conditions.csv, and its header line.
CsvColumns conditions_columns();
std::string conditions_header();

void write_conditions_row(std::ostream &out, const PlannedFrame &frame, const GroundTruthFrame &truth);

/// The files `vservo synth` writes into its output directory: ground_truth.csv,
/// conditions.csv and the frames (*.png).
std::vector<OutputKind> synth_output_kinds();

}  // namespace vservo
