// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Growth law ϑ̇ = k_b + k_m⟨Ξ⟩ (paper eqs. 2–4, docs/model.md (M15)) and the growth-volume convention
// (docs/model.md (M4)).

#include "forward/BiologicalField.h"
#include "forward/Words.h"

#include <deal.II/base/parameter_handler.h>

#include <deal.II/base/point.h>

#include <array>
#include <memory>
#include <string>

namespace jointcal
{
  // The stimulus Ξ of the rate: none (no growth), constant (k_b only), pore pressure p, the
  // divergence of the seepage velocity, the compressive stretch −Δnorm (paper eq. 11), or the
  // tension (the largest principal Green–Lagrange strain of the elastic part).
  enum class GrowthLawKind
  {
    none,
    constant,
    pressure,
    seepage_divergence,
    stretch,
    tension
  };
  inline const Words<GrowthLawKind> &growth_laws()
  {
    static const Words<GrowthLawKind> words{{"none", GrowthLawKind::none},
                                            {"constant", GrowthLawKind::constant},
                                            {"pressure", GrowthLawKind::pressure},
                                            {"seepage divergence", GrowthLawKind::seepage_divergence},
                                            {"stretch", GrowthLawKind::stretch},
                                            {"tension", GrowthLawKind::tension}};
    return words;
  }

  struct GrowthParameters
  {
    GrowthLawKind law = GrowthLawKind::none;
    // True when the law has a mechanical stimulus (all but none and constant), which a fit of k_m needs.
    bool mechanical() const { return law != GrowthLawKind::none && law != GrowthLawKind::constant; }
    double biological_rate = 2.0e-5; // k_b [1/s]
    double mechanical_rate = 1.0e-5; // k_m [1/(kPa·s)] for Ξ = p; [-] for Ξ = div w; [1/s] for stretch, tension
    // true: elastic energy per grown volume (τ = ϑ³τ_E − pJ I, storage weighted by ϑ³);
    // false: the paper's convention without the ϑ³ weights.
    bool consistent_volume = true;

    // The wider family (docs/model.md (M14)): ϑ̇ = k_b b(χ) + k_m Ξ_ref ⟨Ξ/Ξ_ref⟩^γ. γ = 1 is the paper's law,
    // whatever Ξ_ref; k_m keeps its units for every γ.
    double mechanical_exponent = 1;  // γ > 0
    double stimulus_reference = 1;   // Ξ_ref > 0 [kPa for Ξ = p; 1/s for Ξ = div w; - for stretch, tension]
    // b(χ) = c0 + c1 χ + c2 χ² + c3 χ³ (proportional to chondrocyte density), χ = (z + L − R)/L:
    // 0 at the humerus's proximal cut, 1 at the cap's apex. The paper used b ≡ 1 (a flat density).
    std::array<double, 4> biological_profile{{1, 0, 0, 0}};
    double joint_length = 1250;      // L [µm]: 500 µm × the humerus's grid scale 2.5
    double cap_radius = 250;         // R [µm]: 100 µm × 2.5
    // Or b(X) from a field of samples (BiologicalField.h), e.g. a measured chondrocyte density: its
    // CSV file (read by parse), empty for the cubic; and its samples once read.
    std::string biological_field;
    std::shared_ptr<const BiologicalField> field;
    // The treated (GSK101) group's mechanosensitivity: k_m(GSK101) = α k_m, α ∈ [0, 1] (the paper: 0).
    double treated_mechanosensitivity = 0;

    // b of the cubic at reference height z [µm].
    double biological_profile_at(double z) const;
    // b at reference position X [µm]: the field's where there is one, else the cubic's.
    double biological_factor(const dealii::Point<3> &X) const { return field ? field->at(X) : biological_profile_at(X[2]); }

    // The entries of this section with `defaults` as their defaults (a file then changes only what it sets).
    static void declare(dealii::ParameterHandler &prm, const GrowthParameters &defaults);
    static void declare(dealii::ParameterHandler &prm) { declare(prm, GrowthParameters()); }
    void parse(dealii::ParameterHandler &prm);
    void validate() const;
  };
} // namespace jointcal
