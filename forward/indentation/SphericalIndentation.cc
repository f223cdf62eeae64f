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
    since_contact_ = t - h.contact_time_s, span_ = span, RV_ = h.indenter_radius_um * V;
    for (std::size_t k = 0; k < rule.x.size(); ++k)
      {
        const double y = rule.x[k], x = 0.5 * (1 - std::cos(M_PI * y));
        const double elapsed = span * x; // s − t_c
        const double ds_dy = span * 0.5 * M_PI * std::sin(M_PI * y);
        const double dh32_ds = 1.5 * std::pow(V, 1.5) * std::sqrt(elapsed);
        weight_.push_back(rule.w[k] * ds_dy * dh32_ds);
        lag_.push_back((t - h.contact_time_s - elapsed) / a2);
        elapsed_.push_back(t - h.contact_time_s - elapsed);
        fraction_.push_back(x);
      }
  }

  RampHoldKernel::Derivatives RampHoldKernel::force_and_derivatives(const double mu, const double lambda, const double D,
                                                                    const SolidModel solid, const PronySeries &prony,
                                                                    const double delay_s,
                                                                    const bool delay_derivative_wanted) const
  {
    const bool delayed = delay_s != 0;
    const double u = span_ - delay_s;
    if (delayed && !(u > 0))
      return Derivatives{}; // the contact comes after t
    const double grow = delayed ? std::pow(u / span_, 1.5) : 1.0; // w_k ∝ u^{3/2}
    const double nu = lambda / (2.0 * (lambda + mu)), r_inf = 1.0 / (2.0 * (1.0 - nu)), H = lambda + 2 * mu;
    const bool draining = drains(solid);
    const unsigned int n = relaxes(solid) ? prony.terms() : 0;
    // Σ w P V, Σ w (1 − g) V (∂/∂r∞), Σ w τ g'(τ) V (∂/∂ln D), Σ w P e_i and Σ w P w_i e_i (t − s)/τ_i
    double integral = 0, drained = 0, relaxing = 0, by_weight[max_prony_terms] = {}, by_time[max_prony_terms] = {};
    double by_delay = 0; // Σ ∂(w P V)/∂δ
    for (std::size_t k = 0; k < weight_.size(); ++k)
      {
        const double w = delayed ? weight_[k] * grow : weight_[k];
        const double elapsed = delayed ? since_contact_ - delay_s - u * fraction_[k] : elapsed_[k]; // t − s_k
        const double lag = delayed ? elapsed / (RV_ * u) : lag_[k];
        double P = r_inf, dP_dr = 1, tau_dg = 0;
        if (draining)
          {
            const double tau = D * lag, root = std::sqrt(tau);
            // e^(−1.679 τ) below 3e-20 of P is dropped: it would only round, and an exp that
            // underflows takes glibc's slow path.
            const double fast = 0.491 * std::exp(-0.908 * root);
            const double slow = 1.679 * tau < 45 ? 0.509 * std::exp(-1.679 * tau) : 0.0;
            P = r_inf + (1.0 - r_inf) * (fast + slow);
            dP_dr = 1.0 - (fast + slow);
            tau_dg = -0.5 * 0.908 * root * fast - 1.679 * tau * slow; // τ g'(τ)
          }
        double V = 1, dV_delapsed = 0;
        for (unsigned int i = 0; i < n; ++i)
          {
            const double e = std::exp(-elapsed / prony.tau_s[i]);
            V += prony.weight[i] * e;
            dV_delapsed -= prony.weight[i] * e / prony.tau_s[i];
            by_weight[i] += w * P * e;
            by_time[i] += w * P * prony.weight[i] * e * elapsed / prony.tau_s[i];
          }
        integral += w * P * V;
        drained += w * dP_dr * V;
        relaxing += w * (1.0 - r_inf) * tau_dg * V;
        if (!delay_derivative_wanted)
          continue;
        // ∂/∂δ: w by −(3/2) w/u, t − s_k by x_k − 1, c_k by (x_k − 1 + (t − s_k)/u)/(R V u);
        // ∂P/∂c = (1 − r∞) D g'(τ) = (1 − r∞) τ g'(τ)/c.
        const double d_elapsed = fraction_[k] - 1, d_lag = (d_elapsed + elapsed / u) / (RV_ * u);
        by_delay += -1.5 * w / u * P * V + w * (1.0 - r_inf) * tau_dg * d_lag / lag * V + w * P * dV_delapsed * d_elapsed;
      }
    const double C = (16.0 / 3.0) * mu * sqrt_R_, F = C * integral;
    const double dF_dlnD = C * relaxing, dF_dr_inf = C * drained;
    const double dr_inf = lambda * mu / (H * H); // r∞ = (λ + μ)/(λ + 2μ): λ ∂r∞/∂λ = −μ ∂r∞/∂μ
    Derivatives f{};
    f[0] = F;
    f[1] = dF_dlnD;
    f[2] = F - dF_dr_inf * dr_inf + dF_dlnD * 2 * mu / H;
    f[3] = dF_dr_inf * dr_inf + dF_dlnD * lambda / H;
    for (unsigned int i = 0; i < n; ++i)
      f[4 + i] = C * by_weight[i], f[4 + max_prony_terms + i] = C * by_time[i];
    f[delay_derivative] = C * by_delay;
    return f;
  }
} // namespace jointcal
