// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The growth fit: its targets (the embedded summary is the statistics of the measured limbs), its
// two χ² objectives, the level-(a) response of short cycles of the idealised humerus (biological
// growth is nearly a uniform dilation, so the GSK101 shape metrics hardly depend on k_b), the fit's
// recovery of the rates behind synthetic targets, and a resumed fit that repeats nothing.
#include "forward/ParameterFile.h"
#include "inverse/FitStatistics.h"
#include "inverse/humerus/GrowthFit.h"
#include "inverse/humerus/HypothesisComparison.h"
#include "inverse/humerus/LoadFit.h"
#include "inverse/humerus/NestedBootstrap.h"
#include "inverse/humerus/ResponseCycles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace jointcal;

namespace
{
  const std::string measured = JOINTCAL_DATA "/morphometrics/humeri_morphometrics.csv";

  std::string write_file(const std::string &name, const std::string &text)
  {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
  }

  // Short cycles (Δt = 0.25 s, 5 steps) of the idealised humerus: the response all fit tests share.
  class GrowthFitTest : public testing::Test
  {
  protected:
    static void SetUpTestSuite()
    {
      scene.time_step_s = 0.25;
      growth.law = GrowthLawKind::pressure;
      solver.adaptive_time_step = false;
      solver.reuse_factorisation = true;
      solver.time_step = scene.time_step_s;
      std::vector<CycleSummary> cycles;
      model = new GrowthModel(response_cycles(scene, MaterialParameters{}, growth, solver, 2e-5, 1e-5, nullptr, false, cycles),
                              GrowthModelSettings{}, scene, MaterialParameters{}, growth, solver);
    }
    static void TearDownTestSuite() { delete model; }

    // Targets the model meets exactly at (k_b, k_m), with SEs of 5 % of each value (at least 0.005).
    static GrowthTargets synthetic_targets(double kb, double km) { return targets_of(*model, kb, km); }
    static GrowthTargets targets_of(const GrowthModel &m, double kb, double km)
    {
      const GroupPrediction p = m.predict(kb, km);
      GrowthTargets t;
      t.source = "synthetic", t.unit = SampleUnit::limb;
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        {
          t.control[k] = {10, p.control.metrics[k], std::max(0.005, 0.05 * p.control.metrics[k])};
          t.gsk101[k] = {12, p.gsk101.metrics[k], std::max(0.005, 0.05 * p.gsk101.metrics[k])};
        }
      return t;
    }

    static GrowthFitOptions quick_options()
    {
      GrowthFitOptions o;
      o.global_evaluations = 40, o.local_evaluations = 40, o.map_points = 0, o.profile_points = 9;
      o.progress = false;
      return o;
    }

    static HumerusCycleParameters scene;
    static GrowthParameters growth;
    static SolverParameters solver;
    static GrowthModel *model;
  };
  HumerusCycleParameters GrowthFitTest::scene;
  GrowthParameters GrowthFitTest::growth;
  SolverParameters GrowthFitTest::solver;
  GrowthModel *GrowthFitTest::model = nullptr;
} // namespace

TEST(GrowthTargets, EmbeddedSummaryIsTheStatisticsOfTheMeasuredLimbs)
{
  for (const SampleUnit unit : {SampleUnit::limb, SampleUnit::animal})
    {
      const GrowthTargets embedded = embedded_growth_targets(unit), table = read_growth_targets(measured, unit);
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        for (const auto &[a, b] : {std::pair{embedded.control[k], table.control[k]}, std::pair{embedded.gsk101[k], table.gsk101[k]}})
          {
            EXPECT_EQ(a.n, b.n) << word(sample_units(), unit) << " " << fitted_metrics[k];
            EXPECT_NEAR(a.mean, b.mean, 1e-13 * std::abs(b.mean)) << word(sample_units(), unit) << " " << fitted_metrics[k];
            EXPECT_NEAR(a.se, b.se, 1e-12 * b.se) << word(sample_units(), unit) << " " << fitted_metrics[k];
          }
    }
  const GrowthTargets t = embedded_growth_targets(SampleUnit::limb);
  EXPECT_EQ(t.gsk101[0].n, 12u);
  EXPECT_NEAR(t.gsk101[0].mean, 1.019, 5e-4); // docs/model.md, after (M32): GSK101 lateral area 1.02 ± 0.07 (SE)
  EXPECT_NEAR(t.gsk101[0].se, 0.0728, 5e-5);
}

