// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Growth laws ϑ̇ = k_b b(χ) + k_m Ξ_ref ⟨Ξ/Ξ_ref⟩^γ (paper eqs. 2–4 for b ≡ 1 and γ = 1; docs/model.md,
// (M14)–(M16)): a biological rate shaped along the proximo-distal axis and one stimulus Ξ,
// a small function of the converged quadrature-point state, through the Macaulay bracket: pore
// pressure, seepage divergence, compressive stretch (eq. 11) or tension.

#include "forward/GrowthParameters.h"

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace jointcal
{
  // The converged state of one quadrature point at the end of a time step.
  struct GrowthPointState
  {
    double pressure;   // p [kPa]
    double Je_minus_one;     // Je − 1 at the end of the step
    double Je_old_minus_one; // Je − 1 at the start of the step
    double dt;         // step length [s]
    double biological; // b(X) of the biological rate at the point's reference position (GrowthParameters)
    dealii::Tensor<2, 3> be_minus_identity; // F_e F_eᵀ − I of the elastic part F_e = F/ϑ at the end of the step
  };

  using Stimulus = double (*)(const GrowthPointState &);

  // Ξ = 0: purely biological growth.
  inline double no_stimulus(const GrowthPointState &) { return 0.0; }

  // Ξ = p: pore pressure (the paper's main model).
  inline double pore_pressure(const GrowthPointState &s) { return s.pressure; }

  // Ξ = div w: by the local fluid balance ϑ³ J̇e + J div_x w = 0 the seepage divergence equals
  // −d(ln Je)/dt, the rate of solid compression, a consistent finite-strain quantity.
  inline double seepage_divergence(const GrowthPointState &s) { return -(std::log1p(s.Je_minus_one) - std::log1p(s.Je_old_minus_one)) / s.dt; }

  // Ξ = −Δnorm, Δnorm = √((λx² + λy² + λz²)/3) − 1 (paper eq. 11), λ_i = |F_e e_i| the stretches of
  // the solid's elastic part along the global axes (growth itself is no stretch a cell senses):
  // Σλ_i² = tr(F_eᵀF_e) = 3 + tr(b_e − I). The sign turned so that compression is positive, as for
  // the pressure; a state, not a rate. Written as −x/(1 + √(1 + x)), x = tr(b_e − I)/3, exact in
  // floating point for small strains.
  inline double stretch_compression(const GrowthPointState &s)
  {
    const double x = dealii::trace(s.be_minus_identity) / 3;
    return -x / (1 + std::sqrt(1 + x));
  }

  // Ξ = the largest principal Green–Lagrange strain of F_e (the eigenvalues of ½(C_e − I) are those
  // of ½(b_e − I)): positive where the solid is stretched in some direction, e.g. where a tendon
  // pulls; the Macaulay bracket keeps tension only.
  inline double tension(const GrowthPointState &s)
  {
    return dealii::eigenvalues(dealii::symmetrize(0.5 * s.be_minus_identity))[0];
  }

  class GrowthLaw
  {
  public:
    GrowthLaw(double biological_rate, double mechanical_rate, Stimulus stimulus, const GrowthParameters &shape = {})
      : kb_(biological_rate), km_(mechanical_rate), stimulus_(stimulus), shape_(shape) {}

    // ϑ̇ [1/s]; only compression (Ξ > 0) adds mechanical growth (Macaulay bracket).
    double rate(const GrowthPointState &s) const { return kb_ * s.biological + km_ * stimulus(s); }
    // The mechanical drive Ξ_ref ⟨Ξ/Ξ_ref⟩^γ (⟨Ξ⟩ for γ = 1), in the stimulus's unit.
    double stimulus(const GrowthPointState &s) const
    {
      const double x = std::max(stimulus_(s), 0.0);
      const double gamma = shape_.mechanical_exponent, reference = shape_.stimulus_reference;
      return gamma == 1.0 ? x : reference * std::pow(x / reference, gamma);
    }
    bool grows() const { return kb_ != 0.0 || km_ != 0.0; }
    // b(X) at a reference position [µm], once per quadrature point (PointHistory::biological).
    double biological_factor(const dealii::Point<3> &X) const { return shape_.biological_factor(X); }

  private:
    double kb_, km_;
    Stimulus stimulus_;
    GrowthParameters shape_; // exponent, reference and biological profile
  };

  inline GrowthLaw make_growth_law(const GrowthParameters &g)
  {
    switch (g.law)
      {
        case GrowthLawKind::constant: return {g.biological_rate, 0.0, no_stimulus, g};
        case GrowthLawKind::pressure: return {g.biological_rate, g.mechanical_rate, pore_pressure, g};
        case GrowthLawKind::seepage_divergence: return {g.biological_rate, g.mechanical_rate, seepage_divergence, g};
        case GrowthLawKind::stretch: return {g.biological_rate, g.mechanical_rate, stretch_compression, g};
        case GrowthLawKind::tension: return {g.biological_rate, g.mechanical_rate, tension, g};
        case GrowthLawKind::none: break;
      }
    return {0.0, 0.0, no_stimulus, g};
  }
} // namespace jointcal
