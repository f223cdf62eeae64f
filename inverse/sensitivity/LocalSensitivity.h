// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Local sensitivities at the nominal point, and what data of a stated precision could determine.
//
// Elasticities e = ∂ln y/∂ln θ by central differences in ln θ at two steps, h and h/2, combined by
// Richardson extrapolation, D = (4 D(h/2) − D(h))/3; |D(h/2) − D(h)| is the step check and the
// half-width of the reported interval (a discretisation bound, not a statistical one). A parameter
// whose nominal value is 0 is stepped by h × its range and has elasticity 0.
//
// Fisher information for observations with relative noise σ (each output column y_c measured with
// standard deviation σ |y_c|): J_ci = e_ci / σ in ln θ, F = JᵀJ; the covariance, correlations,
// eigen-directions and the rank deficiency come from the fits' own statistics (FitStatistics).

#include "inverse/FitStatistics.h"
#include "inverse/sensitivity/IndexEstimate.h"
#include "inverse/sensitivity/ParameterRange.h"

namespace jointcal
{
  // 1 + 4p points (parameter values): the nominal point, then ±h, ±h/2 for each parameter.
  std::vector<std::vector<double>> local_points(const std::vector<ParameterRange> &ranges, double step);

  struct LocalResult
  {
    std::vector<ParameterIndices> elasticity; // "elasticity" per reported observable
    std::vector<std::string> step_warnings;   // where the step check exceeds 5 % of the derivative
    FitStatistics fisher;                     // in ln θ
    double noise_relative = 0;
    std::vector<bool> practically_unidentifiable; // 95 % half-width above one decade
    std::vector<std::size_t> fisher_columns;      // the output columns used (y ≠ 0 at the nominal point)
  };

  LocalResult local_sensitivities(const std::vector<ParameterRange> &ranges, double step, const DesignOutputs &d,
                                  const std::vector<ReportedObservable> &observables,
                                  const std::vector<std::string> &column_names, double noise_relative);
} // namespace jointcal
