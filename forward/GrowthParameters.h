#pragma once
// Growth law ϑ̇ = k_b + k_m⟨Ξ⟩ (paper eqs. 2–4) and the growth-volume convention (MODEL.md).

#include "forward/Words.h"

#include <deal.II/base/parameter_handler.h>

namespace jointcal
{
  // The stimulus Ξ of the rate: none (no growth), constant (k_b only), pore pressure p, or the
  // divergence of the seepage velocity.
  enum class GrowthLawKind
  {
    none,
    constant,
    pressure,
    seepage_divergence
  };
  inline const Words<GrowthLawKind> &growth_laws()
  {
    static const Words<GrowthLawKind> words{{"none", GrowthLawKind::none},
                                            {"constant", GrowthLawKind::constant},
                                            {"pressure", GrowthLawKind::pressure},
                                            {"seepage divergence", GrowthLawKind::seepage_divergence}};
    return words;
  }

  struct GrowthParameters
  {
    GrowthLawKind law = GrowthLawKind::none;
    // True when the law has a mechanical stimulus (pressure or seepage divergence), which a fit of k_m needs.
    bool mechanical() const { return law == GrowthLawKind::pressure || law == GrowthLawKind::seepage_divergence; }
    double biological_rate = 2.0e-5; // k_b [1/s]
    double mechanical_rate = 1.0e-5; // k_m [1/(kPa·s)] for Ξ = p; [-] for Ξ = div w
    // true: elastic energy per grown volume (τ = ϑ³τ_E − pJ I, storage weighted by ϑ³);
    // false: the paper's convention without the ϑ³ weights.
    bool consistent_volume = true;

    // The entries of this section with `defaults` as their defaults (a file then changes only what it sets).
    static void declare(dealii::ParameterHandler &prm, const GrowthParameters &defaults);
    static void declare(dealii::ParameterHandler &prm) { declare(prm, GrowthParameters()); }
    void parse(dealii::ParameterHandler &prm);
    void validate() const;
  };
} // namespace jointcal
