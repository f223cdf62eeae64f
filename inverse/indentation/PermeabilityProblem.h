// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The least-squares problem of the permeability fit: one Ceres residual block per fitted sample
// (so that a robust loss acts on each residual), over log10 K0, log10 μ, log10 λ and one peak
// factor per curve, with the model of the options (closed form, or the FE model with its cache).

#include "inverse/EvaluationJournal.h"
#include "inverse/indentation/ClosedFormResidual.h"
#include "inverse/indentation/FeResidual.h"
#include "inverse/indentation/PermeabilityFit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace jointcal
{
  extern const char *const permeability_parameter_names[3]; // K0, mu, lambda
  bool is_free(const PermeabilityFitOptions &o, unsigned int k);

  // A point of the problem: what the profile and the start scan move between.
  struct PermeabilityState
  {
    std::array<double, 3> theta{};      // log10 K0, μ, λ
    std::vector<double> prony, scales, contact_shifts, baseline_offsets;
  };

  struct PermeabilityProblem
  {
    double theta[3];               // log10 K0, μ, λ
    std::vector<double> prony;     // a viscous solid's w_1…w_N, then log10 τ_1…τ_N [s] (PronySeries)
    std::vector<double> scales;    // per-curve peak factors
    std::vector<double> contact_shifts; // per-curve contact shifts [µm] when the contact is fitted (else empty)
    std::vector<double> baseline_offsets; // and the baseline's offsets beside them [fraction of the measured peak]
    std::vector<double *> free;    // the blocks that vary, in reporting order: parameters, Prony terms,
                                   // contact shifts, baseline offsets, peak factors
    std::vector<std::string> free_names;
    ClosedFormPeaks peaks{theta, prony, contact_shifts}; // closed form: each curve's model peak force, per evaluation
    ceres::Problem problem;
    UnitInterval rule;
    std::unique_ptr<EvaluationJournal> journal;         // FE, when asked for
    std::unique_ptr<JournaledCache> fe_solves;          // FE: every curve's solves, journaled when asked for
    std::vector<std::unique_ptr<FeCurveCache>> caches; // FE: one per curve

    // The curves must outlive the problem.
    PermeabilityProblem(const std::vector<IndentationCurve> &curves, const MaterialParameters &m,
                        const PermeabilityFitOptions &o);

    ceres::Solver::Summary solve(const PermeabilityFitOptions &o, ceres::IterationCallback *callback = nullptr);

    PermeabilityState state() const;
    void set(const PermeabilityState &s);
    PronySeries prony_series() const; // the viscous solid's terms at the present point
    // The columns of the material and Prony parameters; the contact shifts and baseline offsets follow them.
    unsigned int parameter_columns() const
    {
      return unsigned(free.size() - scales.size() * !scales_fixed - contact_shifts.size() - baseline_offsets.size());
    }
    bool scales_fixed = false;     // absolute forces: no peak factors

    // The residual sum of squares with log10 K0 held at a value and the other free blocks refitted
    // from the given start; the refitted blocks are left in the problem.
    double rss_at_log10_K0(double value, const PermeabilityState &start, const PermeabilityFitOptions &o);

    // Residuals (without the robust loss) and their Jacobian with respect to the free blocks.
    void evaluate(Eigen::VectorXd &r, Eigen::MatrixXd *J);
  };
} // namespace jointcal
