// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The sensitivity methods against exact indices (Ishigami, Sobol' g), a known Morris ranking, the
// closed-form indentation's drained and undrained limits, and the growth fit's own objective;
// the parameter-range file's messages; the pool's journal; the result tree's HDF5 mapping.
#include "forward/ParameterFile.h"
#include "forward/io/Hdf5Probe.h"
#include "inverse/EvaluationPool.h"
#include "inverse/ResultTree.h"
#include "inverse/humerus/GrowthObjective.h"
#include "inverse/humerus/ResponseCycles.h"
#include "inverse/sensitivity/AnalyticScenes.h"
#include "inverse/sensitivity/HumerusSensitivity.h"
#include "inverse/sensitivity/IndentationSensitivity.h"
#include "inverse/sensitivity/SensitivityAnalysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace jointcal;
using nlohmann::json;

namespace
{
  json analyse(const SensitivityScene &scene, const std::string &name, const SensitivityOptions &o,
               const std::string &ranges_csv = "")
  {
    const auto ranges = parse_parameter_ranges(ranges_csv.empty() ? scene.default_ranges() : ranges_csv, "ranges",
                                               scene.parameters());
    EvaluationPool pool(testing::TempDir() + name + ".journal", scene.inputs(), false);
    json evaluations;
    return run_sensitivity(scene, ranges, o, pool, evaluations);
  }

  SensitivityOptions quiet(const SensitivityMethod method)
  {
    SensitivityOptions o;
    o.method = method, o.progress = false;
    return o;
  }

  double value(const json &tree, const std::string &observable, const std::string &parameter, const std::string &index)
  {
    return tree["indices"][observable][parameter][index]["value"].get<double>();
  }

  // Every exact index inside its bootstrap interval and within 0.02 of its estimate (N = 2^14).
  void expect_exact_indices(const SensitivityScene &scene, const std::string &name)
  {
    SensitivityOptions o = quiet(SensitivityMethod::sobol);
    o.samples = 1 << 14, o.bootstrap = 300;
    const json tree = analyse(scene, name, o);
    const json exact = scene.exact_indices();
    for (const char *index : {"first_order", "total"})
      for (const auto &p : scene.parameters())
        {
          const json &e = tree["indices"]["y"][p][index];
          const double truth = exact[index][p].get<double>();
          EXPECT_NEAR(e["value"].get<double>(), truth, 0.02) << index << " " << p;
          EXPECT_LE(e["lower95"].get<double>(), truth) << index << " " << p;
          EXPECT_GE(e["upper95"].get<double>(), truth) << index << " " << p;
        }
    // Convergence: the N/4, N/2 and N estimates of the largest total index approach the truth.
    const json &c = tree["convergence"]["y"]["x1"]["total"]["value"];
    EXPECT_LT(std::abs(c[2].get<double>() - exact["total"]["x1"].get<double>()), 0.02);
  }
} // namespace

TEST(Sensitivity, IshigamiSobolIndicesMeetTheExactValues) { expect_exact_indices(IshigamiScene(), "ishigami"); }

TEST(Sensitivity, SobolGFunctionIndicesMeetTheExactValues) { expect_exact_indices(SobolGScene(), "sobol-g"); }

// μ* ranks the g-function's inputs by their a_i: x1 (a = 0) > x2 (1) > x3 (4.5) > x4 (9) > x5…x8 (99).
TEST(Sensitivity, MorrisRanksTheGFunctionByItsCoefficients)
{
  SensitivityOptions o = quiet(SensitivityMethod::morris);
  o.trajectories = 40;
  const json tree = analyse(SobolGScene(), "morris-g", o);
  const json &ranking = tree["ranking"]["y"];
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(ranking[k].get<std::string>(), "x" + std::to_string(k + 1));
  for (int k = 5; k <= 8; ++k)
    EXPECT_LT(value(tree, "y", "x" + std::to_string(k), "mu_star"), 0.25 * value(tree, "y", "x4", "mu_star"));
  // σ ≈ μ* for the g-function's interacting, non-monotone inputs; |μ| ≪ μ* (the effects cancel).
  EXPECT_LT(std::abs(value(tree, "y", "x1", "mu")), 0.5 * value(tree, "y", "x1", "mu_star"));
}

