// SPDX-License-Identifier: GPL-2.0-or-later
// The option parser every command and benchmark binary uses.
#include <vservo/io/CommandLine.h>

#include <stdexcept>

#include <gtest/gtest.h>

namespace {

using vservo::cli::CommandLine;
using vservo::cli::UsageError;

CommandLine markers_command(bool optional)
{
  CommandLine cl("test", "a command with a repeated option");
  cl.repeated("marker", "NAME", "a marker", optional).value("dt", "S", "time step", "0.05");
  return cl;
}

TEST(CommandLine, RequiredRepeatedOptionMustBeGiven)
{
  CommandLine cl = markers_command(false);
  EXPECT_THROW(cl.parse({}), UsageError);
}

TEST(CommandLine, OptionalRepeatedOptionMayBeAbsent)
{
  CommandLine cl = markers_command(true);
  ASSERT_TRUE(cl.parse({}));
  EXPECT_TRUE(cl.all("marker").empty());
  EXPECT_EQ(cl.text("dt"), "0.05");
  EXPECT_NE(cl.help().find("[--marker NAME]..."), std::string::npos);
}

TEST(CommandLine, RepeatedOptionKeepsEveryValueInOrder)
{
  CommandLine cl = markers_command(true);
  ASSERT_TRUE(cl.parse({"--marker", "color", "--marker=texture", "--dt", "0.1"}));
  EXPECT_EQ(cl.all("marker"), (std::vector<std::string>{"color", "texture"}));
  EXPECT_DOUBLE_EQ(cl.number("dt"), 0.1);
}

TEST(CommandLine, AnOptionDeclaredTwiceIsAProgrammingError)
{
  CommandLine value("test", "two --gain options");
  value.value("gain", "G", "illumination gain", "1");
  EXPECT_THROW(value.value("gain", "G", "servo gain", "1"), std::logic_error);
  EXPECT_THROW(value.flag("gain", "a switch"), std::logic_error);
  EXPECT_THROW(value.repeated("gain", "G", "several gains"), std::logic_error);
  ASSERT_TRUE(value.parse({}));
  EXPECT_EQ(value.text("gain"), "1");
}

TEST(CommandLine, SingleValueOptionGivenTwiceIsAnError)
{
  CommandLine cl = markers_command(true);
  EXPECT_THROW(cl.parse({"--dt", "0.1", "--dt", "0.2"}), UsageError);
}

TEST(CommandLine, UsageAndErrorsNameTheCommandAsItIsRun)
{
  CommandLine sub("detect", "a vservo command");
  EXPECT_EQ(sub.help().rfind("usage: vservo detect", 0), 0u);
  CommandLine program("vservo_bench", "a program of its own", "");
  EXPECT_EQ(program.help().rfind("usage: vservo_bench", 0), 0u);
  try {
    program.parse({"--bogus"});
    FAIL() << "an unknown option must throw";
  } catch (const UsageError &e) {
    EXPECT_NE(std::string(e.what()).find("(see vservo_bench --help)"), std::string::npos) << e.what();
  }
}

TEST(CommandLine, DoubleDashEndsTheOptions)
{
  CommandLine cl("detect", "positionals after --");
  cl.value("out", "FILE", "output").positionals("INPUT", "inputs", 1);
  ASSERT_TRUE(cl.parse({"--out", "x.csv", "--", "--out", "-odd.png", "--help", "--"}));
  EXPECT_EQ(cl.text("out"), "x.csv");
  EXPECT_EQ(cl.positional_values(), (std::vector<std::string>{"--out", "-odd.png", "--help", "--"}));
}

TEST(CommandLine, OneOfRefusesOtherValuesAndListsTheChoicesInTheHelp)
{
  CommandLine cl("track", "choices");
  cl.value("points", "1|2|3", "tracked points").one_of({"1", "2", "3"});
  try {
    cl.parse({"--points", "4"});
    FAIL() << "4 is not a choice";
  } catch (const UsageError &e) {
    EXPECT_STREQ(e.what(), "track: --points must be one of 1, 2, 3, got '4'");
  }
  CommandLine ok("track", "choices");
  ok.value("points", "1|2|3", "tracked points").one_of({"1", "2", "3"});
  ASSERT_TRUE(ok.parse({"--points=2"}));
  EXPECT_EQ(ok.text("points"), "2");
  EXPECT_NE(ok.help().find("tracked points (required; one of 1, 2, 3)"), std::string::npos) << ok.help();
}

TEST(CommandLine, AnEmptyDefaultIsNotPrintedAndRequiredOptionsAreNotBracketed)
{
  CommandLine cl("servo", "defaults");
  cl.value("video", "FILE", "video file", "").value("out", "DIR", "output directory");
  const std::string help = cl.help();
  EXPECT_EQ(help.find("(default: )"), std::string::npos) << help;
  EXPECT_NE(help.find("usage: vservo servo [--video FILE] --out DIR"), std::string::npos) << help;
  EXPECT_NE(help.find("output directory (required)"), std::string::npos) << help;
}

TEST(CommandLine, AnAliasIsTheOptionUnderItsOlderName)
{
  CommandLine cl("servo", "aliases");
  cl.value("light-gain", "G", "illumination gain", "1").alias("gain");
  ASSERT_TRUE(cl.parse({"--gain", "0.5"}));
  EXPECT_EQ(cl.text("light-gain"), "0.5");
  EXPECT_NE(cl.help(200).find("--gain: its older name, still accepted"), std::string::npos) << cl.help(200);
  CommandLine both("servo", "aliases");
  both.value("light-gain", "G", "illumination gain", "1").alias("gain");
  EXPECT_THROW(both.parse({"--gain", "0.5", "--light-gain", "0.7"}), UsageError);
  EXPECT_THROW(both.value("gain", "G", "a second gain"), std::logic_error);
}

TEST(CommandLine, AValueAliasIsReadAsItsNewNameAndListedInTheHelp)
{
  CommandLine cl("servo", "value aliases");
  cl.value("robot", "pa10|free-camera", "the robot", "pa10").value_alias("camera", "free-camera");
  ASSERT_TRUE(cl.parse({"--robot", "camera"}));
  EXPECT_EQ(cl.text("robot"), "free-camera");
  EXPECT_EQ(cl.choice("robot", {"pa10", "free-camera"}), "free-camera");
  EXPECT_NE(cl.help(200).find("camera: the older name of free-camera, still accepted"), std::string::npos)
      << cl.help(200);
}

TEST(CommandLine, StandardInputIsReadByOneOptionAtMost)
{
  const auto command = [] {
    CommandLine cl("eval", "two inputs");
    cl.value("detections", "FILE", "detections").standard_input().value("gt", "FILE", "truth").standard_input();
    cl.value("out", "FILE", "output", "o.csv").standard_output();
    return cl;
  };
  CommandLine one = command();
  ASSERT_TRUE(one.parse({"--detections", "-", "--gt", "gt.csv", "--out", "-"}));
  EXPECT_EQ(one.text("detections"), "-");
  const std::string help = one.help(200);
  EXPECT_NE(help.find("detections (required; - = standard input)"), std::string::npos) << help;
  EXPECT_NE(help.find("output (- = standard output; default: o.csv)"), std::string::npos) << help;
  CommandLine two = command();
  try {
    two.parse({"--detections", "-", "--gt", "-"});
    ADD_FAILURE() << "two options read standard input";
  } catch (const UsageError &e) {
    EXPECT_STREQ(e.what(), "eval: --detections, --gt name standard input (-), which only one of them can read");
  }
}

}  // namespace

