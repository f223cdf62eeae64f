// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The Ceres permeability fit with the closed-form model on curves made at known parameters:
// recovery inside the interval, honest coverage of the interval over noise draws, the weak
// identification of K0 at the paper's parameters, the rank deficiency of peak-normalised curves,
// profiles that are smooth by construction, and an instrument export fitted end to end.
#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/IndentationReader.h"
#include "inverse/indentation/PermeabilityFit.h"
#include "inverse/indentation/SyntheticCurve.h"
#include "inverse/indentation/CorrelatedNoise.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace jointcal;

namespace
{
  // configs/gel.prm: soft, compressible (μ = λ = 100 kPa, ν = 0.25, K0 = 1e-3 µm²): a²/D ≈ 370 s
  MaterialParameters gel() { return MaterialParameters::from_file(JOINTCAL_SOURCE_DIR "/configs/gel.prm"); }

  IndentationCurve closed_form_curve(const MaterialParameters &m, unsigned int seed, double noise = 0.002)
  {
    Sampling s;
    s.rate_hz = 2;
    s.noise = noise;
    s.seed = seed;
    const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 25.0};
    const UnitInterval rule(24);
    IndentationCurve c = synthetic_curve("c" + std::to_string(seed), s, 25.0, [&](double t) {
      return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(), m.consolidation_coefficient(), rule);
    });
    prepare_curve(c, {ContactPointMethod::depth, BaselineMethod::none}, 10);
    return c;
  }

  // A curve of a viscous solid, with an approach and an unloading, as an instrument records it.
  IndentationCurve viscous_curve(const MaterialParameters &m, SolidModel solid, const PronySeries &prony, unsigned int seed)
  {
    Sampling s;
    s.rate_hz = 2;
    s.noise = 0.002;
    s.seed = seed;
    s.approach_start_depth_um = -0.5;
    s.unload_s = 20;
    const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 25.0};
    const UnitInterval rule(24);
    IndentationCurve c = synthetic_curve("v" + std::to_string(seed), s, 25.0, [&](double t) {
      return RampHoldKernel(t, h, rule).force_and_derivatives(m.shear_modulus, m.lame_lambda, m.consolidation_coefficient(),
                                                              solid, prony)[0];
    });
    prepare_curve(c, {ContactPointMethod::depth, BaselineMethod::none}, 10);
    return c;
  }

  MaterialParameters start_from(MaterialParameters m, double K0)
  {
    m.initial_permeability = K0;
    return m;
  }

  const ParameterEstimate &estimate(const PermeabilityFitResult &r, const std::string &name)
  {
    for (const auto &e : r.estimates)
      if (e.name == name)
        return e;
    throw std::runtime_error("no estimate " + name);
  }
} // namespace

TEST(PermeabilityFit, RecoversK0OfAGelInsideItsInterval)
{
  const PermeabilityFitResult r = fit_permeability({closed_form_curve(gel(), 7)}, start_from(gel(), 1e-2), {});
  const ParameterEstimate &k = estimate(r, "K0");
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_EQ(k.interval, "covariance");
  EXPECT_LT(k.lower, 1e-3);
  EXPECT_GT(k.upper, 1e-3);
  EXPECT_LT(std::log10(k.upper / k.lower), 0.1); // a tight interval: the gel's hold relaxes strongly
  EXPECT_NEAR(r.rms_residual, 0.002, 0.0003);    // the noise level
  EXPECT_GT(r.curves[0].hold_relaxation, 0.1);
  EXPECT_NEAR(estimate(r, "k = K0/mu_f").value, k.value / 0.89, 1e-15);
}

