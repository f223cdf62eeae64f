// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Fidelity level (c) of the humerus growth (docs/design.md, Fidelity levels): the horizon of S cycles in E epochs. Each
// epoch runs the cycle at (k_b, k_m) and at (0, 0) on the current shape and moves the mesh by
// (S/E)·(u(k_b, k_m) − u(0, 0)) at every vertex, so the stimulus of the next epoch is that of the
// grown shape (the residual stress of the grown shape is not carried over, as in level (a)).
// 2E cycles per shape: it checks an optimum rather than driving a search.

#include "forward/humerus/HumerusCycle.h"

#include <functional>
#include <string>

namespace jointcal
{
  struct GrowthEpochsResult
  {
    SurfaceSample surface;        // the shape before the last epoch and that epoch's growth displacement
    unsigned int epochs = 0, cycles = 0;
    double seconds = 0;
  };

  // progress (optional) is told "epoch e/E" before each epoch's cycles.
  GrowthEpochsResult growth_epochs(const HumerusCycleParameters &scene, const MaterialParameters &material,
                                   const GrowthParameters &growth, const SolverParameters &solver, double kb, double km,
                                   double horizon_cycles, unsigned int epochs,
                                   const std::function<void(const std::string &)> &progress = {});
} // namespace jointcal
