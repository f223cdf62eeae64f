// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Fidelity level (b) of the humerus growth (docs/design.md, Fidelity levels): the shape after S cycles as one nonlinear
// equilibrium. The growth stretch ϑ = 1 + S·Δϑ(X), with Δϑ the per-cycle increment of one cycle
// (GrowthResponse), is imposed without load in the drained steady state (no pore pressure is left
// after S cycles of far more than the drainage time); the incompatibility of a non-uniform ϑ leaves
// residual stress, which the linear extrapolation of level (a) ignores. Newton starts from a
// predictor (the level-(a) displacement at every dof, when given; a fraction f of the growth starts
// from f times it) and ϑ is applied in fractions that are halved when Newton fails.

#include "forward/humerus/HumerusCycle.h"

#include <vector>

namespace jointcal
{
  struct GrownEquilibriumResult
  {
    SurfaceSample surface;     // reference positions X and the grown displacement
    double max_theta = 1;      // largest imposed ϑ
    unsigned int increments = 0, halvings = 0;
    SolverStatistics statistics;
    double seconds = 0;
  };

  // increment: Δϑ per quadrature point in the cycle solver's order (HumerusCycleResult::theta);
  // predictor: the displacement at every dof for the whole growth (empty: none).
  GrownEquilibriumResult grown_equilibrium(const HumerusCycleParameters &scene, const MaterialParameters &material,
                                           const GrowthParameters &growth, const SolverParameters &solver,
                                           const std::vector<double> &increment, double horizon_cycles,
                                           const std::vector<double> &predictor = {});
} // namespace jointcal
