#include <vservo/synth/SequenceLog.h>

#include <vservo/io/CsvCells.h>

namespace vservo {

const char *const kSequenceConditionsHeader =
    "frame,visible,u_px,v_px,distance_m,roll_deg,tilt_x_deg,tilt_y_deg,gain,gradient,gamma,blur_sigma_px,"
    "motion_blur_px,noise_sigma,jpeg_quality,occluded,out_of_view,plate_in_view,occluded_fraction";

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
