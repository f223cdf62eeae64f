// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/verification/ColumnScenes.h"

#include "forward/Constraints.h"

#include <deal.II/grid/grid_generator.h>

#include <algorithm>

namespace jointcal
{
  using namespace dealii;

  void ConfinedColumn::make_mesh(Triangulation<3> &tria) const
  {
    // One element across a square section of side L/n, n along the height; colorised faces:
    // x = 0, L/n → 0, 1; y → 2, 3; z = 0 (loaded) → 4; z = L (fixed) → 5.
    const double w = L / n;
    GridGenerator::subdivided_hyper_rectangle(tria, {1u, 1u, n}, Point<3>(0, 0, 0), Point<3>(w, w, L), true);
  }

  void ConfinedColumn::constrain(const DoFHandler<3> &dof, const double t, AffineConstraints<double> &c) const
  {
    constrain_loaded_face(dof, t, c);
    for (unsigned int component = 0; component < 3; ++component)
      constrain_component(dof, fixed_face, component, 0.0, c);
    constrain_component(dof, 0, ux, 0.0, c);
    constrain_component(dof, 1, ux, 0.0, c);
    constrain_component(dof, 2, uy, 0.0, c);
    constrain_component(dof, 3, uy, 0.0, c);
    drain(dof, loaded_face, c);
  }

  void RampHoldScene::constrain_loaded_face(const DoFHandler<3> &dof, const double t, AffineConstraints<double> &c) const
  {
    constrain_component(dof, loaded_face, uz, V0 * std::min(t, t0), c); // compresses the column
  }

  std::vector<double> RampHoldScene::output_times() const
  {
    std::vector<double> times = outputs_;
    times.push_back(t0); // the kink of the load history is a step boundary
    return times;
  }
} // namespace jointcal
