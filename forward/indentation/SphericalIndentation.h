// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Closed-form linear poroelastic force of a rigid sphere indenting a half-space (docs/model.md (M33)–(M35),
// Hu, Zhao, Vlassak & Suo 2010) under a displacement ramp and hold. Templated on the number type
// so that Ceres can differentiate it automatically.
//
// Step response at depth h: F(t) = F(0) [r∞ + (1 − r∞) g(D t / a²)], F(0) = (16/3) μ h a,
// a = √(R h), r∞ = F(∞)/F(0) = 1/(2(1 − ν)), D = (λ + 2μ) K0/μ_f,
// g(τ) = 0.491 e^(−0.908 √τ) + 0.509 e^(−1.679 τ).
// Ramp: the depth increments d(h^{3/2}) superpose as steps that relax on the time scale of the
// current contact radius a = √(R h(t)) (so that a fast ramp gives the step response):
// F(t) = (16/3) μ √R ∫ [r∞ + (1 − r∞) g(D (t − s)/a²)] d(h(s)^{3/2}).
// A viscous solid multiplies each step's response by its relaxation G(t − s)/μ (M49), (M50).

#include "forward/indentation/SolidRelaxation.h"

#include <array>
#include <cmath>
#include <vector>

namespace jointcal
{
  // The depth history of a measurement: h = V (t − t_c) up to the hold depth, then held.
  struct RampHoldHistory
  {
    double contact_time_s, ramp_rate_um_per_s, hold_depth_um, indenter_radius_um;
    double ramp_end_s() const { return contact_time_s + hold_depth_um / ramp_rate_um_per_s; }
  };

  // Gauss–Legendre rule on [0, 1] (nodes, weights).
  struct UnitInterval
  {
    std::vector<double> x, w;
    explicit UnitInterval(unsigned int n);
  };

  template <typename T>
  T poroelastic_relaxation(const T &tau) // g(τ)
  {
    using std::exp;
    using std::sqrt;
    return 0.491 * exp(-0.908 * sqrt(tau)) + 0.509 * exp(-1.679 * tau);
  }

  // The force at one time t [s] as a sum over the quadrature nodes of the ramp integral, with what
  // does not depend on the material precomputed: F(t) = (16/3) μ √R Σ_k w_k [r∞ + (1 − r∞) g(D c_k)],
  // w_k the node's weight times d(h^{3/2})/ds, c_k = (t − s_k)/a² its lag [s/µm²]. The integral runs
  // in y with s − t_c ∝ (1 − cos πy)/2, which removes the square-root behaviour at both ends
  // (h^{3/2} at contact, √τ at s → t).
  class RampHoldKernel
  {
  public:
    RampHoldKernel(double t, const RampHoldHistory &h, const UnitInterval &rule);

    // Force [nN] for shear modulus mu [kPa], Poisson ratio nu and consolidation coefficient D [µm²/s].
    template <typename T>
    T force(const T &mu, const T &nu, const T &D) const
    {
      const T r_inf = 1.0 / (2.0 * (1.0 - nu));
      T integral(0.0);
      for (std::size_t k = 0; k < weight_.size(); ++k)
        integral += weight_[k] * (r_inf + (1.0 - r_inf) * poroelastic_relaxation(D * lag_[k]));
      return (16.0 / 3.0) * mu * sqrt_R_ * integral;
    }

    // The force [nN] of a solid (SolidRelaxation.h) for μ, λ [kPa] and D = (λ + 2μ) K0/μ_f [µm²/s],
    // and its analytic derivatives by ln K0, ln μ, ln λ, then by each Prony weight w_i and ln τ_i,
    // then by the delay δ [s]: F(t) = (16/3) μ √R Σ_k w_k P_k V_k with P_k = r∞ + (1 − r∞) g(D c_k)
    // for a draining solid (r∞ alone for one that does not) and V_k = G(t − s_k)/μ (M48)–(M50).
    // delay_s: the contact δ later and the hold V δ shallower, the ramp's end unchanged (a contact
    // point V δ deeper): the span u = min(t, t_e) − t_c shrinks by δ, w_k ∝ u^{3/2}, t − s_k =
    // t − t_c − δ − u x_k, c_k = (t − s_k)/(R V u). A contact delayed past t is not modelled before
    // the kernel's own contact (the force stays zero there). The derivative by δ is 0 unless
    // delay_derivative_wanted (it costs two divisions per node).
    using Derivatives = std::array<double, 5 + 2 * max_prony_terms>;
    static constexpr unsigned int delay_derivative = 4 + 2 * max_prony_terms;
    Derivatives force_and_derivatives(double mu, double lambda, double D, SolidModel solid = SolidModel::poroelastic,
                                      const PronySeries &prony = {}, double delay_s = 0,
                                      bool delay_derivative_wanted = true) const;

  private:
    double sqrt_R_ = 0;                // √R [µm^{1/2}]
    std::vector<double> weight_, lag_; // w_k [µm^{3/2}], c_k [s/µm²]; none before contact
    std::vector<double> elapsed_;      // t − s_k [s]
    std::vector<double> fraction_;     // x_k = (s_k − t_c)/u
    double since_contact_ = 0, span_ = 0, RV_ = 0; // t − t_c [s], u [s], R V [µm²/s]
  };

  // Force [nN] at time t [s] for shear modulus mu [kPa], Poisson ratio nu and consolidation
  // coefficient D [µm²/s].
  template <typename T>
  T spherical_ramp_hold_force(double t, const RampHoldHistory &h, const T &mu, const T &nu, const T &D,
                              const UnitInterval &rule)
  {
    return RampHoldKernel(t, h, rule).force(mu, nu, D);
  }
} // namespace jointcal
