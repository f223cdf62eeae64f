#pragma once
// Closed-form linear poroelastic force of a rigid sphere indenting a half-space (MODEL.md scene 2,
// Hu, Zhao, Vlassak & Suo 2010) under a displacement ramp and hold. Templated on the number type
// so that Ceres can differentiate it automatically.
//
// Step response at depth h: F(t) = F(0) [r∞ + (1 − r∞) g(D t / a²)], F(0) = (16/3) μ h a,
// a = √(R h), r∞ = F(∞)/F(0) = 1/(2(1 − ν)), D = (λ + 2μ) K0/μ_f,
// g(τ) = 0.491 e^(−0.908 √τ) + 0.509 e^(−1.679 τ).
// Ramp: the depth increments d(h^{3/2}) superpose as steps that relax on the time scale of the
// current contact radius a = √(R h(t)) (so that a fast ramp gives the step response):
// F(t) = (16/3) μ √R ∫ [r∞ + (1 − r∞) g(D (t − s)/a²)] d(h(s)^{3/2}).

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

  // Force [nN] at time t [s] for shear modulus mu [kPa], Poisson ratio nu and consolidation
  // coefficient D [µm²/s]. The integral runs in y with s − t_c ∝ (1 − cos πy)/2, which removes
  // the square-root behaviour at both ends (h^{3/2} at contact, √τ at s → t).
  template <typename T>
  T spherical_ramp_hold_force(double t, const RampHoldHistory &h, const T &mu, const T &nu, const T &D,
                              const UnitInterval &rule)
  {
    if (t <= h.contact_time_s)
      return T(0.0);
    const double t_end = std::min(t, h.ramp_end_s()), span = t_end - h.contact_time_s;
    const double V = h.ramp_rate_um_per_s, R = h.indenter_radius_um;
    const T r_inf = 1.0 / (2.0 * (1.0 - nu));
    const double a2 = R * V * span; // a² at the current depth
    T integral(0.0);
    for (std::size_t k = 0; k < rule.x.size(); ++k)
      {
        const double y = rule.x[k], x = 0.5 * (1 - std::cos(M_PI * y));
        const double elapsed = span * x;                       // s − t_c
        const double ds_dy = span * 0.5 * M_PI * std::sin(M_PI * y);
        const double dh32_ds = 1.5 * std::pow(V, 1.5) * std::sqrt(elapsed);
        const T tau = D * ((t - h.contact_time_s - elapsed) / a2);
        integral += rule.w[k] * ds_dy * dh32_ds * (r_inf + (1.0 - r_inf) * poroelastic_relaxation(tau));
      }
    return (16.0 / 3.0) * mu * std::sqrt(R) * integral;
  }
} // namespace jointcal
