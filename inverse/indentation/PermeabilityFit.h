// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The Ceres fit of the permeability K0 (and on request μ, λ) to indentation force-relaxation
// curves, with its uncertainty: covariance intervals, the profile of the objective over log10 K0,
// rank deficiency and the combinations the data determine.

#include "forward/MaterialParameters.h"
#include "forward/indentation/IndentationModel.h"
#include "forward/indentation/SolidRelaxation.h"
#include "inverse/FitStatistics.h"
#include "inverse/ProfileLikelihood.h"
#include "inverse/indentation/CorrelatedNoise.h"
#include "inverse/indentation/IndentationCurve.h"

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace jointcal
{
  // The loss on each residual: least squares, or Huber's or Cauchy's with the scale loss_scale.
  enum class RobustLoss
  {
    none,
    huber,
    cauchy
  };
  inline const Words<RobustLoss> &robust_losses()
  {
    static const Words<RobustLoss> words{{"none", RobustLoss::none}, {"huber", RobustLoss::huber},
                                         {"cauchy", RobustLoss::cauchy}};
    return words;
  }

  struct PermeabilityFitOptions
  {
    IndentationModelKind model = IndentationModelKind::closed_form; // the fidelity level
    SolidModel solid = SolidModel::poroelastic; // closed form: a viscous solid adds Prony terms (SolidRelaxation.h)
    unsigned int prony_terms = 1;            // of a viscous solid, 1 to max_prony_terms
    bool fit_contact = false;                // closed form: each curve's contact point a fitted nuisance parameter
    IndentationFeOptions fe;                 // discretisation of the FE model
    double fd_step_log10 = 0.02;             // FE: forward-difference step in log10 units (see FeResidual.h)
    // How closely the model can follow a real curve [fraction of the peak]; 0: the model's own figure,
    // 2 % for the closed form (its error grows with a/R) and 0.5 % for the default FE level, each above
    // what `jointcal tradeoff indentation` measures against a fine FE reference (BENCHMARKS.md).
    double model_accuracy = 0;
    std::vector<std::string> free = {"K0"};  // any of K0, mu, lambda
    bool absolute_force = false;             // default: peak-normalised curves
    RobustLoss loss = RobustLoss::none;
    double loss_scale = 0.01;                // [fraction of the peak force]
    double log10_bounds[3][2] = {{-8, 2}, {-1, 7}, {-1, 8}}; // log10 K0 [µm²], μ [kPa], λ [kPa]
    unsigned int max_iterations = 100;
    unsigned int scan_points = 21;           // start: best of a scan of log10 K0 over its bounds (0: none)
    unsigned int profile_points = 101;       // over the bounds of log10 K0 (0: none)
    unsigned int quadrature_points = 24;     // of the closed-form ramp integral
    unsigned int threads = 2;                // Ceres's, for the Jacobians (1 where curves are fitted in parallel)
    bool progress = false;                   // one line per iteration on stderr
    std::string journal;                     // FE: evaluation journal file (empty: none; EvaluationJournal.h)
    bool resume = false;                     // FE: take the solves the journal already holds instead of solving
    void validate() const;                   // throws InputError naming the option
  };

  struct ParameterEstimate
  {
    std::string name, unit;
    double value = 0, lower = 0, upper = 0;  // 95 % interval
    bool determined = true, at_bound = false;
    std::string interval;                    // "covariance", "profile", or "not determined"
    // K0 only: the interval widened by the shift a model error of PermeabilityFitOptions::model_accuracy
    // would cause (accuracy / sensitivity, in log10 K0); the statistical interval covers noise only.
    double lower_with_model = 0, upper_with_model = 0;
  };

  struct CurveFit
  {
    std::string name;
    std::vector<double> time_s, data, model; // fitted samples, in units of the measured peak force
    double peak_factor = 1;                  // the fitted s (peak-normalised fits)
    double hold_relaxation = 0;              // measured: 1 − (mean of the last tenth of the hold)/peak
    double lag1_autocorrelation = 0;         // of the residuals: near 0 for noise, near 1 for a missed shape
    double fitted_contact_um = NAN;          // a fitted contact point's recorded depth [µm] (NaN: not fitted)
    double fitted_contact_half_width_um = NAN; // its 95 % half-width [µm]
    double fitted_baseline_offset_uN = NAN;  // the baseline fitted beside it, beyond the one subtracted [µN]
    double fitted_baseline_half_width_uN = NAN; // its 95 % half-width [µN]
    std::string source, format;
    CurvePreparation prepared;               // segments, contact point, baseline, notes
    // The 95 % half-width each free parameter [log10 units] inherits from a detected contact point
    // and baseline (ContactPointEffect.h); empty when the contact point was given.
    std::vector<double> contact_effect_log10;
  };

  struct IterationRecord
  {
    unsigned int iteration;
    double cost, seconds;
    std::vector<double> log10_parameters;    // K0, μ, λ
  };

  // The unit of a free column's change: decades for the log10 parameters, none for a Prony weight.
  inline std::string column_unit(const std::string &name) { return name.rfind("log10_", 0) == 0 ? " decades" : ""; }

  struct PermeabilityFitResult
  {
    MaterialParameters material;             // the fitted values
    SolidModel solid = SolidModel::poroelastic;
    PronySeries prony;                       // a viscous solid's fitted terms (G(t) = μ [1 + Σ w_i e^(−t/τ_i)])
    std::vector<ParameterEstimate> estimates; // free parameters, Prony terms, then k = K0/μ_f, ν, D, G0, g∞
    FitStatistics statistics;                // of the free log10 parameters and the peak factors
    std::vector<std::string> determined, undetermined; // combinations of log10 parameters
    std::vector<CurveFit> curves;
    std::vector<double> profile_log10_K0, profile_rss; // the profile's grid over the bounds of log10 K0
    ProfileLikelihood profile;               // the grid and the optimum: the 95 % set {RSS ≤ RSS_min + s² χ²₁(0.95)}
    std::string profile_shape;               // "unimodal", or where its second valley lies (ProfileLikelihood.h)
    double rms_residual = 0;                 // [fraction of the peak force]
    Ar1Noise noise;                          // the residuals as AR(1) noise, which the intervals admit
    std::vector<ModelEvidence> comparison;   // when several models were fitted to the same curves
    double max_sensitivity = 0;              // max |∂r/∂log10 K0| [fraction of the peak per decade]
    std::vector<std::string> warnings;
    std::vector<IterationRecord> iterations;
    std::vector<std::array<double, 4>> fe_solves; // FE: log10 K0, μ, λ and wall time [s] of every solve
    unsigned int resumed_solves = 0;         // FE: of those, read back from the journal
    std::string termination;
    bool converged = false;
    unsigned int evaluations = 0;
    double seconds = 0;
  };

  // A fit as the comparison of models sees it (CorrelatedNoise.h): its free parameters, RMS, AR(1)
  // noise and K0 estimate.
  ModelEvidence model_evidence(const PermeabilityFitResult &r, const std::string &model);

  PermeabilityFitResult fit_permeability(const std::vector<IndentationCurve> &curves, const MaterialParameters &start,
                                         const PermeabilityFitOptions &options);

  // "poroelastic", "poroviscoelastic (2 Prony terms)", ...: a fit's solid as the printout names it.
  std::string solid_model_name(const PermeabilityFitOptions &o);

  // Each solid model's fit to the same curves (options: one per model) and which the data support:
  // with several models, the one choose_model() prefers by its AR(1) BIC. fitted(i, fit) is called
  // as each fit ends (e.g. to print it).
  struct ComparedFits
  {
    std::vector<PermeabilityFitResult> fits;
    std::vector<ModelEvidence> evidence;
    std::size_t chosen = 0;
    const PermeabilityFitResult &preferred() const { return fits[chosen]; }
  };
  ComparedFits fit_and_compare(const std::vector<IndentationCurve> &curves, const MaterialParameters &start,
                               const std::vector<PermeabilityFitOptions> &options,
                               const std::function<void(std::size_t, const PermeabilityFitResult &)> &fitted = {});
} // namespace jointcal
