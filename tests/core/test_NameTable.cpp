// SPDX-License-Identifier: GPL-2.0-or-later
// The enum<->name tables: core/NameTable.h itself, and every table built on it read back in
// both directions, with the error text the command line shows for a name it does not know.

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/control/RobotKind.h>
#include <vservo/control/ServoController.h>
#include <vservo/control/TargetPrediction.h>
#include <vservo/core/NameTable.h>
#include "apps/LoopChoices.h"
#include <vservo/control/JointWeights.h>
#include <vservo/sim/MarkerTextures.h>

namespace vservo {
namespace {

enum class Colour { red, green, blue };

constexpr NameTable<Colour, 2> kTwoColours{{{Colour::green, "green"}, {Colour::red, "red"}}};

/// The message of the std::invalid_argument `parse` throws.
template <typename Parse>
std::string parse_error(Parse parse, const std::string &name)
{
  try {
    parse(name);
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return "no std::invalid_argument for '" + name + "'";
}

/// A table seen through its module's functions: the names in the order --help lists them, each
/// parsing to a value of its own, together exactly `values` (no two names share a value and no
/// value lacks a name), and the error for `unknown`.
template <typename Enum, typename Parse>
void expect_table(const std::vector<std::string> &names, const std::vector<std::string> &expected_names, Parse parse,
                  const std::vector<Enum> &values, const std::string &unknown, const std::string &message)
{
  EXPECT_EQ(names, expected_names);
  ASSERT_EQ(names.size(), values.size());
  std::set<Enum> parsed;
  for (const std::string &name : names)
    parsed.insert(parse(name));
  EXPECT_EQ(parsed, std::set<Enum>(values.begin(), values.end()));
  EXPECT_EQ(parse_error(parse, unknown), message);
}

TEST(NameTable, NamesValuesAndListInTableOrder)
{
  EXPECT_EQ(kTwoColours.names(), (std::vector<std::string>{"green", "red"}));
  EXPECT_EQ(kTwoColours.name_of(Colour::red), "red");
  EXPECT_EQ(kTwoColours.name_of(Colour::green), "green");
  EXPECT_EQ(kTwoColours.parse("red", "colour"), Colour::red);
  EXPECT_EQ(kTwoColours.parse("green", "colour"), Colour::green);
}

TEST(NameTable, UnknownNameListsTheValidOnes)
{
  const auto parse = [](const std::string &name) { return kTwoColours.parse(name, "colour"); };
  EXPECT_EQ(parse_error(parse, "Red"), "unknown colour 'Red'; valid: green, red");
  EXPECT_EQ(parse_error(parse, ""), "unknown colour ''; valid: green, red");
  const auto parse_listed = [](const std::string &name) { return kTwoColours.parse(name, "colour", "valid colours"); };
  EXPECT_EQ(parse_error(parse_listed, "blue"), "unknown colour 'blue'; valid colours: green, red");
}

TEST(NameTable, ValueWithoutNameIsALogicError)
{
  EXPECT_THROW(kTwoColours.name_of(Colour::blue), std::logic_error);
}

TEST(NameTable, RobotKind)
{
  const std::vector<RobotKind> all{RobotKind::pa10, RobotKind::camera, RobotKind::viper850, RobotKind::afma6,
                                   RobotKind::none};
  expect_table(robot_kind_names(), {"pa10", "camera", "viper850", "afma6", "none"}, parse_robot_kind, all, "arm",
               "unknown robot 'arm'; valid: pa10, camera, viper850, afma6, none");
  for (const RobotKind kind : all)
    EXPECT_EQ(parse_robot_kind(robot_kind_name(kind)), kind);
}

TEST(NameTable, Prediction)
{
  const std::vector<Prediction> all{Prediction::none, Prediction::feed_forward, Prediction::pose,
                                    Prediction::adaptive};
  expect_table(prediction_names(), {"none", "ff", "pose", "adaptive"}, parse_prediction, all, "feed-forward",
               "unknown prediction 'feed-forward'; valid: none, ff, pose, adaptive");
  for (const Prediction p : all)
    EXPECT_EQ(parse_prediction(prediction_name(p)), p);
  EXPECT_EQ(prediction_name(Prediction::feed_forward), "ff");
}

TEST(NameTable, StepLimit)
{
  expect_table(step_limit_names(), {"bounded", "scale", "clamp"}, parse_step_limit,
               std::vector<StepLimit>{StepLimit::bounded, StepLimit::scale, StepLimit::clamp}, "clip",
               "unknown velocity limiting 'clip'; valid: bounded, scale, clamp");
  EXPECT_EQ(parse_step_limit("scale"), StepLimit::scale);
}

TEST(NameTable, DepthSource)
{
  expect_table(cli::depth_source_names(), {"z", "pose", "true"}, cli::parse_depth_source,
               std::vector<DepthSource>{DepthSource::fixed, DepthSource::pose, DepthSource::truth}, "fixed",
               "unknown depth source 'fixed'; valid: z, pose, true");
  EXPECT_EQ(cli::parse_depth_source("z"), DepthSource::fixed);
  EXPECT_EQ(cli::parse_depth_source("true"), DepthSource::truth);
}

TEST(NameTable, PointModel)
{
  expect_table(cli::point_model_names(), {"pose", "features"}, cli::parse_point_model,
               std::vector<PointModel>{PointModel::pose, PointModel::features}, "points",
               "unknown point model 'points'; valid: pose, features");
  EXPECT_EQ(cli::parse_point_model("features"), PointModel::features);
}

TEST(NameTable, JointWeights)
{
  expect_table(joint_weights_names(), {"velocity", "sqrt-velocity", "equal"}, parse_joint_weights,
               std::vector<JointWeights>{JointWeights::equal, JointWeights::sqrt_velocity, JointWeights::velocity},
               "sqrt_velocity", "unknown joint weights 'sqrt_velocity'; valid: velocity, sqrt-velocity, equal");
  EXPECT_EQ(parse_joint_weights("sqrt-velocity"), JointWeights::sqrt_velocity);
  EXPECT_EQ(parse_joint_weights("velocity"), JointWeights::velocity);
}

TEST(NameTable, MarkerKind)
{
  const std::vector<MarkerKind> all{MarkerKind::color, MarkerKind::thinline, MarkerKind::thickline, MarkerKind::texture,
                                    MarkerKind::apriltag};
  expect_table(marker_kind_names(), {"color", "thinline", "thickline", "texture", "apriltag"}, parse_marker_kind, all,
               "colour", "unknown marker 'colour'; valid markers: color, thinline, thickline, texture, apriltag");
  for (const MarkerKind kind : all)
    EXPECT_EQ(parse_marker_kind(marker_kind_name(kind)), kind);
}

}  // namespace
}  // namespace vservo
