// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Ceres residual of one sample of a curve with the closed-form spherical-indentation model, with
// its analytic Jacobian: parameters log10 K0 [µm²], log10 μ [kPa], log10 λ [kPa], the curve's
// peak factor and, for a viscous solid, the Prony weights w_i and log10 τ_i [s] (one block each).
// The model's peak force, which every sample of a peak-normalised curve divides by, is computed
// once per evaluation point (ClosedFormPeaks) instead of once per sample.

#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/CurveResidual.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

namespace jointcal
{
  // The point of the parameter space a force is evaluated at: log10 K0, μ, λ, then w_1…w_N,
  // log10 τ_1…τ_N.
  using ClosedFormPoint = std::array<double, 3 + 2 * max_prony_terms>;

  // The closed-form force and its derivatives by log10 K0, log10 μ, log10 λ, then w_i and log10 τ_i
  // (RampHoldKernel::Derivatives' layout) at one time of a curve.
  class ClosedFormForce
  {
  public:
    ClosedFormForce(double t, const IndentationCurve &c, double fluid_viscosity, SolidModel solid,
                    unsigned int prony_terms, const UnitInterval &rule)
      : kernel_(t, {c.contact_time_s, c.ramp_rate_um_per_s, c.peak_depth_um, c.metadata.indenter_radius_um}, rule)
      , viscosity_(fluid_viscosity), solid_(solid), terms_(relaxes(solid) ? prony_terms : 0)
    {}

    RampHoldKernel::Derivatives operator()(const ClosedFormPoint &x) const
    {
      const double K0 = std::pow(10.0, x[0]), mu = std::pow(10.0, x[1]), lambda = std::pow(10.0, x[2]);
      const double D = (lambda + 2.0 * mu) * K0 / viscosity_; // consolidation coefficient [µm²/s]
      PronySeries prony;
      for (unsigned int i = 0; i < terms_; ++i)
        prony.weight.push_back(x[3 + i]), prony.tau_s.push_back(std::pow(10.0, x[3 + terms_ + i]));
      RampHoldKernel::Derivatives f = kernel_.force_and_derivatives(mu, lambda, D, solid_, prony);
      for (unsigned int k = 1; k < 4; ++k)
        f[k] *= std::log(10.0); // d/dlog10 = ln 10 d/dln
      for (unsigned int i = 0; i < terms_; ++i)
        f[4 + max_prony_terms + i] *= std::log(10.0);
      return f;
    }
    unsigned int prony_terms() const { return terms_; }
    // The derivative by the j-th parameter block (log10 K0, μ, λ, w_1…w_N, log10 τ_1…τ_N).
    double derivative(const RampHoldKernel::Derivatives &f, unsigned int j) const
    {
      return j < 3 ? f[j + 1] : j < 3 + terms_ ? f[4 + (j - 3)] : f[4 + max_prony_terms + (j - 3 - terms_)];
    }

  private:
    RampHoldKernel kernel_;
    double viscosity_;
    SolidModel solid_;
    unsigned int terms_;
  };

  // The model's peak force of each curve at the parameters Ceres is about to evaluate.
  class ClosedFormPeaks : public ceres::EvaluationCallback
  {
  public:
    struct Peak
    {
      ClosedFormForce force;
      ClosedFormPoint at;                    // the point of `value` (NaN: none yet)
      RampHoldKernel::Derivatives value{};   // force and its derivatives
    };

    // theta: log10 K0, μ, λ; prony: w_1…w_N, log10 τ_1…τ_N.
    ClosedFormPeaks(const double *theta, const std::vector<double> &prony) : theta_(theta), prony_(prony) {}
    const Peak &add(const IndentationCurve &c, double fluid_viscosity, SolidModel solid, const UnitInterval &rule)
    {
      ClosedFormPoint none;
      none.fill(NAN);
      peaks_.push_back(std::make_unique<Peak>(
        Peak{ClosedFormForce(c.peak_time_s, c, fluid_viscosity, solid, unsigned(prony_.size() / 2), rule), none}));
      return *peaks_.back();
    }
    ClosedFormPoint point() const
    {
      ClosedFormPoint x{};
      std::copy(theta_, theta_ + 3, x.begin());
      std::copy(prony_.begin(), prony_.end(), x.begin() + 3);
      return x;
    }

    void PrepareForEvaluation(bool, bool new_point) override
    {
      if (new_point)
        for (auto &p : peaks_)
          p->at = point(), p->value = p->force(p->at);
    }

  private:
    const double *theta_;
    const std::vector<double> &prony_;
    std::vector<std::unique_ptr<Peak>> peaks_;
  };

  // Parameter blocks: log10 K0, log10 μ, log10 λ, the peak factor, then the Prony blocks.
  class ClosedFormResidual : public ceres::CostFunction
  {
  public:
    ClosedFormResidual(const IndentationCurve &c, std::size_t sample, double fluid_viscosity, bool absolute,
                       SolidModel solid, const UnitInterval &rule, const ClosedFormPeaks::Peak &peak)
      : force_(c.time_s[sample], c, fluid_viscosity, solid, peak.force.prony_terms(), rule)
      , data_(c.force_nN[sample] / c.peak_force_nN), peak_force_(c.peak_force_nN), absolute_(absolute), peak_(peak)
    {
      set_num_residuals(1);
      mutable_parameter_block_sizes()->assign(4 + 2 * force_.prony_terms(), 1);
    }

    bool Evaluate(double const *const *x, double *residual, double **jacobians) const override
    {
      const unsigned int n = force_.prony_terms(), blocks = 3 + 2 * n;
      ClosedFormPoint point{};
      for (unsigned int j = 0; j < blocks; ++j)
        point[j] = x[j < 3 ? j : j + 1][0];
      const double s = x[3][0];
      const RampHoldKernel::Derivatives f = force_(point);
      // The shared peak, unless it was computed at other parameters (an evaluation without the callback).
      const bool shared = peak_.at == point;
      RampHoldKernel::Derivatives p{};
      p[0] = 1;
      if (!absolute_)
        p = shared ? peak_.value : peak_.force(point);
      residual[0] = sample_residual(f[0], p[0], s, data_, peak_force_, absolute_);
      if (!jacobians)
        return true;
      for (unsigned int j = 0; j < blocks; ++j) // d(s F/F_p)/dθ = s (F' F_p − F F_p')/F_p²; absolute: F'/F_measured
        if (double *J = jacobians[j < 3 ? j : j + 1])
          J[0] = absolute_ ? force_.derivative(f, j) / peak_force_
                           : s * (force_.derivative(f, j) * p[0] - f[0] * force_.derivative(p, j)) / (p[0] * p[0]);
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