TEST(PermeabilityFit, IntervalCoverageIsHonest)
{
  PermeabilityFitOptions o; // started at the truth: the coverage of the interval, not the search, is tested
  o.scan_points = 0;
  o.profile_points = 0;
  unsigned int inside = 0;
  const unsigned int draws = 200;
  for (unsigned int seed = 1; seed <= draws; ++seed)
    {
      const auto r = fit_permeability({closed_form_curve(gel(), 1000 + seed)}, gel(), o);
      const ParameterEstimate &k = estimate(r, "K0");
      inside += k.lower <= 1e-3 && 1e-3 <= k.upper;
    }
  // Binomial(200, 0.95): 90–99 % holds with probability > 0.999.
  EXPECT_GE(inside, 180u);
  EXPECT_LE(inside, 198u);
}

TEST(PermeabilityFit, SaysHowWeaklyThePaperParametersIdentifyK0)
{
  const MaterialParameters paper;
  const PermeabilityFitResult r = fit_permeability({closed_form_curve(paper, 3)}, start_from(paper, 3e-3), {});
  EXPECT_LT(r.curves[0].hold_relaxation, 0.002); // docs/model.md, Parameters and units: under 0.1 % (plus noise)
  const ParameterEstimate &k = estimate(r, "K0");
  EXPECT_NE(k.interval, "covariance");
  EXPECT_GT(std::log10(k.upper / k.lower), 3.0);
  // The truth lies in the confidence set (which here has two pieces: an undrained and a drained branch).
  bool truth_inside = false;
  for (const auto &[a, b] : r.profile.pieces)
    truth_inside = truth_inside || (a <= -3.0 && -3.0 <= b);
  EXPECT_TRUE(truth_inside);
  // Two pieces: the profile has a second valley, inside the confidence set, and says so.
  EXPECT_EQ(r.profile_shape.rfind("not unimodal: a second valley", 0), 0u) << r.profile_shape;
  bool warned = false;
  for (const auto &w : r.warnings)
    warned = warned || w.rfind("K0 is weakly identified", 0) == 0;
  EXPECT_TRUE(warned);
}

TEST(PermeabilityFit, PeakNormalisedCurvesDetermineOnlyNuAndD)
{
  PermeabilityFitOptions o;
  o.free = {"K0", "mu", "lambda"};
  o.profile_points = 0;
  MaterialParameters start = gel();
  start.shear_modulus = 150;
  const auto r = fit_permeability({closed_form_curve(gel(), 11)}, start, o);
  EXPECT_EQ(r.statistics.rank, 3u); // 3 log10 parameters + 1 peak factor, one direction lost
  ASSERT_EQ(r.undetermined.size(), 1u);
  EXPECT_FALSE(estimate(r, "mu").determined);
  EXPECT_TRUE(estimate(r, "nu").determined);
  EXPECT_NEAR(estimate(r, "nu").value, 0.25, 0.01);
  EXPECT_NEAR(std::log10(estimate(r, "D = (lambda + 2 mu) K0/mu_f").value / gel().consolidation_coefficient()), 0.0, 0.02);

  // Absolute forces determine μ as well.
  o.absolute_force = true;
  const auto a = fit_permeability({closed_form_curve(gel(), 11)}, start, o);
  EXPECT_EQ(a.statistics.rank, 3u);
  EXPECT_TRUE(a.undetermined.empty());
  EXPECT_NEAR(estimate(a, "mu").value / 100.0, 1.0, 0.01);
  EXPECT_NEAR(estimate(a, "K0").value / 1e-3, 1.0, 0.05);
}

TEST(PermeabilityFit, FitsSeveralCurvesJointly)
{
  // Two indentations of the same gel: one K0, one peak factor per curve.
  IndentationCurve shallow = closed_form_curve(gel(), 21), deep = closed_form_curve(gel(), 22);
  PermeabilityFitOptions o;
  o.profile_points = 0;
  const auto r = fit_permeability({shallow, deep}, start_from(gel(), 1e-2), o);
  ASSERT_EQ(r.curves.size(), 2u);
  EXPECT_EQ(r.statistics.names.size(), 3u); // log10 K0 and two peak factors
  const ParameterEstimate &k = estimate(r, "K0");
  EXPECT_LT(k.lower, 1e-3);
  EXPECT_GT(k.upper, 1e-3);
}