// The peak force is F = (16/3) μ √R h^{3/2} × [1 (undrained) | (λ + μ)/(λ + 2μ) (drained)]: its
// elasticities are exact at the permeability's extremes.
TEST(Sensitivity, ClosedFormElasticitiesMeetTheDrainedAndUndrainedLimits)
{
  const double mu = 100, lambda = 100;
  for (const double K0 : {1e-9, 1e5})
    {
      char K0_row[64];
      std::snprintf(K0_row, sizeof K0_row, "K0,um^2,%g,1e-12,1e8,log,limit\n", K0);
      const std::string csv = "parameter,unit,nominal,lower,upper,scale,reason\n" + std::string(K0_row) +
                              "mu,kPa,100,10,1000,log,r\nlambda,kPa,100,10,1000,log,r\n"
                              "radius,um,239,100,500,linear,r\ndepth,um,4.4,2,8,linear,r\n";
      const json tree = analyse(IndentationSensitivity(IndentationModelKind::closed_form, 60, {}), "limits", quiet(SensitivityMethod::local), csv);
      const bool drained = K0 > 1;
      const double e_mu = drained ? 1 + mu / (lambda + mu) - 2 * mu / (lambda + 2 * mu) : 1.0;
      const double e_lambda = drained ? lambda / (lambda + mu) - lambda / (lambda + 2 * mu) : 0.0;
      EXPECT_NEAR(value(tree, "peak_force", "mu", "elasticity"), e_mu, 1e-3) << "K0 = " << K0;
      EXPECT_NEAR(value(tree, "peak_force", "lambda", "elasticity"), e_lambda, 1e-3) << "K0 = " << K0;
      EXPECT_NEAR(value(tree, "peak_force", "depth", "elasticity"), 1.5, 1e-3) << "K0 = " << K0;
      EXPECT_NEAR(value(tree, "peak_force", "radius", "elasticity"), 0.5, 1e-3) << "K0 = " << K0;
      EXPECT_NEAR(value(tree, "peak_force", "K0", "elasticity"), 0.0, 1e-3) << "K0 = " << K0;
      // At either limit the curve does not depend on K0: the Fisher information says so.
      bool K0_unidentifiable = false;
      for (const auto &n : tree["fisher"]["unidentifiable"])
        K0_unidentifiable = K0_unidentifiable || n == "K0";
      EXPECT_TRUE(K0_unidentifiable) << "K0 = " << K0;
    }
}

