// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/humerus/GrowthEpochs.h"

#include "forward/ParameterFile.h"

#include <deal.II/base/timer.h>

namespace jointcal
{
  GrowthEpochsResult growth_epochs(const HumerusCycleParameters &scene, const MaterialParameters &m,
                                   const GrowthParameters &g, const SolverParameters &s, const double kb,
                                   const double km, const double S, const unsigned int E,
                                   const std::function<void(const std::string &)> &progress)
  {
    if (E == 0)
      throw InputError("option --epochs: at least one epoch");
    dealii::Timer timer;
    HumerusCycleParameters shape = scene;
    GrowthParameters grown = g, none = g;
    grown.biological_rate = kb, grown.mechanical_rate = km;
    none.biological_rate = none.mechanical_rate = 0;
    GrowthEpochsResult r;
    for (unsigned int e = 0; e < E; ++e)
      {
        if (progress)
          progress("epoch " + std::to_string(e + 1) + "/" + std::to_string(E));
        const HumerusCycleResult a = run_humerus_cycle(shape, m, grown, s), b = run_humerus_cycle(shape, m, none, s);
        r.cycles += 2;
        const double share = S / E; // cycles of this epoch
        if (shape.vertices.empty())
          shape.vertices = a.vertices;
        for (std::size_t k = 0; k < shape.vertices.size(); ++k)
          shape.vertices[k] += share * (a.vertex_displacement[k] - b.vertex_displacement[k]);
        r.surface = a.surface;
        for (std::size_t k = 0; k < r.surface.points.size(); ++k)
          r.surface.displacement[k] = share * (a.surface.displacement[k] - b.surface.displacement[k]);
      }
    r.epochs = E;
    r.seconds = timer.wall_time();
    return r;
  }
} // namespace jointcal
