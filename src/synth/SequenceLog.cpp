// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/synth/SequenceLog.h>

#include <vservo/io/CsvCells.h>

namespace vservo {

CsvColumns conditions_columns()
{
  return {{"frame", "", "the frame's file name, as in ground_truth.csv"},
          {"visible", "", "1 when every reference point lies inside the image, else 0"},
          {"u_px", "px", "u of where the plate's centre projects"},
          {"v_px", "px", "v of the same"},
          {"distance_m", "m", "depth of the plate's centre along the optical axis"},
          {"roll_deg", "deg", "in-plane rotation, clockwise as seen in the image"},
          {"tilt_x_deg", "deg", "out-of-plane rotation about the camera's x axis"},
          {"tilt_y_deg", "deg", "out-of-plane rotation about the camera's y axis"},
          {"gain", "", "illumination gain, multiplying every channel"},
          {"gradient", "", "illumination gradient g: one edge of the marker lit 1 + g, the opposite 1 - g times"},
          {"gamma", "", "camera response: out = 255 (in / 255)^gamma"},
          {"blur_sigma_px", "px", "Gaussian blur sigma (0 = none)"},
          {"motion_blur_px", "px", "length of the linear motion-blur path (0 = none)"},
          {"noise_sigma", "grey levels", "additive Gaussian sensor noise (0 = none)"},
          {"jpeg_quality", "", "quality 1..100 of a JPEG round trip (0 = none)"},
          {"occluded", "", "1 when an occluder lies over the marker, else 0"},
          {"out_of_view", "", "1 when the centre was moved onto an image border, else 0"},
          {"plate_in_view", "fraction", "share of the plate's area inside the image"},
          {"occluded_fraction", "fraction", "share of the plate's area an occluder covers"}};
}

std::string conditions_header() { return csv_header(conditions_columns()); }

void write_conditions_row(std::ostream &out, const PlannedFrame &f, const GroundTruthFrame &truth)
{
  const SyntheticConditions &c = f.conditions;
  out << csv::cell(f.name) << ',' << (truth.visible ? 1 : 0) << ',' << f.view.centre_px.x << ',' << f.view.centre_px.y << ','
      << f.view.distance_m << ',' << f.view.roll_deg << ',' << f.view.tilt_x_deg << ',' << f.view.tilt_y_deg << ','
      << c.sensor.illumination_gain << ',' << c.gradient << ',' << c.gamma << ',' << c.sensor.blur_sigma_px << ','
      << c.motion_blur_px << ',' << c.sensor.noise_sigma << ',' << c.jpeg_quality << ',' << (f.occluded ? 1 : 0)
      << ',' << (f.out_of_view ? 1 : 0) << ',' << f.plate_in_view << ',' << f.occluded_fraction << '\n';
}

std::vector<OutputKind> synth_output_kinds()
{
  return {csv_kind("ground_truth.csv", "frame,visible,trusted,ecc"), csv_kind("conditions.csv", "frame,visible,u_px"),
          image_kind("*.png")};
}

}  // namespace vservo
