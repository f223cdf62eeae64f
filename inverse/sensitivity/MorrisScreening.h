// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Morris elementary-effects screening (Morris 1991; μ* of Campolongo et al. 2007): R trajectories
// on a grid of L levels of the unit cube, each moving one parameter at a time by ±Δ, Δ = L/(2(L − 1)),
// in a random order from a random grid point. The elementary effect of parameter i is
//   EE_i = (f(x ± Δ e_i) − f(x)) / (±Δ),
// the change of the observable over the parameter's whole range, linearly scaled. Reported per
// parameter: μ* = mean |EE|, μ = mean EE, σ = standard deviation of EE, each with a percentile
// bootstrap 95 % interval over the trajectories. For an observable of several columns each is
// the mean over its columns.

#include "inverse/sensitivity/IndexEstimate.h"

#include <cstdint>

namespace jointcal
{
  struct MorrisDesign
  {
    std::vector<std::vector<double>> points; // R (p + 1) unit-cube points, trajectory after trajectory
    std::vector<unsigned int> moved;         // per step (R p): the parameter moved
    std::vector<double> delta;               // per step: its signed change
  };

  MorrisDesign morris_design(unsigned int parameters, unsigned int trajectories, unsigned int levels,
                             std::uint64_t seed);

  std::vector<ParameterIndices> morris_indices(const MorrisDesign &design, const DesignOutputs &d,
                                               unsigned int parameters,
                                               const std::vector<ReportedObservable> &observables,
                                               unsigned int bootstrap, std::uint64_t seed);
} // namespace jointcal