TEST(GrowthTargets, BadTargetsNameTheFileLineOrOption)
{
  const std::string header = "group,metric,unit,n,mean,sd,se\n";
  const std::string missing = write_file("missing.csv", header + "control,lateral_epicondyle_area,limb,10,1.4,0.2,0.07\n");
  try
    {
      read_growth_targets(missing, SampleUnit::limb);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), missing + ": no row for group 'control', metric 'lateral_epicondyle_volume', unit 'limb'");
    }
  const std::string bad = write_file("bad-se.csv", header + "control,lateral_epicondyle_area,limb,10,1.4,0.2,0\n");
  try
    {
      read_growth_targets(bad, SampleUnit::limb);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), bad + ":2: column 'se': the standard error must be positive");
    }
}

TEST(GrowthObjective, CorrelatedChiSquareWeighsEachGroupByItsCovariance)
{
  // A per-limb table gives each group's covariance of the means, its diagonal the SE² (control
  // lateral area and volume: covariance 1.0585e-3 R⁵, numpy.cov / n; correlation 0.896).
  GrowthTargets t = read_growth_targets(measured, SampleUnit::limb);
  ASSERT_TRUE(t.has_covariance);
  EXPECT_FALSE(embedded_growth_targets(SampleUnit::limb).has_covariance);
  for (std::size_t k = 0; k < n_fitted_metrics; ++k)
    EXPECT_NEAR(t.control_covariance[k][k], t.control[k].se * t.control[k].se, 1e-14) << fitted_metrics[k];
  EXPECT_NEAR(t.control_covariance[0][1], 0.0010553753583817192, 1e-15);
  // By hand: residuals (σ1, σ2) against C = [[σ1², ρσ1σ2], [ρσ1σ2, σ2²]] give rᵀC⁻¹r = 2/(1 + ρ); with
  // ρ = 0 (a diagonal C) the correlated χ² is the diagonal one.
  for (const double rho : {0.0, 0.5})
    {
      GrowthTargets two;
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        {
          two.control[k] = two.gsk101[k] = {10, 1.0, 0.1 * (k + 1)};
          two.control_covariance[k][k] = two.gsk101_covariance[k][k] = 0.01 * (k + 1) * (k + 1);
        }
      two.control_covariance[0][1] = two.control_covariance[1][0] = rho * 0.1 * 0.2;
      two.has_covariance = two.correlated = true;
      const MetricValues control{{1.1, 1.2, 1.0, 1.0}}, gsk101{{1.0, 1.0, 1.0, 1.0}};
      EXPECT_NEAR(chi_square(GrowthObjective::absolute, control, gsk101, two), 2 / (1 + rho), 1e-12) << rho;
    }
}

TEST(GrowthObjective, AbsoluteAndTreatmentEffectTerms)
{
  GrowthTargets t;
  for (std::size_t k = 0; k < n_fitted_metrics; ++k)
    t.control[k] = {10, 1.0 + k, 0.1}, t.gsk101[k] = {12, 0.5 + k, 0.2};
  const MetricValues control{{1.2, 2.0, 3.0, 4.0}}, gsk101{{0.0, 1.5, 2.5, 3.5}};
  const auto absolute = chi_square_terms(GrowthObjective::absolute, control, gsk101, t);
  ASSERT_EQ(absolute.size(), 8u);
  EXPECT_EQ(absolute[1].name, "gsk101 lateral_epicondyle_area");
  // (0.2/0.1)² + (0.5/0.2)² (a feature not found counts as 0): the rest are exact.
  EXPECT_NEAR(chi_square(absolute), 4.0 + 6.25, 1e-12);
  const auto effect = chi_square_terms(GrowthObjective::treatment_effect, control, gsk101, t);
  ASSERT_EQ(effect.size(), 4u);
  // Δpredicted 1.2 against Δmeasured 0.5, SE √(0.1² + 0.2²) = √0.05.
  EXPECT_NEAR(chi_square(effect), 0.7 * 0.7 / 0.05, 1e-12);
  EXPECT_NEAR(effect[0].se, std::sqrt(0.05), 1e-15);
}

