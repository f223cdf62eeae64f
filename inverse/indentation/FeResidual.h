// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Ceres residual of one sample of a curve with the axisymmetric finite-element model. The FE
// solve of a curve at a parameter vector is cached, so that no vector is solved twice (all the
// samples of a curve, and repeated evaluations, share it). Derivatives are forward differences
// with an absolute step in log10 units: the FE force is smooth in the parameters only down to its
// discretisation noise (adaptive time steps, Newton tolerance), which a relative step of 1e-6
// would amplify into wrong slopes.

#include "forward/indentation/IndentationModel.h"
#include "inverse/JournaledCache.h"
#include "inverse/indentation/CurveResidual.h"

#include <ceres/ceres.h>

#include <array>
#include <map>
#include <mutex>

namespace jointcal
{
  struct FeEvaluation
  {
    std::array<double, 3> log10_parameters; // K0, μ, λ
    double seconds;
    unsigned int newton_iterations, cutbacks;
    bool resumed;                           // read back from the journal of an interrupted run
  };

  // What an FE solve of these curves depends on besides (K0, μ, λ): the journal's identity.
  nlohmann::json fe_journal_inputs(const std::vector<IndentationCurve> &curves, const MaterialParameters &base,
                                   const IndentationFeOptions &options);

  class FeCurveCache
  {
  public:
    // The key fields of a solve's record: the curve's number and (log10 K0, log10 μ, log10 λ).
    static std::vector<std::string> record_key() { return {"curve", "log10_K0_mu_lambda"}; }
    // records: the solves of every curve of a fit, keyed by record_key(); the solves of curve
    // number `index` are taken from it, or solved and stored in it.
    FeCurveCache(const IndentationCurve &curve, const MaterialParameters &base, const IndentationFeOptions &options,
                 bool progress, JournaledCache &records, std::size_t index = 0);
    // The FE curve at (log10 K0, log10 μ, log10 λ), solved once.
    const IndentationForceCurve &at(const std::array<double, 3> &log10_parameters);
    const std::vector<FeEvaluation> &evaluations() const { return evaluations_; }

  private:
    const IndentationCurve &curve_;
    MaterialParameters base_;
    IndentationFeOptions options_;
    RampHoldHistory history_;
    double hold_s_;
    bool progress_;
    JournaledCache &records_;
    std::size_t index_;
    std::map<std::array<double, 3>, IndentationForceCurve> solved_;
    std::vector<FeEvaluation> evaluations_;
    std::mutex mutex_;
  };

  class FeSampleResidual : public ceres::SizedCostFunction<1, 1, 1, 1, 1>
  {
  public:
    FeSampleResidual(const IndentationCurve &c, std::size_t sample, FeCurveCache &cache, bool absolute, double step)
      : time_(c.time_s[sample] - c.contact_time_s), peak_time_(c.peak_time_s - c.contact_time_s)
      , data_(c.force_nN[sample] / c.peak_force_nN), peak_(c.peak_force_nN), cache_(cache), absolute_(absolute), step_(step)
    {}

    bool Evaluate(double const *const *p, double *residual, double **jacobians) const override
    {
      const std::array<double, 3> x = {{p[0][0], p[1][0], p[2][0]}};
      const double scale = p[3][0];
      auto value = [&](const std::array<double, 3> &y, double &model_over_peak) {
        const IndentationForceCurve &f = cache_.at(y);
        const double m = f.force_at(time_), mp = absolute_ ? 1.0 : f.force_at(peak_time_);
        model_over_peak = m / mp;
        return sample_residual(m, mp, scale, data_, peak_, absolute_);
      };
      double ratio = 0;
      residual[0] = value(x, ratio);
      if (!jacobians)
        return true;
      for (unsigned int k = 0; k < 3; ++k)
        if (jacobians[k])
          {
            std::array<double, 3> y = x;
            y[k] += step_;
            double unused;
            jacobians[k][0] = (value(y, unused) - residual[0]) / step_;
          }
      if (jacobians[3])
        jacobians[3][0] = absolute_ ? 0.0 : ratio;
      return true;
    }

  private:
    double time_, peak_time_, data_, peak_;
    FeCurveCache &cache_;
    bool absolute_;
    double step_;
  };
} // namespace jointcal