TEST(PermeabilityFit, RobustLossResistsOutliers)
{
  // Every 25th sample of the hold is off by 5 % of the peak (a spike train).
  IndentationCurve c = closed_form_curve(gel(), 31);
  for (std::size_t i = c.peak + 1; i < c.time_s.size(); i += 25)
    c.force_nN[i] -= 0.05 * c.peak_force_nN;
  PermeabilityFitOptions o; // started at the truth: the loss, not the search, is tested
  o.scan_points = 0;
  o.profile_points = 0;
  const double plain = std::log10(estimate(fit_permeability({c}, gel(), o), "K0").value / 1e-3);
  o.loss = RobustLoss::huber;
  o.loss_scale = 0.004; // two noise SDs
  const double robust = std::log10(estimate(fit_permeability({c}, gel(), o), "K0").value / 1e-3);
  EXPECT_LT(std::abs(robust), 0.5 * std::abs(plain));
  EXPECT_LT(std::abs(robust), 0.01);
}

namespace
{
  PermeabilityFitResult fit_bundled(const std::string &file, const MaterialParameters &m)
  {
    auto curves = read_indentation_curves(std::string(JOINTCAL_SOURCE_DIR) + "/data/indentation/" + file);
    for (auto &c : curves)
      prepare_curve(c, {ContactPointMethod::depth, BaselineMethod::none}, 10);
    PermeabilityFitOptions o;
    o.profile_points = 21;
    return fit_permeability(curves, m, o);
  }

  bool warns(const PermeabilityFitResult &r, const std::string &start)
  {
    for (const auto &w : r.warnings)
      if (w.find(start) != std::string::npos)
        return true;
    return false;
  }
} // namespace

// The bundled curves come from the finite-strain FE model; the closed form is not that model, and
// the tool must say where that matters.
TEST(PermeabilityFit, ClosedFormOnTheBundledGelCurveReportsItsMisfit)
{
  const PermeabilityFitResult r = fit_bundled("gel.csv", gel());
  EXPECT_TRUE(warns(r, "the residuals are correlated"));
  EXPECT_GT(r.rms_residual, 0.003); // above the 0.2 % noise of the file
  EXPECT_NEAR(std::log10(estimate(r, "K0").value / 1e-3), 0.0, 0.2);
  // The statistical interval misses the truth; widened by the model's stated accuracy it holds it.
  const ParameterEstimate &k = estimate(r, "K0");
  EXPECT_LT(k.lower_with_model, 1e-3);
  EXPECT_GT(k.upper_with_model, 1e-3);
}

TEST(PermeabilityFit, ClosedFormOnTheBundledPaperCurveSaysK0IsWeaklyIdentified)
{
  const PermeabilityFitResult r = fit_bundled("paper-parameters.csv", MaterialParameters{});
  EXPECT_LT(r.curves[0].hold_relaxation, 0.002); // under 0.1 % relaxation, plus 0.2 % noise
  EXPECT_TRUE(warns(r, "K0 is weakly identified"));
}

// With μ and λ free the inner refits of a profile have other minima; swept from the optimum, each
// point started from its neighbour's optimum and from the global one, the profile of an absolute
// gel fit is unimodal and its lowest point is the fit's own objective.
TEST(PermeabilityFit, ProfilesWithMuAndLambdaFreeAreSmooth)
{
  PermeabilityFitOptions o;
  o.free = {"K0", "mu", "lambda"};
  o.absolute_force = true;
  o.profile_points = 41;
  const PermeabilityFitResult r = fit_permeability({closed_form_curve(gel(), 11)}, start_from(gel(), 1e-2), o);
  EXPECT_EQ(r.profile_shape, "unimodal");
  const double lowest = *std::min_element(r.profile_rss.begin(), r.profile_rss.end());
  EXPECT_GE(lowest, r.statistics.rss * (1 - 1e-9));
  // Away from the optimum the profile rises on both sides, step by step.
  const std::size_t m = std::min_element(r.profile_rss.begin(), r.profile_rss.end()) - r.profile_rss.begin();
  for (std::size_t i = m + 1; i < r.profile_rss.size(); ++i)
    EXPECT_GE(r.profile_rss[i], r.profile_rss[i - 1] - 0.5 * r.statistics.residual_variance) << i;
  for (std::size_t i = m; i-- > 0;)
    EXPECT_GE(r.profile_rss[i], r.profile_rss[i + 1] - 0.5 * r.statistics.residual_variance) << i;
}

