// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Fitting every curve on its own (`fit-permeability --each`): five files give the five fits that
// five runs give, a malformed file is a failed row that stops nothing, the group statistics are those
// of the rows, an interrupted run resumes without refitting, and the table holds every row.
#include "forward/MaterialParameters.h"
#include "forward/ParameterFile.h"
#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/EachCurveFit.h"
#include "inverse/indentation/IndentationReader.h"
#include "inverse/indentation/SyntheticCurve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace jointcal;

namespace
{
  MaterialParameters gel() { return MaterialParameters::from_file(JOINTCAL_SOURCE_DIR "/configs/gel.prm"); }

  // A gel curve with K0 = 10^log10_K0 µm², in the project CSV.
  std::string write_curve(const std::string &dir, unsigned int seed, double log10_K0)
  {
    MaterialParameters m = gel();
    m.initial_permeability = std::pow(10.0, log10_K0);
    Sampling s;
    s.rate_hz = 2, s.noise = 0.002, s.seed = seed;
    const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 25.0};
    const UnitInterval rule(24);
    const std::string file = dir + "/curve" + std::to_string(seed) + ".csv";
    write_indentation_csv(file,
                          {synthetic_curve("c", s, 25.0, [&](double t) {
                            return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(),
                                                             m.consolidation_coefficient(), rule);
                          })},
                          {});
    return file;
  }

  EachCurveSettings settings(const std::string &dir)
  {
    EachCurveSettings s;
    s.sources.files = curve_files_in({dir});
    s.sources.corrections = {ContactPointMethod::depth, BaselineMethod::none};
    s.start = gel();
    PermeabilityFitOptions o;
    o.profile_points = 0;
    o.threads = 1;
    s.models = {o};
    s.threads = 2;
    s.progress = false;
    s.identity = {{"test", 1}};
    return s;
  }
} // namespace

TEST(EachCurveFit, FiveFilesEqualFiveRunsAndAFailureStopsNothing)
{
  const std::string dir = testing::TempDir() + "each";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const double log10_K0[5] = {-3.2, -3.0, -2.9, -3.1, -2.8};
  std::vector<std::string> files;
  for (unsigned int i = 0; i < 5; ++i)
    files.push_back(write_curve(dir, i + 1, log10_K0[i]));
  std::ofstream(dir + "/curve9.csv") << "time_s,depth_um,force_uN\n0,0,0\n1,x,1\n";
  EachCurveSettings s = settings(dir);
  s.journal = dir + "/../each.journal";
  const nlohmann::json tree = fit_each_curve(s);
  ASSERT_EQ(tree["rows"].size(), 6u);
  EXPECT_EQ(tree["counts"]["fitted"], 5);
  EXPECT_EQ(tree["counts"]["failed"], 1);
  const nlohmann::json &bad = tree["rows"]["0005"];
  EXPECT_EQ(bad["status"], "failed");
  EXPECT_EQ(bad["message"], dir + "/curve9.csv:3: column 'depth_um': 'x' is not a number");
  double sum = 0, sum2 = 0;
  for (unsigned int i = 0; i < 5; ++i)
    {
      char key[8];
      std::snprintf(key, sizeof key, "%04u", i);
      const nlohmann::json &row = tree["rows"][key];
      ASSERT_EQ(row["status"], "fitted") << row["message"];
      EXPECT_EQ(row["file"], files[i]);
      // The run of fit-permeability on this file alone, with the same options.
      std::vector<IndentationCurve> curves = read_indentation_curves(files[i]);
      prepare_curve(curves[0], s.sources.corrections, s.sources.min_hold);
      const PermeabilityFitResult alone = fit_permeability(curves, s.start, s.models.front());
      const double k = row["estimates"]["K0"]["value"].get<double>();
      EXPECT_NEAR(k, alone.estimates.front().value, 1e-9 * k) << files[i];
      EXPECT_NEAR(row["estimates"]["K0"]["upper95"].get<double>(), alone.estimates.front().upper, 1e-9 * k);
      EXPECT_NEAR(std::log10(k), log10_K0[i], 0.05);
      sum += std::log10(k), sum2 += std::log10(k) * std::log10(k);
    }
  // The group statistics: K0 on the log scale, geometric mean and SD in decades.
  const nlohmann::json &g = tree["group_statistics"]["K0"];
  EXPECT_EQ(g["n"], 5);
  EXPECT_EQ(g["scale"], "log10");
  EXPECT_NEAR(g["mean"].get<double>(), std::pow(10.0, sum / 5), 1e-12);
  EXPECT_NEAR(g["sd"].get<double>(), std::sqrt((sum2 - sum * sum / 5) / 4), 1e-9);
  const double half = 2.7764451051977987 * g["sd"].get<double>() / std::sqrt(5.0); // t(0.975, 4)
  EXPECT_NEAR(std::log10(g["upper95_of_mean"].get<double>()), sum / 5 + half, 1e-9);
  EXPECT_EQ(tree["group_statistics"]["k = K0|mu_f"]["n"], 5);

  // A resumed run refits nothing and gives the same rows; a new file is fitted.
  files.push_back(write_curve(dir, 6, -3.0));
  s = settings(dir);
  s.journal = dir + "/../each.journal";
  s.resume = true;
  const nlohmann::json resumed = fit_each_curve(s);
  EXPECT_EQ(resumed["counts"]["resumed"], 6);
  EXPECT_EQ(resumed["counts"]["fitted"], 6);
  EXPECT_EQ(resumed["rows"]["0000"], tree["rows"]["0000"]);
  EXPECT_EQ(resumed["rows"]["0006"]["file"], dir + "/curve9.csv"); // sorted by name

  // The table: a header and one line per row.
  write_each_curve_table(dir + "/../each.csv", resumed);
  std::ifstream in(dir + "/../each.csv");
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("file,curve,status,model,\"K0 [um^2]\",\"K0 lower95 [um^2]\",\"K0 upper95 [um^2]\"", 0), 0u)
    << header;
  unsigned int lines = 0;
  while (std::getline(in, line))
    lines += !line.empty();
  EXPECT_EQ(lines, 7u);
}