TEST(Sensitivity, ParameterRangesFileErrorsNameTheLine)
{
  const std::vector<std::string> known = {"K0", "mu"};
  const std::string header = "parameter,unit,nominal,lower,upper,scale,reason\n";
  const auto message = [&](const std::string &rows) {
    try
      {
        parse_parameter_ranges(header + rows, "r.csv", known);
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string("no error");
  };
  EXPECT_EQ(message("kappa,1,1,0,5,linear,why\n"),
            "r.csv:2: column 'parameter': 'kappa' is not a parameter of this scene (K0, mu)");
  EXPECT_EQ(message("K0,um^2,1e-3,1e-4,1e-2,cubic,why\n"), "r.csv:2: column 'scale': 'cubic' must be linear or log");
  EXPECT_EQ(message("K0,um^2,1,1e-4,1e-2,log,why\n"), "r.csv:2: column 'nominal': K0 = 1 lies outside [lower, upper]");
  EXPECT_EQ(message("K0,um^2,0,0,1e-2,log,why\n"), "r.csv:2: column 'lower': K0 on a log scale needs lower > 0");
  EXPECT_EQ(message("K0,um^2,1e-3,1e-2,1e-4,log,why\n"), "r.csv:2: column 'upper': K0 needs lower < upper");
  EXPECT_EQ(message("K0,um^2,1e-3,1e-4,1e-2,log,\n"), "r.csv:2: column 'reason': say why the range of K0 is what it is");
  EXPECT_EQ(message("K0,um^2,nan,1e-4,1e-2,log,why\n"), "r.csv:2: column 'nominal': 'nan' is not finite");
  EXPECT_EQ(message("K0,um^2,1e-3,1e-4,1e-2,log,why\nK0,um^2,1e-3,1e-4,1e-2,log,why\n"),
            "r.csv:3: column 'parameter': 'K0' is given twice");
  EXPECT_EQ(message(""), "r.csv: no parameter ranges (one row per varied parameter)");
  EXPECT_EQ(message("K0,um^2,1e-3,1e-4,1e-2,log,a reason, with a comma\n"), "no error");
  try
    {
      parse_parameter_ranges("name,lower,upper\n", "r.csv", known);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_STREQ(e.what(), "r.csv:1: the header must be parameter,unit,nominal,lower,upper,scale,reason");
    }
}

TEST(Sensitivity, BadOptionsAreRefusedByName)
{
  const auto message = [](SensitivityOptions o) {
    try
      {
        o.validate();
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string("no error");
  };
  SensitivityOptions o;
  o.samples = 8;
  EXPECT_EQ(message(o), "option --samples: Sobol' indices need at least 16 base samples");
  o = {}, o.method = SensitivityMethod::morris, o.samples = 64;
  EXPECT_EQ(message(o), "option --samples: applies to the sobol and oat methods only, not morris");
  o = {}, o.bootstrap = 10;
  EXPECT_EQ(message(o), "option --bootstrap: the 95 % intervals need at least 100 resamples");
  o = {}, o.max_seconds = 0;
  EXPECT_EQ(message(o), "option --max-time: must be a positive number of seconds");
  o = {}, o.levels = 5;
  EXPECT_EQ(message(o), "option --levels: the Morris grid needs an even number of levels, at least 2");
  o = {}, o.noise = std::nan("");
  EXPECT_EQ(message(o), "option --noise: the relative noise must be positive");
}

// A resumed pool evaluates only the keys its journal lacks, and returns the journaled values bit for bit.
TEST(EvaluationPool, ResumedPoolRepeatsNoEvaluation)
{
  const std::string journal = testing::TempDir() + "pool.journal";
  std::vector<json> keys;
  for (int k = 0; k < 10; ++k)
    keys.push_back({{"x", 0.1 * k}});
  unsigned int calls = 0;
  const auto f = [&](std::size_t i) {
    ++calls;
    return std::vector<double>{std::sin(keys[i]["x"].get<double>()), 1.0 / 3.0};
  };
  std::vector<PooledEvaluation> first;
  {
    EvaluationPool pool(journal, {{"model", "sine"}}, false);
    first = pool.evaluate(keys, {}, f, std::numeric_limits<double>::infinity(), false);
  }
  EXPECT_EQ(calls, 10u);
  keys.push_back({{"x", 2.0}});
  keys.push_back({{"x", 0.0}}); // asked twice: evaluated once
  EvaluationPool pool(journal, {{"model", "sine"}}, true);
  EXPECT_EQ(pool.journaled(), 10u);
  const auto second = pool.evaluate(keys, {}, f, std::numeric_limits<double>::infinity(), false);
  EXPECT_EQ(calls, 11u);
  for (int k = 0; k < 10; ++k)
    {
      EXPECT_TRUE(second[k].resumed);
      EXPECT_EQ(second[k].values, first[k].values); // exact: the journal keeps every digit
    }
  EXPECT_EQ(second[11].values, second[0].values);
  try
    {
      EvaluationPool other(journal, {{"model", "cosine"}}, true);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), journal + ":1: the journal belongs to other inputs (model is \"sine\" in the "
                                                 "journal, \"cosine\" now); "
                                                 "give the options it was written with, or start without it");
    }
}

TEST(ResultTree, ObjectsBecomeGroupsAndArraysDatasets)
{
  const std::string file = testing::TempDir() + "tree.h5";
  write_result_tree(file, {{"scene", "ishigami"},
                           {"samples", 1024},
                           {"indices", {{"y", {{"x1", {{"first_order", {{"value", 0.31}, {"lower95", nullptr}}}}}}}}},
                           {"parameters", {{"names", {"x1", "x2"}}, {"lower", {-1.0, -2.0}}}},
                           {"matrix", {{1.0, 2.0}, {3.0, 4.0}}}});
  EXPECT_EQ(read_hdf5_attribute(file, "/indices/y/x1/first_order", "value").value_or(0), 0.31);
  EXPECT_TRUE(std::isnan(read_hdf5_attribute(file, "/indices/y/x1/first_order", "lower95").value_or(0)));
  EXPECT_TRUE(hdf5_has_object(file, "/parameters/names"));
  EXPECT_TRUE(hdf5_has_object(file, "/parameters/lower"));
  EXPECT_TRUE(hdf5_has_object(file, "/matrix"));
  EXPECT_FALSE(std::ifstream(file + ".tmp").good()); // renamed into place
  EXPECT_THROW(write_result_tree("/nonexistent-directory/tree.h5", {{"a", 1}}), InputError);
}

