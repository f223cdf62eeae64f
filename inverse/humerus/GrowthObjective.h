// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The growth fit's χ² (docs/design.md, Fidelity levels; docs/model.md (M31)), over the four epicondyle metrics:
//   absolute:          Σ over both groups of ((predicted − mean)/SE)²            (8 terms)
//   treatment effect:  Σ of ((Δpredicted − Δmean)/√(SE_c² + SE_g²))², Δ = control − GSK101 (4 terms)
// The second removes the baseline mismatch of the 17-dpa mesh (it has no lateral epicondyle).
// With a map noise σ, the map term adds (RMS/σ)² of each group's map misfit (absolute), or of the
// treatment effect's map misfit with √2 σ (treatment effect): the measured maps say where the
// epicondyles are, which the areas and volumes do not. The metrics of one group correlate
// (r = 0.67–0.92 over the limbs of the shared table), so a diagonal χ² counts them nearly twice;
// the correlated χ² uses their covariance.

#include "forward/humerus/GrowthModel.h"
#include "inverse/humerus/GrowthTargets.h"

#include "forward/Words.h"

#include <string>
#include <vector>

namespace jointcal
{
  struct ChiSquareTerm
  {
    std::string name;        // "control lateral_epicondyle_area", "effect medial_epicondyle_volume", ...
    double predicted = 0, measured = 0, se = 0;
    double value() const { return ((predicted - measured) / se) * ((predicted - measured) / se); }
  };

  enum class GrowthObjective
  {
    absolute,
    treatment_effect
  };
  inline const Words<GrowthObjective> &growth_objectives()
  {
    static const Words<GrowthObjective> words{{"absolute", GrowthObjective::absolute},
                                              {"treatment-effect", GrowthObjective::treatment_effect}};
    return words;
  }

  // maps: the RMS misfits of the predicted maps, needed when targets.map_term().
  std::vector<ChiSquareTerm> chi_square_terms(GrowthObjective objective, const MetricValues &control,
                                              const MetricValues &gsk101, const GrowthTargets &targets,
                                              const MapMisfit &maps = {});
  // The sum of the terms' values: the diagonal χ².
  double chi_square(const std::vector<ChiSquareTerm> &terms);
  // The objective's χ²: the diagonal one, or with targets.correlated each group's metric residuals r
  // weighed by the inverse covariance of its means, rᵀC⁻¹r (treatment effect: C_control + C_gsk101),
  // plus the map terms.
  double chi_square(GrowthObjective objective, const MetricValues &control, const MetricValues &gsk101,
                    const GrowthTargets &targets, const MapMisfit &maps = {});
} // namespace jointcal
