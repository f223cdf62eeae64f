// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/verification/UniformGrowthScene.h"

#include "forward/Constraints.h"

#include <deal.II/grid/grid_generator.h>

namespace jointcal
{
  using namespace dealii;

  void UniformGrowthScene::make_mesh(Triangulation<3> &tria) const
  {
    GridGenerator::subdivided_hyper_cube(tria, n, 0.0, 1.0, true);
  }

  void UniformGrowthScene::constrain(const DoFHandler<3> &dof, double, AffineConstraints<double> &c) const
  {
    // Faces x = 0, 1 → 0, 1; y → 2, 3; z → 4, 5.
    for (unsigned int d = 0; d < 3; ++d)
      {
        constrain_component(dof, 2 * d, d, 0.0, c);
        if (confined)
          constrain_component(dof, 2 * d + 1, d, 0.0, c);
        else
          drain(dof, 2 * d + 1, c);
      }
    if (confined)
      drain(dof, 5, c);
  }

  std::vector<double> UniformGrowthScene::output_times() const
  {
    std::vector<double> t;
    for (unsigned int i = 1; i <= growth_steps + 1 + relaxation_steps; ++i)
      t.push_back(i * dt);
    return t;
  }
} // namespace jointcal