// docs/model.md, first structural fact after (M32): biological growth with these supports is close
// to a uniform dilation, which leaves every size-normalised metric unchanged.
TEST_F(GrowthFitTest, BiologicalResponseIsNearlyAUniformDilation)
{
  const GrowthResponse &r = model->response();
  EXPECT_NEAR(r.growth_window_s, 0.75, 1e-12); // 4 loading steps of 0.25 s, the first without growth
  double z0 = 0; // the bottom (u_z = 0)
  for (const auto &p : r.surface.points)
    z0 = std::min(z0, p[2]);
  double worst = 0, largest = 0;
  for (std::size_t k = 0; k < r.surface.points.size(); ++k)
    {
      const double dilation = r.growth_window_s * (r.surface.points[k][2] - z0);
      worst = std::max(worst, std::abs(r.per_biological[k][2] - dilation));
      largest = std::max(largest, std::abs(dilation));
    }
  // Axial part of U_b against the dilation t_active (z − z0) per unit k_b: measured 9e-8 of it (the
  // growth is stress-free and superposes on the loaded cycle).
  EXPECT_LT(worst, 1e-6 * largest);
  const ShapePrediction slow = model->shape(1e-7, 0), fast = model->shape(1e-4, 0);
  for (std::size_t k = 0; k < n_fitted_metrics; ++k)
    EXPECT_NEAR(fast.metrics[k], slow.metrics[k], 1e-3 * std::max(slow.metrics[k], 0.01)) << fitted_metrics[k];
}

TEST_F(GrowthFitTest, FitRecoversTheRatesBehindSyntheticTargets)
{
  const double kb = 2e-5, km = 1e-5;
  const GrowthTargets targets = synthetic_targets(kb, km);
  const GrowthFitResult r = fit_growth(*model, targets, quick_options(), nullptr);
  const GrowthEvaluation &b = r.evaluations[r.best];
  EXPECT_LT(b.chi2, 0.5);
  // k_m is determined; k_b weakly (docs/model.md, third structural fact after (M32)): its 95 % profile
  // interval holds the truth.
  EXPECT_NEAR(b.log10_km, std::log10(km), 0.03);
  EXPECT_LE(r.kb.lower(), std::log10(kb) + 1e-9);
  EXPECT_GE(r.kb.upper(), std::log10(kb) - 1e-9);
  EXPECT_LE(r.km.lower(), std::log10(km));
  EXPECT_GE(r.km.upper(), std::log10(km));
  // The combination's interval is its own profile's 95 % set, closed at both ends, holding the truth.
  const double truth = growth_combination(*model, kb, km);
  EXPECT_FALSE(r.combination_set.open_below || r.combination_set.open_above);
  EXPECT_LE(r.combination_lower, truth);
  EXPECT_GE(r.combination_upper, truth);
  EXPECT_DOUBLE_EQ(r.combination_lower, std::pow(10.0, r.combination_set.lower()));
  EXPECT_EQ(r.failed, 0u);
  // Each profile is the lower envelope of its inner searches: near the minimum (both neighbours
  // within 1000 of it: far out, where the grown shapes are absurd, the profile need not be
  // unimodal) no point lies more than the 95 % threshold above both of its neighbours.
  const double chi2_min = b.chi2;
  for (const auto *profile : {&r.profile_kb, &r.profile_km, &r.profile_combination})
    {
      ASSERT_GE(profile->size(), 5u);
      unsigned int checked = 0;
      for (std::size_t i = 1; i + 1 < profile->size(); ++i)
        if (std::max((*profile)[i - 1].chi2, (*profile)[i + 1].chi2) < chi2_min + 1000)
          {
            ++checked;
            EXPECT_LE((*profile)[i].chi2, std::max((*profile)[i - 1].chi2, (*profile)[i + 1].chi2) + chi_squared_95(1))
              << "profile point " << i << " at " << (*profile)[i].value;
          }
      EXPECT_GE(checked, 1u);
    }
}

