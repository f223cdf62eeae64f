// Reading indentation curves: unit conversion, several curves per file, ramp and hold detection,
// and a one-line "file:line: what" message for every kind of bad input.
#include "forward/ParameterFile.h"
#include "inverse/indentation/IndentationCsv.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace jointcal;

namespace
{
  std::string write(const std::string &name, const std::string &text)
  {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
  }

  // A ramp to 1 µm over 4 samples, then a hold of `hold` samples.
  std::string ramp_hold(unsigned int hold, const std::string &curve = "")
  {
    std::string text;
    const double depth[] = {0, 0.25, 0.5, 0.75, 1.0};
    for (unsigned int i = 0; i < 5 + hold; ++i)
      text += std::to_string(i) + "," + std::to_string(i < 5 ? depth[i] : 1.0) + "," +
              std::to_string(i < 5 ? 0.2 * i : 0.8 - 0.01 * (i - 4)) + (curve.empty() ? "" : "," + curve) + "\n";
    return text;
  }

  std::string error_of(const std::string &name, const std::string &text, std::size_t min_hold = 3)
  {
    try
      {
        auto curves = read_indentation_csv(write(name, text));
        for (auto &c : curves)
          find_ramp_and_hold(c, {}, min_hold);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "no error";
  }
} // namespace

TEST(IndentationCsv, ConvertsUnitsAndSplitsCurves)
{
  const std::string file = write("units.csv", "# a comment\ntime_ms,depth_nm,force_mN,curve\n"
                                              "0,0,0,A\n1000,500,0.002,A\n0,0,0,B\n500,250,0.001,B\n");
  const auto curves = read_indentation_csv(file);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].name, "A");
  EXPECT_DOUBLE_EQ(curves[0].time_s[1], 1.0);
  EXPECT_DOUBLE_EQ(curves[0].depth_um[1], 0.5);
  EXPECT_DOUBLE_EQ(curves[0].force_nN[1], 2000.0);
  EXPECT_EQ(curves[1].line[1], 6u);
}

TEST(IndentationCsv, FindsRampPeakAndHold)
{
  auto curves = read_indentation_csv(write("rh.csv", "time_s,depth_um,force_uN\n" + ramp_hold(20)));
  find_ramp_and_hold(curves[0], {}, 10);
  const IndentationCurve &c = curves[0];
  EXPECT_EQ(c.contact, 1u);
  EXPECT_EQ(c.peak, 4u);
  EXPECT_EQ(c.hold_samples(), 20u);
  EXPECT_NEAR(c.ramp_rate_um_per_s, 0.25, 1e-12);
  EXPECT_NEAR(c.contact_time_s, 0.0, 1e-12);
  EXPECT_NEAR(c.peak_time_s, 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.peak_force_nN, 800.0);
}

TEST(IndentationCsv, BaselineAndContactPointCorrections)
{
  // 3 samples before contact at a baseline of 0.1 uN.
  std::string text = "time_s,depth_um,force_uN\n0,0,0.1\n1,0,0.1\n2,0,0.1\n";
  for (unsigned int i = 0; i < 20; ++i)
    text += std::to_string(3 + i) + "," + std::to_string(std::min(1.0, 0.25 * (i + 1))) + "," +
            std::to_string(0.1 + std::min(0.8, 0.2 * (i + 1))) + "\n";
  auto curves = read_indentation_csv(write("base.csv", text));
  CurveCorrections corrections;
  corrections.baseline_offset = true;
  find_ramp_and_hold(curves[0], corrections, 10);
  EXPECT_NEAR(curves[0].peak_force_nN, 800.0, 1e-9);
}

TEST(IndentationCsv, BadInputNamesFileAndLine)
{
  const std::string dir = testing::TempDir();
  EXPECT_EQ(error_of("h.csv", "0,0,0\n1,1,1\n"), dir + "h.csv:1: missing header row (first row is '0,0,0')");
  EXPECT_EQ(error_of("c.csv", "time_s,force_uN\n0,0\n"), dir + "c.csv:1: missing column 'depth_<unit>'");
  EXPECT_EQ(error_of("u.csv", "time_h,depth_um,force_uN\n"),
            dir + "u.csv:1: unknown unit 'h' in column 'time_h' (known: s, ms)");
  EXPECT_EQ(error_of("s.csv", "time,depth_um,force_uN\n"),
            dir + "s.csv:1: column 'time' has no unit suffix (e.g. time_ms)");
  EXPECT_EQ(error_of("n.csv", "time_s,depth_um,force_uN\n0,0,0\n1,0.5,abc\n"),
            dir + "n.csv:3: column 'force_uN': 'abc' is not a number");
  EXPECT_EQ(error_of("nan.csv", "time_s,depth_um,force_uN\n0,0,0\n1,nan,1\n"),
            dir + "nan.csv:3: column 'depth_um': 'nan' is not finite");
  EXPECT_EQ(error_of("inf.csv", "time_s,depth_um,force_uN\n0,0,inf\n"),
            dir + "inf.csv:2: column 'force_uN': 'inf' is not finite");
  EXPECT_EQ(error_of("t.csv", "time_s,depth_um,force_uN,curve\n0,0,0,A\n1,1,1,A\n1,1,1,A\n"),
            dir + "t.csv:4: time 1 does not increase in curve 'A'");
  EXPECT_EQ(error_of("d.csv", "time_s,depth_um,force_uN\n0,-0.1,0\n"),
            dir + "d.csv:2: negative depth -0.1 in column 'depth_um'");
  EXPECT_EQ(error_of("w.csv", "time_s,depth_um,force_uN\n0,0\n"), dir + "w.csv:2: 2 cells, the header has 3");
  EXPECT_EQ(error_of("few.csv", "time_s,depth_um,force_uN\n" + ramp_hold(2), 3),
            dir + "few.csv:8: curve '" + dir + "few.csv': 2 hold samples; the fit needs at least 3");
  EXPECT_EQ(error_of("nohold.csv", "time_s,depth_um,force_uN,curve\n0,0,0,X\n1,0.5,1,X\n2,1,2,X\n"),
            dir + "nohold.csv:4: curve 'X': no hold: the depth rises until the last sample");
  EXPECT_EQ(error_of("nocontact.csv", "time_s,depth_um,force_uN,curve\n0,0,0,X\n1,0,0,X\n"),
            dir + "nocontact.csv:3: curve 'X': the depth never exceeds the contact point: no contact");
  EXPECT_EQ(error_of("empty.csv", "time_s,depth_um,force_uN\n"), dir + "empty.csv:1: no data rows after the header");
  EXPECT_EQ(error_of("missing/none.csv", ""), dir + "missing/none.csv: cannot open the file");
}

TEST(IndentationCsv, MetadataSidecar)
{
  auto curves = read_indentation_csv(write("m.csv", "time_s,depth_um,force_uN,curve\n" + ramp_hold(3, "A") + ramp_hold(3, "B")));
  read_curve_metadata(write("m.json", R"({"indenter_radius_um": 50, "curves": {"B": {"sample_thickness_um": 800}}})"), curves);
  EXPECT_DOUBLE_EQ(curves[0].metadata.indenter_radius_um, 50);
  EXPECT_DOUBLE_EQ(curves[1].metadata.sample_thickness_um, 800);
  EXPECT_DOUBLE_EQ(curves[0].metadata.sample_thickness_um, 0);
  try
    {
      read_curve_metadata(write("bad.json", R"({"radius": 50})"), curves);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), testing::TempDir() + "bad.json: unknown key 'radius' (known: indenter_radius_um, "
                                                            "sample_thickness_um, contact_point_um, baseline_force_uN)");
    }
}
