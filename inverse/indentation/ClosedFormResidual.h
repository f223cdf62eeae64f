#pragma once
// Ceres residual of one sample of a curve with the closed-form spherical-indentation model:
// parameters log10 K0 [µm²], log10 μ [kPa], log10 λ [kPa] and the curve's peak factor.

#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/CurveResidual.h"

namespace jointcal
{
  class ClosedFormResidual
  {
  public:
    ClosedFormResidual(const IndentationCurve &c, std::size_t sample, double fluid_viscosity, bool absolute,
                       const UnitInterval &rule)
      : time_(c.time_s[sample]), peak_time_(c.peak_time_s), data_(c.force_nN[sample] / c.peak_force_nN)
      , peak_(c.peak_force_nN), viscosity_(fluid_viscosity), absolute_(absolute), rule_(rule)
      , history_{c.contact_time_s, c.ramp_rate_um_per_s, c.peak_depth_um, c.metadata.indenter_radius_um}
    {}

    template <typename T>
    bool operator()(const T *log10_K0, const T *log10_mu, const T *log10_lambda, const T *scale, T *residual) const
    {
      using std::pow;
      const T K0 = pow(10.0, log10_K0[0]), mu = pow(10.0, log10_mu[0]), lambda = pow(10.0, log10_lambda[0]);
      const T nu = lambda / (2.0 * (lambda + mu));
      const T D = (lambda + 2.0 * mu) * K0 / viscosity_; // consolidation coefficient [µm²/s]
      const T model = spherical_ramp_hold_force(time_, history_, mu, nu, D, rule_);
      const T model_peak = absolute_ ? T(1.0) : spherical_ramp_hold_force(peak_time_, history_, mu, nu, D, rule_);
      residual[0] = sample_residual(model, model_peak, scale[0], data_, peak_, absolute_);
      return true;
    }

  private:
    double time_, peak_time_, data_, peak_, viscosity_;
    bool absolute_;
    const UnitInterval &rule_;
    RampHoldHistory history_;
  };
} // namespace jointcal
