// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Ceres residual of one sample of a curve with the closed-form spherical-indentation model, with
// its analytic Jacobian: parameters log10 K0 [µm²], log10 μ [kPa], log10 λ [kPa], the curve's
// peak factor, for a viscous solid the Prony weights w_i and log10 τ_i [s] (one block each), and,
// when asked, the curve's contact shift [µm] and the
// baseline's offset [fraction of the measured peak] that the contact's fit needs beside it.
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
  // The point of the parameter space a force is evaluated at: log10 K0, μ, λ, then w_1…w_max,
  // log10 τ_1…τ_max, then the curve's contact shift [µm] (the contact that much deeper in recorded
  // depth than the prepared one: it comes shift/V later and leaves a hold that much shallower).
  constexpr unsigned int contact_slot = 3 + 2 * max_prony_terms;
  using ClosedFormPoint = std::array<double, contact_slot + 1>;
  // The force [nN], then its derivatives by each coordinate of the point, in the point's order.
  using ClosedFormValue = std::array<double, contact_slot + 2>;

  // The closed-form force and its derivatives at one time of a curve.
  class ClosedFormForce
  {
  public:
    ClosedFormForce(double t, const IndentationCurve &c, double fluid_viscosity, SolidModel solid,
                    unsigned int prony_terms, bool contact_free, const UnitInterval &rule)
      : kernel_(t, {c.contact_time_s, c.ramp_rate_um_per_s, c.peak_depth_um, c.metadata.indenter_radius_um}, rule)
      , ramp_rate_(c.ramp_rate_um_per_s), viscosity_(fluid_viscosity), solid_(solid)
      , terms_(relaxes(solid) ? prony_terms : 0), contact_free_(contact_free)
    {}

    ClosedFormValue operator()(const ClosedFormPoint &x) const
    {
      const double ln10 = std::log(10.0);
      const double K0 = std::pow(10.0, x[0]), mu = std::pow(10.0, x[1]), lambda = std::pow(10.0, x[2]);
      const double D = (lambda + 2.0 * mu) * K0 / viscosity_; // consolidation coefficient [µm²/s]
      PronySeries prony;
      for (unsigned int i = 0; i < terms_; ++i)
        prony.weight.push_back(x[3 + i]), prony.tau_s.push_back(std::pow(10.0, x[3 + max_prony_terms + i]));
      // A contact shift Δ [µm] delays the contact by Δ/V (RampHoldKernel::force_and_derivatives).
      const RampHoldKernel::Derivatives f =
        kernel_.force_and_derivatives(mu, lambda, D, solid_, prony, x[contact_slot] / ramp_rate_, contact_free_);
      ClosedFormValue v{};
      v[0] = f[0];
      for (unsigned int k = 1; k < 4; ++k)
        v[k] = f[k] * ln10; // d/dlog10 = ln 10 d/dln
      for (unsigned int i = 0; i < terms_; ++i)
        v[1 + 3 + i] = f[4 + i], v[1 + 3 + max_prony_terms + i] = f[4 + max_prony_terms + i] * ln10;
      if (contact_free_)
        v[1 + contact_slot] = f[RampHoldKernel::delay_derivative] / ramp_rate_;
      return v;
    }

    // The parameter blocks of a sample: log10 K0, μ, λ, w_1…w_N, log10 τ_1…τ_N, the contact shift.
    unsigned int blocks() const { return 3 + 2 * terms_ + (contact_free_ ? 1 : 0); }
    unsigned int prony_terms() const { return terms_; }
    bool contact_free() const { return contact_free_; }
    // The point coordinate of block j.
    unsigned int slot(const unsigned int j) const
    {
      return j < 3 + terms_ ? j : j < 3 + 2 * terms_ ? j - terms_ + max_prony_terms : contact_slot;
    }

  private:
    RampHoldKernel kernel_;
    double ramp_rate_; // V [µm/s]
    double viscosity_;
    SolidModel solid_;
    unsigned int terms_;
    bool contact_free_;
  };

  // The model's peak force of each curve at the parameters Ceres is about to evaluate.
  class ClosedFormPeaks : public ceres::EvaluationCallback
  {
  public:
    struct Peak
    {
      ClosedFormForce force;
      std::size_t curve;
      ClosedFormPoint at;     // the point of `value` (NaN: none yet)
      ClosedFormValue value{}; // force and its derivatives
    };

    // theta: log10 K0, μ, λ; prony: w_1…w_N, log10 τ_1…τ_N; contact_shifts: one per curve [µm]
    // (empty: the contact points are not fitted).
    ClosedFormPeaks(const double *theta, const std::vector<double> &prony, const std::vector<double> &contact_shifts)
      : theta_(theta), prony_(prony), shifts_(contact_shifts)
    {}
    const Peak &add(const IndentationCurve &c, double fluid_viscosity, SolidModel solid, const UnitInterval &rule)
    {
      ClosedFormPoint none;
      none.fill(NAN);
      const unsigned int terms = unsigned(prony_.size() / 2);
      peaks_.push_back(std::make_unique<Peak>(
        Peak{ClosedFormForce(c.peak_time_s, c, fluid_viscosity, solid, terms, !shifts_.empty(), rule), peaks_.size(), none}));
      return *peaks_.back();
    }
    // The present point of a curve's samples.
    ClosedFormPoint point(const std::size_t curve) const
    {
      ClosedFormPoint x{};
      std::copy(theta_, theta_ + 3, x.begin());
      const std::size_t terms = prony_.size() / 2;
      for (std::size_t i = 0; i < terms; ++i)
        x[3 + i] = prony_[i], x[3 + max_prony_terms + i] = prony_[terms + i];
      x[contact_slot] = shifts_.empty() ? 0.0 : shifts_[curve];
      return x;
    }

    void PrepareForEvaluation(bool, bool new_point) override
    {
      if (new_point)
        for (auto &p : peaks_)
          p->at = point(p->curve), p->value = p->force(p->at);
    }

  private:
    const double *theta_;
    const std::vector<double> &prony_, &shifts_;
    std::vector<std::unique_ptr<Peak>> peaks_;
  };

  // Parameter blocks: log10 K0, log10 μ, log10 λ, the peak factor, then the Prony blocks and, when
  // the contact is fitted, the curve's contact shift and baseline offset.
  class ClosedFormResidual : public ceres::CostFunction
  {
  public:
    ClosedFormResidual(const IndentationCurve &c, std::size_t sample, double fluid_viscosity, bool absolute,
                       SolidModel solid, const UnitInterval &rule, const ClosedFormPeaks::Peak &peak)
      : force_(c.time_s[sample], c, fluid_viscosity, solid, peak.force.prony_terms(), peak.force.contact_free(), rule)
      , data_(c.force_nN[sample] / c.peak_force_nN), peak_force_(c.peak_force_nN), absolute_(absolute), peak_(peak)
    {
      set_num_residuals(1);
      mutable_parameter_block_sizes()->assign(1 + force_.blocks() + (force_.contact_free() ? 1 : 0), 1);
    }

    bool Evaluate(double const *const *x, double *residual, double **jacobians) const override
    {
      const unsigned int blocks = force_.blocks();
      auto block = [](unsigned int j) { return j < 3 ? j : j + 1; }; // the peak factor is block 3
      ClosedFormPoint point{};
      for (unsigned int j = 0; j < blocks; ++j)
        point[force_.slot(j)] = x[block(j)][0];
      const double s = x[3][0];
      const ClosedFormValue f = force_(point);
      // The shared peak, unless it was computed at other parameters (an evaluation without the callback).
      ClosedFormValue p{};
      p[0] = 1;
      if (!absolute_)
        p = peak_.at == point ? peak_.value : peak_.force(point);
      const unsigned int offset_block = 1 + blocks; // with a fitted contact: the baseline's offset
      residual[0] = sample_residual(f[0], p[0], s, data_, peak_force_, absolute_) +
                    (force_.contact_free() ? x[offset_block][0] : 0.0);
      if (!jacobians)
        return true;
      if (force_.contact_free() && jacobians[offset_block])
        jacobians[offset_block][0] = 1;
      for (unsigned int j = 0; j < blocks; ++j) // d(s F/F_p)/dθ = s (F' F_p − F F_p')/F_p²; absolute: F'/F_measured
        if (double *J = jacobians[block(j)])
          {
            const unsigned int k = 1 + force_.slot(j);
            J[0] = absolute_ ? f[k] / peak_force_ : s * (f[k] * p[0] - f[0] * p[k]) / (p[0] * p[0]);
          }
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
