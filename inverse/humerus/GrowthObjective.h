#pragma once
// The growth fit's χ² (DESIGN.md, MODEL.md scene 1), over the four epicondyle metrics:
//   absolute:          Σ over both groups of ((predicted − mean)/SE)²            (8 terms)
//   treatment effect:  Σ of ((Δpredicted − Δmean)/√(SE_c² + SE_g²))², Δ = control − GSK101 (4 terms)
// The second removes the baseline mismatch of the 17-dpa mesh (it has no lateral epicondyle).
// With a map noise σ, the map term adds (RMS/σ)² of each group's map misfit (absolute), or of the
// treatment effect's map misfit with √2 σ (treatment effect): the measured maps say where the
// epicondyles are, which the areas and volumes do not.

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
  double chi_square(const std::vector<ChiSquareTerm> &terms);
} // namespace jointcal