// An instrument export as a user has it (TriboScan layout, 60 Hz, approach from a negative depth,
// unloading, a force baseline, depth noise, the depth's zero 0.15 µm off contact): read, segmented,
// its contact point found, and fitted with absolute forces; K0 and μ are recovered within their
// statistical intervals and the uncertainty the contact point and baseline add, combined. (The
// baseline's drift is reported, not corrected: a 2 s approach measures it to ±0.08 µN/s, and even
// 0.5 nN/s over the 80 s curve moves log10 K0 here by −0.004, 1.7 statistical half-widths.)
TEST(PermeabilityFit, FitsAnInstrumentExportEndToEnd)
{
  MaterialParameters m = gel(); // μ = λ = 100 kPa
  m.initial_permeability = 1e-2; // D = 3.4 µm²/s: a²/D ≈ 300 s at R = 239 µm, 4.4 µm
  Sampling s;
  s.rate_hz = 60, s.approach_s = 2, s.approach_start_depth_um = -0.44, s.ramp_rate_um_per_s = 0.22;
  s.hold_depth_um = 4.4, s.hold_s = 60, s.unload_s = 10;
  s.noise = 0.003, s.depth_noise_um = 0.001, s.baseline_nN = 2000, s.depth_offset_um = 0.15;
  s.seed = 5;
  const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 239.0};
  const UnitInterval rule(24);
  const std::string file = testing::TempDir() + "instrument.txt";
  write_triboscan_export(file, synthetic_curve("export", s, 239.0, [&](double t) {
                           return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(),
                                                            m.consolidation_coefficient(), rule);
                         }));
  CurveMetadata radius;
  radius.indenter_radius_um = 239;
  std::vector<IndentationCurve> curves = read_indentation_curves(file, radius);
  prepare_curve(curves[0], {}, 10);
  ASSERT_TRUE(curves[0].prepared.contact_estimate);
  EXPECT_NEAR(curves[0].prepared.contact_estimate->depth_um, 0.15, 2 * curves[0].prepared.contact_estimate->uncertainty_um);
  EXPECT_TRUE(curves[0].prepared.segments.unloading_found());

  PermeabilityFitOptions o;
  o.free = {"K0", "mu"};
  o.absolute_force = true;
  o.profile_points = 0;
  const PermeabilityFitResult r = fit_permeability(curves, start_from(gel(), 1e-3), o);
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_NEAR(r.rms_residual, 0.003, 0.0003); // the noise
  ASSERT_EQ(r.curves[0].contact_effect_log10.size(), 2u);
  const double truth[2] = {-2.0, 2.0};
  for (unsigned int k = 0; k < 2; ++k)
    EXPECT_LE(std::abs(r.statistics.estimate(k) - truth[k]),
              std::hypot(r.statistics.half_width(k), r.curves[0].contact_effect_log10[k]))
      << r.statistics.names[k] << " = " << r.statistics.estimate(k);
}

