// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/tradeoff/HumerusTradeoff.h"

#include "inverse/humerus/ResponseCycles.h"

#include <deal.II/base/timer.h>

#include <cmath>
#include <cstdio>

namespace jointcal
{
  HumerusTradeoff humerus_tradeoff(const HumerusCycleParameters &scene, const HumerusConfiguration &c,
                                   const GrowthModelSettings &settings, const std::vector<GrowthFidelity> &levels,
                                   const GrowthTargets &targets, const double kb, const double km, const bool progress)
  {
    HumerusTradeoff t;
    t.kb = kb, t.km = km;
    dealii::Timer timer;
    std::vector<CycleSummary> cycles;
    const GrowthResponse response = response_cycles(scene, c.material, c.growth, c.solver, c.growth.biological_rate,
                                                    c.growth.mechanical_rate, nullptr, progress, cycles, true);
    t.response_seconds = timer.wall_time();
    for (const auto &level : levels)
      {
        GrowthModelSettings s = settings;
        s.fidelity = level;
        s.validate();
        const std::string name = word(growth_fidelities(), level);
        const GrowthModel model(response, s, scene, c.material, c.growth, c.solver);
        if (progress)
          std::printf("level %s ...\n", name.c_str()), std::fflush(stdout);
        timer.restart();
        const GroupPrediction p = model.predict(kb, km);
        t.levels.push_back({name, p.control.metrics, p.gsk101.metrics, timer.wall_time(), 0});
        if (progress)
          std::printf("level %s: %.1f s\n", name.c_str(), t.levels.back().seconds), std::fflush(stdout);
      }
    const HumerusLevelResult &reference = t.levels.back();
    for (auto &l : t.levels)
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        l.largest_difference_se =
          std::max({l.largest_difference_se, std::abs(l.control[k] - reference.control[k]) / targets.control[k].se,
                    std::abs(l.gsk101[k] - reference.gsk101[k]) / targets.gsk101[k].se});
    return t;
  }
} // namespace jointcal