TEST_F(GrowthFitTest, TreatedGroupKeepsItsShareOfTheMechanosensitivity)
{
  // k_m(GSK101) = α k_m: with α = ½ the GSK101 shape is the control shape of (k_b, k_m/2), exactly;
  // α = 0 (the paper's) leaves it at (k_b, 0), independent of k_m.
  GrowthParameters half = growth;
  half.treated_mechanosensitivity = 0.5;
  const GrowthModel treated(model->response(), GrowthModelSettings{}, scene, MaterialParameters{}, half, solver);
  const double kb = 2e-5, km = 3e-5;
  const MetricValues gsk101 = treated.predict(kb, km).gsk101.metrics, control = model->predict(kb, km / 2).control.metrics;
  for (std::size_t m = 0; m < n_fitted_metrics; ++m)
    EXPECT_EQ(gsk101[m], control[m]) << fitted_metrics[m];
  EXPECT_EQ(model->predict(kb, km).gsk101.metrics, model->predict(kb, 0.0).control.metrics);
}

TEST_F(GrowthFitTest, ComparisonRanksTheHypothesisBehindSyntheticTargetsFirst)
{
  // Targets made with α = ½ (the GSK101 group keeps half of the mechanosensitivity): the fit with
  // α free recovers it and meets the targets; the paper's α = 0 cannot, and the ranking says so.
  GrowthParameters half = growth;
  half.treated_mechanosensitivity = 0.5;
  const GrowthModel truth(model->response(), GrowthModelSettings{}, scene, MaterialParameters{}, half, solver);
  const GrowthTargets targets = targets_of(truth, 2e-5, 3e-5);
  GrowthFitOptions o = quick_options();
  o.profile_points = 0, o.local_evaluations = 120; // BOBYQA in three dimensions
  const GrowthFitResult paper = fit_growth(*model, targets, o, nullptr);
  o.free_alpha = true;
  const GrowthFitResult alpha = fit_growth(*model, targets, o, nullptr);
  const GrowthEvaluation &b = alpha.evaluations[alpha.best];
  EXPECT_NEAR(b.alpha, 0.5, 0.05) << "chi2 " << b.chi2 << " at " << b.log10_kb << ", " << b.log10_km; // measured 0.50
  EXPECT_LT(b.chi2, 0.5);
  EXPECT_EQ(alpha.degrees_of_freedom, 5u);
  const auto score = [](const std::string &name, const GrowthFitResult &r, std::vector<std::string> free) {
    HypothesisScore s;
    s.name = name, s.chi2 = r.evaluations[r.best].chi2, s.free = std::move(free), s.configuration = "idealised";
    s.observations = unsigned(r.terms.size()), s.on_bound = {"alpha"};
    return s;
  };
  const HypothesisRanking ranking = rank_hypotheses(
    {score("paper", paper, {"k_b", "k_m"}), score("alpha", alpha, {"k_b", "k_m", "alpha"})});
  EXPECT_EQ(ranking.scores[ranking.order[0]].name, "alpha");
  EXPECT_GT(ranking.weight[1], 0.95);
  ASSERT_EQ(ranking.nested.size(), 1u);
  EXPECT_LT(ranking.nested[0].likelihood_ratio_p, 1e-3);
  // The parametric bootstrap of α = 0: no replicate drawn under the paper's hypothesis reaches the
  // observed Δχ², so p = 1/(B + 1); each replicate's Δχ² >= 0 (the alternative starts from the
  // null's replicate optimum).
  GrowthFitOptions null_fit = quick_options(), alternative_fit = quick_options();
  alternative_fit.free_alpha = true;
  BootstrapOptions bootstrap;
  bootstrap.replicates = 4, bootstrap.local_evaluations = 25;
  const BootstrapTest test = bootstrap_nested_test(*model, targets, null_fit, paper.evaluations[paper.best], alternative_fit,
                                                   b, ranking.nested[0].delta_chi2, bootstrap);
  ASSERT_EQ(test.delta_chi2.size(), 4u);
  EXPECT_EQ(test.exceed, 0u);
  EXPECT_DOUBLE_EQ(test.p_value, 0.2);
  for (const double d : test.delta_chi2)
    {
      EXPECT_GE(d, 0.0);
      EXPECT_LT(d, ranking.nested[0].delta_chi2);
    }
}