// Poisson's ratio and the Prony weights are summarised on the linear scale, the moduli on the log
// scale; rows that did not converge or failed, and undetermined estimates, are left out.
TEST(EachCurveFit, GroupStatisticsTakeTheScaleOfEachEstimate)
{
  auto row = [](const char *status, double nu, double mu, bool determined = true) {
    return nlohmann::json{{"status", status},
                          {"estimates",
                           {{"nu", {{"value", nu}, {"unit", "-"}, {"determined", determined}}},
                            {"mu", {{"value", mu}, {"unit", "kPa"}, {"determined", true}}}}}};
  };
  const nlohmann::json rows = {{"0000", row("fitted", 0.2, 10)}, {"0001", row("fitted", 0.3, 1000)},
                               {"0002", row("not converged", 0.4, 1)}, {"0003", row("fitted", 0.45, 100, false)}};
  const nlohmann::json g = each_curve_statistics(rows);
  EXPECT_EQ(g["nu"]["scale"], "linear");
  EXPECT_EQ(g["nu"]["n"], 2);
  EXPECT_DOUBLE_EQ(g["nu"]["mean"].get<double>(), 0.25);
  EXPECT_NEAR(g["nu"]["sd"].get<double>(), std::sqrt(0.005), 1e-15);
  EXPECT_EQ(g["mu"]["scale"], "log10");
  EXPECT_EQ(g["mu"]["n"], 3);
  EXPECT_NEAR(g["mu"]["mean"].get<double>(), 100.0, 1e-12); // geometric
  EXPECT_NEAR(g["mu"]["sd"].get<double>(), 1.0, 1e-12);     // decades
  EXPECT_EQ(g["mu"]["sd_unit"], "decades");
}

TEST(EachCurveFit, AnEmptyDirectoryIsRefused)
{
  const std::string dir = testing::TempDir() + "each-empty";
  std::filesystem::create_directories(dir);
  try
    {
      curve_files_in({dir});
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), dir + ": no files");
    }
}
