// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Ceres residual of one sample of a curve with the closed-form spherical-indentation model, with
// its analytic Jacobian: parameters log10 K0 [µm²], log10 μ [kPa], log10 λ [kPa] and the curve's
// peak factor. The model's peak force, which every sample of a peak-normalised curve divides by,
// is computed once per evaluation point (ClosedFormPeaks) instead of once per sample.

#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/CurveResidual.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

namespace jointcal
{
  // The closed-form force and its derivatives by log10 K0, log10 μ, log10 λ at one time of a curve.
  class ClosedFormForce
  {
  public:
    ClosedFormForce(double t, const IndentationCurve &c, double fluid_viscosity, const UnitInterval &rule)
      : kernel_(t, {c.contact_time_s, c.ramp_rate_um_per_s, c.peak_depth_um, c.metadata.indenter_radius_um}, rule)
      , viscosity_(fluid_viscosity)
    {}

    std::array<double, 4> operator()(const double log10_K0, const double log10_mu, const double log10_lambda) const
    {
      const double K0 = std::pow(10.0, log10_K0), mu = std::pow(10.0, log10_mu), lambda = std::pow(10.0, log10_lambda);
      const double D = (lambda + 2.0 * mu) * K0 / viscosity_; // consolidation coefficient [µm²/s]
      std::array<double, 4> f = kernel_.force_and_log_derivatives(mu, lambda, D);
      for (unsigned int k = 1; k < 4; ++k)
        f[k] *= std::log(10.0); // d/dlog10 = ln 10 d/dln
      return f;
    }

  private:
    RampHoldKernel kernel_;
    double viscosity_;
  };

  // The model's peak force of each curve at the parameters Ceres is about to evaluate.
  class ClosedFormPeaks : public ceres::EvaluationCallback
  {
  public:
    struct Peak
    {
      ClosedFormForce force;
      std::array<double, 3> at{{NAN, NAN, NAN}}; // log10 K0, μ, λ of `value`
      std::array<double, 4> value{};             // force and its derivatives
    };

    explicit ClosedFormPeaks(const double *theta) : theta_(theta) {}
    const Peak &add(const IndentationCurve &c, double fluid_viscosity, const UnitInterval &rule)
    {
      peaks_.push_back(std::make_unique<Peak>(Peak{ClosedFormForce(c.peak_time_s, c, fluid_viscosity, rule)}));
      return *peaks_.back();
    }

    void PrepareForEvaluation(bool, bool new_point) override
    {
      if (new_point)
        for (auto &p : peaks_)
          p->at = {{theta_[0], theta_[1], theta_[2]}}, p->value = p->force(theta_[0], theta_[1], theta_[2]);
    }

  private:
    const double *theta_;
    std::vector<std::unique_ptr<Peak>> peaks_;
  };

  class ClosedFormResidual : public ceres::SizedCostFunction<1, 1, 1, 1, 1>
  {
  public:
    ClosedFormResidual(const IndentationCurve &c, std::size_t sample, double fluid_viscosity, bool absolute,
                       const UnitInterval &rule, const ClosedFormPeaks::Peak &peak)
      : force_(c.time_s[sample], c, fluid_viscosity, rule), data_(c.force_nN[sample] / c.peak_force_nN)
      , peak_force_(c.peak_force_nN), absolute_(absolute), peak_(peak)
    {}

    bool Evaluate(double const *const *x, double *residual, double **jacobians) const override
    {
      const double s = x[3][0];
      const std::array<double, 4> f = force_(x[0][0], x[1][0], x[2][0]);
      // The shared peak, unless it was computed at other parameters (an evaluation without the callback).
      const bool shared = peak_.at == std::array<double, 3>{{x[0][0], x[1][0], x[2][0]}};
      const std::array<double, 4> p = absolute_ ? std::array<double, 4>{{1, 0, 0, 0}}
                                      : shared  ? peak_.value
                                                : peak_.force(x[0][0], x[1][0], x[2][0]);
      residual[0] = sample_residual(f[0], p[0], s, data_, peak_force_, absolute_);
      if (!jacobians)
        return true;
      for (unsigned int k = 0; k < 3; ++k) // d(s F/F_p)/dθ = s (F' F_p − F F_p')/F_p²; absolute: F'/F_measured
        if (jacobians[k])
          jacobians[k][0] = absolute_ ? f[k + 1] / peak_force_ : s * (f[k + 1] * p[0] - f[0] * p[k + 1]) / (p[0] * p[0]);
      if (jacobians[3])
        jacobians[3][0] = absolute_ ? 0.0 : f[0] / p[0];
      return true;
    }

  private:
    ClosedFormForce force_;
    double data_, peak_force_;
    bool absolute_;
    const ClosedFormPeaks::Peak &peak_;
  };
} // namespace jointcal
