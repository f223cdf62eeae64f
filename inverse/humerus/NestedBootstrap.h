// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The parametric bootstrap of a nested test whose added parameter sits on its bound under the null
// (α = 0: the paper's GSK101 group has no mechanosensitivity), where the mixture ½χ²₀ + ½χ²₁ of
// HypothesisComparison.h is a large-sample limit only. B sets of group means are drawn about the
// null's fitted prediction m₀ with the targets' errors,
//   y*_g = m₀_g + L_g z,  z ~ N(0, I),  L_g L_gᵀ = C_g (the group's covariance of its means with
//   the correlated χ², else diag SE²),
// each is fitted by both hypotheses (local searches from both optima; the alternative also from
// the null's replicate optimum, so that Δχ²* ≥ 0 up to the searches' tolerance), and
//   p = (1 + #{b: Δχ²*_b ≥ Δχ²}) / (B + 1),  Δχ²*_b = χ²*_null,b − χ²*_alt,b.
// Both hypotheses must be one model (the same configuration and loading): the replicates re-use its
// response cycles and cost shapes only. Draws are reproducible from the seed (with one C++ standard
// library: its normal distribution fixes them). A replicate's searches are local only, shorter than
// the fits to the measured targets: an alternative that stops short makes Δχ²* small and p small.

#include "inverse/humerus/GrowthFit.h"

#include <cstdint>
#include <random>
#include <vector>

namespace jointcal
{
  struct BootstrapOptions
  {
    unsigned int replicates = 0;         // B; 0: no bootstrap
    unsigned int local_evaluations = 40; // per replicate and hypothesis (BOBYQA)
    std::uint64_t seed = 1;
  };

  struct BootstrapTest
  {
    std::vector<double> delta_chi2; // Δχ²* of each replicate
    unsigned int exceed = 0;        // replicates with Δχ²* ≥ the observed Δχ²
    double p_value = 1;             // (1 + exceed)/(B + 1)
    double seconds = 0;
  };

  // The targets of one replicate: the means drawn about the predicted metrics, the errors and
  // covariances kept, no maps (a replicate cannot draw a measured map).
  GrowthTargets draw_targets(const GrowthTargets &targets, const MetricValues &control, const MetricValues &gsk101,
                             std::mt19937_64 &random);

  // null: the fit options of the null (its bounds, α fixed), alternative: the same with α free;
  // their optima from the fits to the measured targets; both in the same bounds. The χ² must have
  // no map term.
  BootstrapTest bootstrap_nested_test(const GrowthModel &model, const GrowthTargets &targets,
                                      const GrowthFitOptions &null, const GrowthEvaluation &null_optimum,
                                      const GrowthFitOptions &alternative, const GrowthEvaluation &alternative_optimum,
                                      double observed_delta_chi2, const BootstrapOptions &options);
} // namespace jointcal
