// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The three poroelastic cycles behind the growth response (forward/humerus/GrowthResponse.h):
// no growth, biological growth only (k_b) and mechanical growth only (k_m), at reference rates.
// Each finished cycle is journaled with its rates and loading, so a resumed fit reads it back
// instead of solving it again.
// With over_ranks, the cycles still to run are spread over the MPI ranks (every rank must call)
// and every rank gets all three; without, this rank runs them all, concurrently on its cores.

#include "forward/humerus/GrowthResponse.h"
#include "inverse/EvaluationJournal.h"

#include <string>
#include <vector>

namespace jointcal
{
  struct CycleSummary
  {
    std::string name;             // no growth | biological | mechanical
    double kb = 0, km = 0;        // [1/s], [1/(kPa·s)]
    double seconds = 0, max_displacement_um = 0;
    unsigned int newton_iterations = 0, factorisations = 0;
    bool resumed = false;         // read back from the journal
  };

  // growth: the law (pressure or seepage divergence) and volume convention; its rates are replaced
  // by 0 and the reference rates. journal may be null.
  GrowthResponse response_cycles(const HumerusCycleParameters &scene, const MaterialParameters &material,
                                 const GrowthParameters &growth, const SolverParameters &solver, double reference_kb,
                                 double reference_km, EvaluationJournal *journal, bool progress,
                                 std::vector<CycleSummary> &summaries, bool over_ranks = false);

  // The response at the scene's loading when `base` was made at another: its no-growth and
  // mechanical cycles (journaled by the loading), `base`'s biological response (with_mechanical).
  GrowthResponse response_at_loading(const GrowthResponse &base, const HumerusCycleParameters &scene,
                                     const MaterialParameters &material, const GrowthParameters &growth,
                                     const SolverParameters &solver, double reference_km, EvaluationJournal *journal,
                                     bool progress, std::vector<CycleSummary> &summaries, bool over_ranks = false);
} // namespace jointcal
