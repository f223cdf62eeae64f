#pragma once
// Constitutive laws of the growing biphasic tissue (paper eqs. 7–10, MODEL.md "Constitutive laws").
// Everything is written in 3-D tensors so that the same laws serve 3-D and axisymmetric scenes.

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include "forward/GrowthParameters.h"
#include "forward/Kinematics.h"
#include "forward/MaterialParameters.h"

#include <cmath>

namespace jointcal
{
  using Tensor2 = dealii::Tensor<2, 3>;
  using Vector3 = dealii::Tensor<1, 3>;

  // The coefficients of the Kirchhoff stress and of its spatial tangent at one material point.
  // τ = g_ϑ μ b_e + σ_iso I, where b_e = F_e F_eᵀ and g_ϑ = ϑ³ (consistent) or 1 (paper).
  struct StressState
  {
    Tensor2 be;           // elastic left Cauchy–Green tensor b/ϑ²
    double shear_weight;  // g_ϑ μ
    double isotropic;     // σ_iso = g_ϑ (f(Je) − μ) − p J   (τ = g_ϑ μ b_e + σ_iso I)
    double volumetric;    // g_ϑ f'(Je) Je − p J           (coefficient of tr(∇δu) tr(∇Δu))
    Tensor2 tau;          // Kirchhoff stress τ
  };

  class BiphasicMaterial
  {
  public:
    BiphasicMaterial(const MaterialParameters &m, const GrowthParameters &g) : m_(m), consistent_(g.consistent_volume) {}

    const MaterialParameters &parameters() const { return m_; }

    // Weight of the grown volume: ϑ³ in the consistent convention, 1 in the paper's.
    double growth_weight(double theta) const { return consistent_ ? theta * theta * theta : 1.0; }

    // Volumetric (compaction-point) stress f(Je) = λ(1 − n0)² [Je/(1 − n0) − Je/(Je − n0)] (eq. 9),
    // evaluated as λ(1 − n0) Je (Je − 1)/(Je − n0) from the accurate deviation Je − 1.
    double volumetric_stress(double Je, double Je_minus_one) const
    {
      const double n0 = m_.initial_solid_fraction;
      return m_.lame_lambda * (1.0 - n0) * Je * Je_minus_one / (Je - n0);
    }

    // f'(Je) = λ(1 − n0)² [1/(1 − n0) + n0/(Je − n0)²].
    double volumetric_stress_derivative(double Je) const
    {
      const double n0 = m_.initial_solid_fraction, a = 1.0 - n0;
      return m_.lame_lambda * a * a * (1.0 / a + n0 / ((Je - n0) * (Je - n0)));
    }

    StressState stress(const Kinematics &k, double p) const
    {
      const double g = growth_weight(k.theta);
      const Tensor2 I = dealii::unit_symmetric_tensor<3>();
      const double f = volumetric_stress(k.Je, k.Je_minus_one);
      StressState s;
      s.be = k.be_minus_identity + I;
      s.shear_weight = g * m_.shear_modulus;
      s.isotropic = g * (f - m_.shear_modulus) - p * k.J;
      s.volumetric = g * volumetric_stress_derivative(k.Je) * k.Je - p * k.J;
      s.tau = s.shear_weight * k.be_minus_identity + (g * f - p * k.J) * I; // τ = g_ϑ τ_E(F_e) − pJ I (eqs. 7–9)
      return s;
    }

    // Hydraulic permeability k(Je) = (K0/μ_f) ((Je − n0)/(1 − n0))^κ (eq. 10, with Je, MODEL.md).
    double permeability(double Je) const
    {
      const double n0 = m_.initial_solid_fraction;
      return m_.hydraulic_permeability() * std::pow((Je - n0) / (1.0 - n0), m_.permeability_exponent);
    }

    // dk/dJe = κ k / (Je − n0).
    double permeability_derivative(double Je) const
    {
      return m_.permeability_exponent * permeability(Je) / (Je - m_.initial_solid_fraction);
    }

    // The compaction point: states with Je ≤ n0S are unphysical.
    bool admissible(double Je) const { return Je > m_.initial_solid_fraction && std::isfinite(Je); }

  private:
    MaterialParameters m_;
    bool consistent_;
  };
} // namespace jointcal