// A testing machine's record as a user has it: a 3 mm ball pressed 30 µm into a gel, the record
// starting in contact under a 3 µm preload after two preconditioning cycles, compression negative,
// written by the project's writer as names and units rows (Sec, mm, N) with an unconnected second
// load channel. Read, reversed, cut, its contact extrapolated before the record and fitted with
// absolute forces: K0 and μ are recovered within their statistical intervals combined with the
// uncertainty the extrapolated contact adds, and again with the contact fitted (--fit-contact).
TEST(PermeabilityFit, FitsATestingMachineRecordEndToEnd)
{
  MaterialParameters m = gel();
  m.initial_permeability = 1.0; // D = 340 µm²/s: a²/D ≈ 130 s at R = 1.5 mm, 30 µm
  Sampling s;
  s.rate_hz = 10, s.ramp_rate_um_per_s = 1, s.hold_depth_um = 30, s.hold_s = 300, s.unload_s = 5;
  s.approach_s = 0, s.preload_depth_um = 3, s.precondition_cycles = 2, s.precondition_depth_um = 3;
  s.noise = 0.003, s.depth_noise_um = 0.02, s.seed = 7;
  const double radius = 1500;
  const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, radius};
  const UnitInterval rule(24);
  const std::string file = testing::TempDir() + "testing-machine.csv";
  write_testing_machine_table(file, synthetic_curve("machine", s, radius, [&](double t) {
                                return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(),
                                                                 m.consolidation_coefficient(), rule);
                              }));
  CurveMetadata metadata;
  metadata.indenter_radius_um = radius;
  std::vector<IndentationCurve> curves = read_indentation_curves(file, metadata);
  prepare_curve(curves[0], {}, 10);
  const CurvePreparation &p = curves[0].prepared;
  EXPECT_EQ(p.depth_sign, -1);
  EXPECT_TRUE(p.starts_in_contact);
  EXPECT_GT(p.segments.preconditioning.samples(), 100u);
  ASSERT_TRUE(p.contact_estimate);
  EXPECT_NEAR(p.contact_shift_um, 0.0, 2 * p.contact_estimate->uncertainty_um);

  PermeabilityFitOptions o;
  o.free = {"K0", "mu"};
  o.absolute_force = true;
  o.profile_points = 0;
  const double truth[2] = {0.0, 2.0};
  const PermeabilityFitResult r = fit_permeability(curves, start_from(gel(), 1e-1), o);
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_NEAR(r.rms_residual, 0.003, 0.0005);
  ASSERT_EQ(r.curves[0].contact_effect_log10.size(), 2u);
  for (unsigned int k = 0; k < 2; ++k)
    EXPECT_LE(std::abs(r.statistics.estimate(k) - truth[k]),
              std::hypot(r.statistics.half_width(k), r.curves[0].contact_effect_log10[k]))
      << r.statistics.names[k] << " = " << r.statistics.estimate(k);
  o.fit_contact = true;
  const PermeabilityFitResult fitted = fit_permeability(curves, start_from(gel(), 1e-1), o);
  EXPECT_TRUE(fitted.converged) << fitted.termination;
  for (unsigned int k = 0; k < 2; ++k)
    EXPECT_LE(std::abs(fitted.statistics.estimate(k) - truth[k]), fitted.statistics.half_width(k))
      << fitted.statistics.names[k] << " = " << fitted.statistics.estimate(k);
  EXPECT_NEAR(fitted.curves[0].fitted_contact_um, 0.0, fitted.curves[0].fitted_contact_half_width_um);
}

TEST(PermeabilityFit, PoroviscoelasticCurveIsRecoveredWithinItsIntervals)
{
  // The gel with a viscous solid well apart from its poroelastic time (τ = 5 s against a²/D ≈ 370 s):
  // K0, w and τ come back inside their intervals, and the poroelastic model, which cannot follow
  // the fast relaxation, leaves correlated residuals and loses the comparison.
  const PronySeries truth{{0.5}, {5.0}};
  const IndentationCurve c = viscous_curve(gel(), SolidModel::poroviscoelastic, truth, 3);
  PermeabilityFitOptions o;
  o.solid = SolidModel::poroviscoelastic;
  const PermeabilityFitResult pve = fit_permeability({c}, start_from(gel(), 1e-2), o);
  EXPECT_TRUE(pve.converged) << pve.termination;
  for (const auto &[name, value] : {std::pair<std::string, double>{"K0", 1e-3}, {"w_1", 0.5}, {"tau_1", 5.0}})
    {
      const ParameterEstimate &e = estimate(pve, name);
      EXPECT_TRUE(e.determined) << name;
      EXPECT_LT(e.lower, value) << name;
      EXPECT_GT(e.upper, value) << name;
    }
  EXPECT_NEAR(estimate(pve, "g_inf = G_inf/G0").value, 1 / 1.5, 0.02);
  EXPECT_NEAR(pve.rms_residual, 0.002, 0.0003);
  EXPECT_LT(std::abs(pve.noise.rho), 0.2);

  const PermeabilityFitResult pe = fit_permeability({c}, start_from(gel(), 1e-2), {});
  EXPECT_GT(pe.noise.rho, 0.5);
  EXPECT_GT(pe.rms_residual, 3 * pve.rms_residual);
  std::vector<ModelEvidence> models = {model_evidence(pe, "poroelastic"), model_evidence(pve, "poroviscoelastic")};
  EXPECT_EQ(choose_model(models), 1u);
}

