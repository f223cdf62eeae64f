// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/indentation/SphericalIndentation.h"

#include <deal.II/base/quadrature_lib.h>

#include <algorithm>

namespace jointcal
{
  UnitInterval::UnitInterval(const unsigned int n)
  {
    const dealii::QGauss<1> q(n);
    for (unsigned int i = 0; i < q.size(); ++i)
      {
        x.push_back(q.point(i)[0]);
        w.push_back(q.weight(i));
      }
  }

  RampHoldKernel::RampHoldKernel(const double t, const RampHoldHistory &h, const UnitInterval &rule)
    : sqrt_R_(std::sqrt(h.indenter_radius_um))
  {
    if (t <= h.contact_time_s)
      return;
    const double t_end = std::min(t, h.ramp_end_s()), span = t_end - h.contact_time_s;
    const double V = h.ramp_rate_um_per_s, a2 = h.indenter_radius_um * V * span; // a² at the current depth
    for (std::size_t k = 0; k < rule.x.size(); ++k)
      {
        const double y = rule.x[k], x = 0.5 * (1 - std::cos(M_PI * y));
        const double elapsed = span * x; // s − t_c
        const double ds_dy = span * 0.5 * M_PI * std::sin(M_PI * y);
        const double dh32_ds = 1.5 * std::pow(V, 1.5) * std::sqrt(elapsed);
        weight_.push_back(rule.w[k] * ds_dy * dh32_ds);
        lag_.push_back((t - h.contact_time_s - elapsed) / a2);
      }
  }

  std::array<double, 4> RampHoldKernel::force_and_log_derivatives(const double mu, const double lambda,
                                                                 const double D) const
  {
    const double nu = lambda / (2.0 * (lambda + mu)), r_inf = 1.0 / (2.0 * (1.0 - nu)), H = lambda + 2 * mu;
    double integral = 0, drained = 0, relaxing = 0; // Σ w [r∞ + (1 − r∞) g], Σ w (1 − g), Σ w τ g'(τ)
    for (std::size_t k = 0; k < weight_.size(); ++k)
      {
        const double tau = D * lag_[k], root = std::sqrt(tau);
        const double fast = 0.491 * std::exp(-0.908 * root), slow = 0.509 * std::exp(-1.679 * tau);
        const double g = fast + slow;
        integral += weight_[k] * (r_inf + (1.0 - r_inf) * g);
        drained += weight_[k] * (1.0 - g);
        relaxing += weight_[k] * (-0.5 * 0.908 * root * fast - 1.679 * tau * slow); // τ g'(τ)
      }
    const double C = (16.0 / 3.0) * mu * sqrt_R_, F = C * integral;
    const double dF_dlnD = C * (1.0 - r_inf) * relaxing;
    const double dF_dr_inf = C * drained, dr_inf = lambda * mu / (H * H); // r∞ = (λ + μ)/(λ + 2μ): λ ∂r∞/∂λ = −μ ∂r∞/∂μ
    return {{F, dF_dlnD, F - dF_dr_inf * dr_inf + dF_dlnD * 2 * mu / H, dF_dr_inf * dr_inf + dF_dlnD * lambda / H}};
  }
} // namespace jointcal