TEST_F(GrowthFitTest, TheMetricsDoNotTellASteeperStimulusFromThePapers)
{
  // Targets made with γ = 2 (k_m Ξ_ref ⟨p/Ξ_ref⟩², Ξ_ref = 10 kPa): the γ = 2 hypothesis meets them
  // and finds k_m; but the paper's γ = 1 meets them too (measured χ² 1e-4: on this geometry the four
  // metrics of two groups cannot tell the exponents apart), and the comparison says so: AICc within
  // 2 of each other, neither weight below 0.25.
  GrowthParameters steep = growth;
  steep.mechanical_exponent = 2, steep.stimulus_reference = 10;
  std::vector<CycleSummary> cycles;
  const GrowthModel gamma2(response_cycles(scene, MaterialParameters{}, steep, solver, 2e-5, 1e-5, nullptr, false, cycles),
                           GrowthModelSettings{}, scene, MaterialParameters{}, steep, solver);
  const double km = 3e-5;
  const GrowthTargets targets = targets_of(gamma2, 2e-5, km);
  GrowthFitOptions o = quick_options();
  o.profile_points = 0;
  const GrowthFitResult paper = fit_growth(*model, targets, o, nullptr), steeper = fit_growth(gamma2, targets, o, nullptr);
  const GrowthEvaluation &b = steeper.evaluations[steeper.best];
  EXPECT_LT(b.chi2, 0.5);
  EXPECT_NEAR(b.log10_km, std::log10(km), 0.05);
  const auto score = [](const std::string &name, const GrowthFitResult &r) {
    HypothesisScore s;
    s.name = name, s.chi2 = r.evaluations[r.best].chi2, s.free = {"k_b", "k_m"}, s.configuration = name;
    s.observations = unsigned(r.terms.size());
    return s;
  };
  const HypothesisRanking ranking = rank_hypotheses({score("paper", paper), score("gamma-2", steeper)});
  EXPECT_LT(std::abs(ranking.delta[0] - ranking.delta[1]), 2.0);
  EXPECT_GT(std::min(ranking.weight[0], ranking.weight[1]), 0.25);
  EXPECT_TRUE(ranking.nested.empty()); // different configurations: no nested test
}

