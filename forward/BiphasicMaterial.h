// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Constitutive laws of the growing biphasic tissue (paper eqs. 7–10, docs/model.md, Constitutive laws).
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

  // The spatial gradient of a test (or trial) function N e_a: G = e_a ⊗ g + h e_θ ⊗ e_θ, with g = ∇ₓN
  // and h the hoop part (N/r for the radial component of an axisymmetric scene, else 0).
  struct TestGradient
  {
    unsigned int a; // displacement component
    Vector3 g;
    double h;
    double trace() const { return g[a] + h; }
  };

  // The Kirchhoff stress at one material point and its linearisation.
  // τ = g_ϑ μ b_e + σ_iso I, where b_e = F_e F_eᵀ and g_ϑ = ϑ³ (consistent) or 1 (paper).
  struct StressState
  {
    Tensor2 be;           // elastic left Cauchy–Green tensor b/ϑ²
    double shear_weight;  // g_ϑ μ
    double isotropic;     // σ_iso = g_ϑ (f(Je) − μ) − p J   (τ = g_ϑ μ b_e + σ_iso I)
    double volumetric;    // g_ϑ f'(Je) Je − p J           (coefficient of tr(∇δu) tr(∇Δu))
    double J;             // det F (∂τ/∂p = −J I)
    Tensor2 tau;          // Kirchhoff stress τ

    // The momentum residual's integrand τ : G_i.
    double residual(const TestGradient &i) const { return (tau * i.g)[i.a] + tau[2][2] * i.h; }
    // ∂(τ : G_i)/∂p per unit p: −J tr G_i.
    double pressure_tangent(const TestGradient &i) const { return -J * i.trace(); }

    // The row of the displacement tangent of one test function G_i:
    //   K_ij = c tr G_i tr G_j − σ_iso G_i : G_jᵀ + g_ϑ μ G_i : (G_j b_e), c = volumetric.
    class TangentRow
    {
    public:
      TangentRow(const StressState &s, const TestGradient &i)
        : s_(s), i_(i), tr_i_(i.trace()), bg_i_(s.shear_weight * (s.be * i.g))
        , hoop_(s.shear_weight * s.be[2][2] - s.isotropic)
      {}
      // It keeps references: not of temporaries.
      TangentRow(StressState &&, const TestGradient &) = delete;
      TangentRow(const StressState &, TestGradient &&) = delete;
      double operator()(const TestGradient &j) const
      {
        double v = s_.volumetric * tr_i_ * j.trace() - s_.isotropic * j.g[i_.a] * i_.g[j.a] + hoop_ * i_.h * j.h;
        if (i_.a == j.a)
          v += bg_i_ * j.g;
        return v;
      }

    private:
      const StressState &s_;
      const TestGradient &i_;
      double tr_i_;
      Vector3 bg_i_;
      double hoop_; // the hoop–hoop coefficient g_ϑ μ b_e,θθ − σ_iso
    };
  };

  // The Darcy term of the Δt-weighted mass balance at one point, ∇ₓN_i · Δt J k ∇ₓp (eqs. 6, 10),
  // and its linearisation.
  struct DarcyTerm
  {
    Vector3 grad_x_p; // ∇ₓp
    Vector3 flux;     // −Δt J w = Δt J k ∇ₓp
    double kJ;        // Δt J k
    double dkJ;       // Δt d(Jk)/d(tr l) = Δt J (k + Je dk/dJe)

    double residual(const Vector3 &grad_x_N) const { return grad_x_N * flux; }
    // Its dependence on F, in the direction of the trial G_j.
    double displacement_tangent(const Vector3 &gi, const TestGradient &j) const
    {
      return dkJ * j.trace() * (gi * grad_x_p) - kJ * (gi[j.a] * (j.g * grad_x_p) + (j.g * gi) * grad_x_p[j.a]);
    }
    // Its dependence on p, for the trial pressure shape function of spatial gradient lj.
    double pressure_tangent(const Vector3 &gi, const Vector3 &lj) const { return kJ * (gi * lj); }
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
      s.J = k.J;
      s.tau = s.shear_weight * k.be_minus_identity + (g * f - p * k.J) * I; // τ = g_ϑ τ_E(F_e) − pJ I (eqs. 7–9)
      return s;
    }

    // Hydraulic permeability k(Je) = (K0/μ_f) ((Je − n0)/(1 − n0))^κ (eq. 10, with Je, docs/model.md (M8)).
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

    // The Darcy term of a step of length dt [s] at the spatial pressure gradient ∇ₓp.
    DarcyTerm darcy(const Kinematics &kin, const Vector3 &grad_x_p, double dt) const
    {
      const double k = permeability(kin.Je), dk = permeability_derivative(kin.Je);
      return {grad_x_p, dt * kin.J * k * grad_x_p, dt * kin.J * k, dt * kin.J * (k + dk * kin.Je)};
    }

    // Seepage velocity w = −k ∇ₓp [µm/s] (eq. 10).
    Vector3 seepage_velocity(const Kinematics &kin, const Vector3 &grad_x_p) const
    {
      return -permeability(kin.Je) * grad_x_p;
    }

    // The mass balance's storage term g_ϑ (Je − Je,n) and its derivative g_ϑ Je tr G_j (eq. 6).
    double storage(const Kinematics &kin, double Je_old_minus_one) const
    {
      return growth_weight(kin.theta) * (kin.Je_minus_one - Je_old_minus_one);
    }
    double storage_tangent(const Kinematics &kin, const TestGradient &j) const
    {
      return growth_weight(kin.theta) * kin.Je * j.trace();
    }

    // The compaction point: states with Je ≤ n0S are unphysical.
    bool admissible(double Je) const { return Je > m_.initial_solid_fraction && std::isfinite(Je); }

  private:
    MaterialParameters m_;
    bool consistent_;
  };
} // namespace jointcal