// Level (a) on the idealised humerus (Δt = 0.25 s): the chain rule through the local elasticities
// of the eight metrics gives the fit's own χ² slope, against central differences of χ² itself.
TEST(Sensitivity, HumerusLocalElasticitiesGiveTheSlopeOfTheFitObjective)
{
  HumerusCycleParameters scene;
  scene.time_step_s = 0.25;
  HumerusConfiguration c;
  c.growth.law = GrowthLawKind::pressure;
  c.solver.adaptive_time_step = false, c.solver.reuse_factorisation = true, c.solver.time_step = scene.time_step_s;
  const double kb = 2e-5, km = 1e-5, h = 0.02;
  const HumerusSensitivity humerus(scene, c, GrowthModelSettings{}, kb, km, false);
  const std::string csv = "parameter,unit,nominal,lower,upper,scale,reason\n"
                          "kb,1/s,2e-5,1e-6,1e-4,log,r\nkm,1/(kPa s),1e-5,1e-6,1e-4,log,r\n";
  SensitivityOptions o = quiet(SensitivityMethod::local);
  o.step = h;
  const json tree = analyse(humerus, "humerus-local", o, csv);

  std::vector<CycleSummary> cycles;
  const GrowthModel model(response_cycles(scene, c.material, c.growth, c.solver, kb, km, nullptr, false, cycles),
                          GrowthModelSettings{}, scene, c.material, c.growth, c.solver);
  const GroupPrediction p0 = model.predict(kb, km);
  GrowthTargets targets; // measured = 1.2 × predicted, SE 10 %: a slope to match
  targets.source = "synthetic", targets.unit = SampleUnit::limb;
  for (std::size_t k = 0; k < n_fitted_metrics; ++k)
    {
      targets.control[k] = {10, 1.2 * p0.control.metrics[k] + 0.01, 0.1 * p0.control.metrics[k] + 0.01};
      targets.gsk101[k] = {10, 1.2 * p0.gsk101.metrics[k] + 0.01, 0.1 * p0.gsk101.metrics[k] + 0.01};
    }
  const auto chi2 = [&](double b, double m) {
    const GroupPrediction g = model.predict(b, m);
    return chi_square(chi_square_terms(GrowthObjective::absolute, g.control.metrics, g.gsk101.metrics, targets));
  };
  for (const std::string parameter : {"kb", "km"})
    {
      const bool is_kb = parameter == "kb";
      // Central differences of χ² in ln θ at h and h/2, Richardson-combined like the elasticities.
      const auto slope = [&](double s) {
        return (chi2(kb * (is_kb ? std::exp(s) : 1), km * (is_kb ? 1 : std::exp(s))) -
                chi2(kb * (is_kb ? std::exp(-s) : 1), km * (is_kb ? 1 : std::exp(-s)))) / (2 * s);
      };
      const double direct = (4 * slope(h / 2) - slope(h)) / 3;
      double chain = 0, bound = 0;
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        for (const bool control : {true, false})
          {
            const std::string name = std::string(control ? "control_" : "gsk101_") + fitted_metrics[k];
            const double m = (control ? p0.control : p0.gsk101).metrics[k];
            const MetricTarget &t = (control ? targets.control : targets.gsk101)[k];
            const json &e = tree["indices"][name][parameter]["elasticity"];
            if (m == 0) // a feature not found: no elasticity, no slope
              continue;
            const double weight = 2 * (m - t.mean) / (t.se * t.se) * m;
            chain += weight * e["value"].get<double>();
            bound += std::abs(weight) * (e["upper95"].get<double>() - e["value"].get<double>());
          }
      // Agreement within the step check of the elasticities (the metrics are piecewise smooth) and 1 %.
      EXPECT_NEAR(chain, direct, bound + 0.01 * std::abs(direct)) << parameter << ": chain " << chain << " direct "
                                                                  << direct << " bound " << bound;
    }
  // The GSK101 shape has k_m = 0: none of its metrics depends on k_m.
  for (const auto &metric : fitted_metrics)
    if (tree["indices"]["gsk101_" + metric]["km"]["elasticity"]["value"].is_number())
      {
        EXPECT_EQ(tree["indices"]["gsk101_" + metric]["km"]["elasticity"]["value"].get<double>(), 0.0);
      }
}