// An instrument-like record of a poroviscoelastic gel (approach from a negative depth, the depth's
// zero 0.15 µm before the true contact, 20 Hz, unloading cut): the Hertzian onset assumes an elastic
// solid and puts the contact early; with the contact fitted as a nuisance parameter, the contact,
// K0, w and τ come back within their intervals (which now carry the contact's uncertainty) and the
// residuals are white.
TEST(PermeabilityFit, AFittedContactPointRecoversAViscousGel)
{
  MaterialParameters m = gel();
  m.initial_permeability = 1e-2; // a²/D ≈ 310 s at R = 239 µm, 4.4 µm: two decades above τ = 3 s
  const PronySeries truth{{0.5}, {3.0}};
  Sampling s;
  s.rate_hz = 20, s.approach_s = 2, s.approach_start_depth_um = -0.44, s.ramp_rate_um_per_s = 0.22;
  s.hold_depth_um = 4.4, s.hold_s = 60, s.unload_s = 10, s.noise = 0.003, s.depth_offset_um = 0.15, s.seed = 7;
  const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 239.0};
  const UnitInterval rule(24);
  IndentationCurve c = synthetic_curve("viscous", s, 239.0, [&](double t) {
    return RampHoldKernel(t, h, rule).force_and_derivatives(m.shear_modulus, m.lame_lambda, m.consolidation_coefficient(),
                                                            SolidModel::poroviscoelastic, truth)[0];
  });
  c.metadata.indenter_radius_um = 239;
  prepare_curve(c, {}, 10);
  ASSERT_TRUE(c.prepared.contact_estimate);
  PermeabilityFitOptions o;
  o.solid = SolidModel::poroviscoelastic;
  o.fit_contact = true;
  o.profile_points = 0;
  const PermeabilityFitResult r = fit_permeability({c}, start_from(gel(), 1e-3), o);
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_NEAR(r.curves[0].fitted_contact_um, 0.15, r.curves[0].fitted_contact_half_width_um);
  EXPECT_LT(r.curves[0].fitted_contact_half_width_um, 0.022); // under 0.5 % of the 4.4 µm depth
  // The detection's baseline, the onset fit's offset, is biased with it; the fitted offset corrects it.
  EXPECT_NEAR(1e3 * r.curves[0].fitted_baseline_offset_uN, -c.prepared.baseline_nN, 1e3 * r.curves[0].fitted_baseline_half_width_uN);
  for (const auto &[name, value] : {std::pair<std::string, double>{"K0", 1e-2}, {"w_1", 0.5}, {"tau_1", 3.0}})
    {
      const ParameterEstimate &e = estimate(r, name);
      EXPECT_LT(e.lower, value) << name << " = " << e.value;
      EXPECT_GT(e.upper, value) << name << " = " << e.value;
    }
  EXPECT_NEAR(r.rms_residual, 0.003, 0.0003);
  EXPECT_LT(std::abs(r.noise.rho), 0.1);
  EXPECT_TRUE(r.curves[0].contact_effect_log10.empty()); // in the covariance, not added beside it
}