TEST_F(GrowthFitTest, PredictedMetricsAreContinuousInTheRates)
{
  // The observation operator (the map interpolated from the surface, the soft choice of regions)
  // makes every metric a continuous function of the shape, so of k_m: along 21 values of log10 k_m
  // within ±0.05 decades of 1e-5, no step changes a metric by more than 3 times its mean step plus
  // 1e-6, and the central-difference elasticity d ln(metric)/d ln(k_m) at two steps (1 % and 0.1 %)
  // agrees within 10 % (a binned map or a hard cut gives jumps that make them disagree by far more).
  const double kb = 2e-5, km = 1e-5;
  std::vector<MetricValues> along;
  for (int k = -10; k <= 10; ++k)
    along.push_back(model->predict(kb, km * std::pow(10.0, 0.005 * k)).control.metrics);
  for (std::size_t m = 0; m < n_fitted_metrics; ++m)
    {
      double mean = 0, largest = 0;
      for (std::size_t k = 0; k + 1 < along.size(); ++k)
        {
          const double step = std::abs(along[k + 1][m] - along[k][m]);
          mean += step / (along.size() - 1), largest = std::max(largest, step);
        }
      EXPECT_LE(largest, 3 * mean + 1e-6) << fitted_metrics[m];
    }
  const auto elasticity = [&](double h) {
    const MetricValues up = model->predict(kb, km * (1 + h)).control.metrics;
    const MetricValues down = model->predict(kb, km * (1 - h)).control.metrics;
    MetricValues e{};
    for (std::size_t m = 0; m < n_fitted_metrics; ++m)
      e[m] = (up[m] - down[m]) / (2 * h * 0.5 * (up[m] + down[m]));
    return e;
  };
  const MetricValues coarse = elasticity(1e-2), fine = elasticity(1e-3);
  const MetricValues at = model->predict(kb, km).control.metrics;
  for (std::size_t m = 0; m < n_fitted_metrics; ++m)
    if (at[m] > 0)
      {
        std::printf("%s = %.5g: elasticity %.5g (1 %% step), %.5g (0.1 %% step)\n", fitted_metrics[m].c_str(), at[m],
                    coarse[m], fine[m]);
        EXPECT_NEAR(fine[m], coarse[m], 0.1 * std::abs(coarse[m]) + 1e-3) << fitted_metrics[m];
      }
}

TEST_F(GrowthFitTest, ResumedFitRepeatsNoEvaluationAndEndsIdentically)
{
  const GrowthTargets targets = synthetic_targets(3e-5, 2e-5);
  GrowthFitOptions o = quick_options();
  o.profile_points = 5;
  const std::string journal = testing::TempDir() + "growth-fit.journal";
  const nlohmann::json inputs = {{"test", "resume"}};
  GrowthFitResult first;
  {
    EvaluationJournal j(journal, inputs, false);
    first = fit_growth(*model, targets, o, &j);
  }
  EXPECT_EQ(first.resumed, 0u);
  // Interrupted while writing: keep the header, half of the records, and a torn line.
  std::ifstream in(journal);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  in.close();
  const std::size_t kept = lines.size() / 2;
  {
    std::ofstream out(journal, std::ios::trunc);
    for (std::size_t k = 0; k <= kept; ++k)
      out << lines[k] << '\n';
    out << lines[kept + 1].substr(0, lines[kept + 1].size() / 2);
  }
  GrowthFitResult second;
  {
    EvaluationJournal j(journal, inputs, true);
    second = fit_growth(*model, targets, o, &j);
  }
  // The records kept serve the first `kept` evaluations of the replayed (deterministic) path.
  EXPECT_GE(second.resumed, kept);
  EXPECT_EQ(second.evaluations.size(), first.evaluations.size());
  EXPECT_EQ(second.evaluations[second.best].log10_kb, first.evaluations[first.best].log10_kb);
  EXPECT_EQ(second.evaluations[second.best].log10_km, first.evaluations[first.best].log10_km);
  EXPECT_EQ(second.evaluations[second.best].chi2, first.evaluations[first.best].chi2);
  GrowthFitResult third;
  {
    EvaluationJournal j(journal, inputs, true);
    third = fit_growth(*model, targets, o, &j);
  }
  EXPECT_EQ(third.resumed, third.evaluations.size() - third.failed); // nothing solved again
  EXPECT_EQ(third.evaluations[third.best].chi2, first.evaluations[first.best].chi2);
}

// A forward model that throws is reported with its message, not swallowed: here level (b) is given
// the response of the idealised humerus but the real mesh (another number of quadrature points).
TEST_F(GrowthFitTest, FailingForwardModelIsReportedWithItsMessage)
{
  HumerusCycleParameters real = scene;
  real.mesh = JOINTCAL_DATA "/humerus/humerus_mesh_17dpa_coarse.inp";
  GrowthModelSettings level_b;
  level_b.fidelity = GrowthFidelity::equilibrium;
  const GrowthModel mismatched(model->response(), level_b, real, MaterialParameters{}, growth, solver);
  GrowthFitOptions o = quick_options();
  o.global_evaluations = 3, o.local_evaluations = 0, o.profile_points = 0;
  try
    {
      fit_growth(mismatched, synthetic_targets(2e-5, 1e-5), o, nullptr);
      FAIL();
    }
  catch (const SolverFailure &e)
    {
      EXPECT_EQ(std::string(e.what()), "growth fit: every evaluation failed; the first: grown equilibrium: the growth "
                                       "increment has 14040 quadrature-point values for 13824 (another mesh or degree)");
    }
}

