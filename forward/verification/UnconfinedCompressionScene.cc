// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/verification/UnconfinedCompressionScene.h"

#include "forward/Constraints.h"

#include <deal.II/grid/grid_generator.h>

#include <algorithm>

namespace jointcal
{
  using namespace dealii;

  void UnconfinedCompressionScene::make_mesh(Triangulation<2> &tria) const
  {
    GridGenerator::subdivided_hyper_rectangle(tria, {nr, nz}, Point<2>(0, 0), Point<2>(a, h), true);
  }

  void UnconfinedCompressionScene::constrain(const DoFHandler<2> &dof, const double t, AffineConstraints<double> &c) const
  {
    constrain_component(dof, axis, axisymmetric::ur, 0.0, c);
    constrain_component(dof, bottom, axisymmetric::uz, 0.0, c);
    constrain_component(dof, top, axisymmetric::uz, -strain * h * std::min(1.0, t / ramp_time), c);
    if (!sealed_)
      drain(dof, rim, c);
  }

  std::vector<double> UnconfinedCompressionScene::output_times() const
  {
    std::vector<double> times = outputs_;
    times.push_back(ramp_time); // the end of the ramp is a step boundary
    return times;
  }
} // namespace jointcal