// A viscous time τ = 100 s a quarter of the poroelastic time a²/D ≈ 370 s of a 25 µm sphere at 5 µm:
// on that curve alone K0 and w_1 trade off (correlation −0.999) and K0's interval spans ±0.08
// decades. A second curve of the same gel with a 5 µm sphere at 1 µm (a²/D ≈ 15 s) separates the two
// times: fitted jointly, K0's interval narrows by more than 10 and every estimate holds its truth.
TEST(PermeabilityFit, CurvesAtTwoRadiiSeparateThePoroelasticAndViscousTimes)
{
  const MaterialParameters m = gel();
  const PronySeries truth{{0.5}, {100.0}};
  auto curve = [&](const std::string &name, double radius, double depth, double rate, unsigned int seed) {
    Sampling s;
    s.rate_hz = 2, s.noise = 0.002, s.seed = seed, s.hold_s = 300;
    s.hold_depth_um = depth, s.ramp_rate_um_per_s = rate;
    const RampHoldHistory h{s.approach_s, rate, depth, radius};
    const UnitInterval rule(24);
    IndentationCurve c = synthetic_curve(name, s, radius, [&](double t) {
      return RampHoldKernel(t, h, rule).force_and_derivatives(m.shear_modulus, m.lame_lambda, m.consolidation_coefficient(),
                                                              SolidModel::poroviscoelastic, truth)[0];
    });
    c.metadata.indenter_radius_um = radius;
    prepare_curve(c, {ContactPointMethod::depth, BaselineMethod::none}, 10);
    return c;
  };
  const IndentationCurve large = curve("R25", 25, 5, 0.1, 21), small = curve("R5", 5, 1, 0.02, 22);
  PermeabilityFitOptions o;
  o.solid = SolidModel::poroviscoelastic;
  o.profile_points = 0;
  const PermeabilityFitResult alone = fit_permeability({large}, start_from(gel(), 1e-2), o);
  const PermeabilityFitResult joint = fit_permeability({large, small}, start_from(gel(), 1e-2), o);
  EXPECT_LT(alone.statistics.correlation(0, 1), -0.99); // log10 K0 and w_1
  const double width_alone = std::log10(estimate(alone, "K0").upper / estimate(alone, "K0").lower);
  const double width_joint = std::log10(estimate(joint, "K0").upper / estimate(joint, "K0").lower);
  EXPECT_GT(width_alone, 10 * width_joint) << width_alone << " against " << width_joint;
  for (const auto &[name, value] : {std::pair<std::string, double>{"K0", 1e-3}, {"w_1", 0.5}, {"tau_1", 100.0}})
    {
      const ParameterEstimate &e = estimate(joint, name);
      EXPECT_LT(e.lower, value) << name << " = " << e.value;
      EXPECT_GT(e.upper, value) << name << " = " << e.value;
    }
}

TEST(PermeabilityFit, PoroelasticCurveKeepsThePoroelasticModel)
{
  // On a curve without a viscous solid the Prony weight goes to (near) zero, K0 stays inside its
  // interval, and the comparison keeps the simpler model: two more parameters do not pay for
  // themselves against the AR(1) likelihood's penalty.
  const IndentationCurve c = viscous_curve(gel(), SolidModel::poroelastic, {}, 4);
  PermeabilityFitOptions o;
  o.solid = SolidModel::poroviscoelastic;
  const PermeabilityFitResult pve = fit_permeability({c}, start_from(gel(), 1e-2), o);
  const PermeabilityFitResult pe = fit_permeability({c}, start_from(gel(), 1e-2), {});
  EXPECT_TRUE(pe.converged && pve.converged);
  EXPECT_LT(estimate(pve, "w_1").value, 0.02);
  EXPECT_LT(estimate(pe, "K0").lower, 1e-3);
  EXPECT_GT(estimate(pe, "K0").upper, 1e-3);
  std::vector<ModelEvidence> models = {model_evidence(pe, "poroelastic"), model_evidence(pve, "poroviscoelastic")};
  EXPECT_EQ(choose_model(models), 0u);
}