// A fit with the radius patch's azimuth free recovers where it was. The targets (metrics and maps)
// are made by the full three cycles at a moved patch; the fit scores each loading by its no-growth
// and mechanical cycles with the configured loading's biological response, which the moved patch
// leaves unchanged (uniform growth is stress-free).
TEST_F(GrowthFitTest, LoadFitRecoversAMovedRadiusPatch)
{
  const LoadParameter &azimuth = load_parameter("radius_azimuth");
  HumerusCycleParameters moved = scene;
  azimuth.set(moved.loading, 250); // FE frame; the configured path is 195° → 190°
  EXPECT_EQ(moved.loading.radius_patch.azimuth_start_deg, 252.5);
  EXPECT_EQ(moved.loading.radius_patch.azimuth_end_deg, 247.5);
  const GrowthModelSettings settings;
  std::vector<CycleSummary> cycles;
  const GrowthModel truth(response_cycles(moved, MaterialParameters{}, growth, solver, 2e-5, 1e-5, nullptr, false, cycles),
                          settings, moved, MaterialParameters{}, growth, solver);
  double largest = 0, difference = 0;
  for (std::size_t k = 0; k < truth.response().per_biological.size(); ++k)
    {
      largest = std::max(largest, truth.response().per_biological[k].norm());
      difference = std::max(difference, (truth.response().per_biological[k] - model->response().per_biological[k]).norm());
    }
  EXPECT_LT(difference, 1e-6 * largest); // uniform growth is stress-free: U_b hardly depends on the loading

  GrowthTargets targets = targets_of(truth, 2e-5, 1e-5);
  const GroupPrediction p = truth.predict(2e-5, 1e-5);
  targets.maps.control = p.control.map.h, targets.maps.gsk101 = p.gsk101.map.h;
  targets.map_noise = 0.01; // [R]
  unsigned int solved = 0;
  const ModelAtLoading model_at = [&](const HumerusLoading &loading, unsigned int &cycles_run) {
    HumerusCycleParameters at = scene;
    at.loading = loading;
    std::vector<CycleSummary> c;
    GrowthResponse r = response_at_loading(model->response(), at, MaterialParameters{}, growth, solver, 1e-5, nullptr,
                                           false, c);
    cycles_run = unsigned(c.size()), solved += cycles_run;
    return GrowthModel(std::move(r), settings, at, MaterialParameters{}, growth, solver);
  };
  LoadFitOptions o;
  o.free = {{&azimuth, 180, 300}};
  o.global_evaluations = 6, o.local_evaluations = 4, o.profile_points = 0, o.progress = false;
  GrowthFitOptions rates = quick_options();
  rates.global_evaluations = 20, rates.local_evaluations = 20, rates.profile_points = 0;
  const LoadFitResult r = fit_loading(scene.loading, model_at, targets, rates, o, 0, nullptr);
  const LoadEvaluation &b = r.evaluations[r.best];
  EXPECT_NEAR(b.values[0], 250, 2.0); // deg: four times the search's resolution of 0.5°
  EXPECT_LT(r.evaluations[r.best].chi2, 1.0);
  EXPECT_GT(r.evaluations[0].chi2, 100.0); // the configured loading is far from the targets
  EXPECT_EQ(r.evaluations[0].stage, "configured");
  EXPECT_EQ(solved, 2 * r.evaluations.size()); // two cycles per loading, each loading once
  EXPECT_GT(r.likelihood_ratio, 100.0);
  EXPECT_LT(r.likelihood_ratio_p, 1e-6);
  EXPECT_EQ(r.degrees_of_freedom, 10u - 3u); // 8 metric and 2 map terms, 3 free parameters
}
