// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/verification/MandelScene.h"

#include "forward/Constraints.h"

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/grid_generator.h>

namespace jointcal
{
  using namespace dealii;

  namespace
  {
    constexpr types::boundary_id symmetry_x = 0, drained_side = 1, front = 2, back = 3, symmetry_z = 4, platen = 5;
  }

  void MandelScene::make_mesh(Triangulation<3> &tria) const
  {
    GridGenerator::subdivided_hyper_rectangle(tria, {nx, 1u, nz}, Point<3>(0, 0, 0), Point<3>(a, thickness(), b), true);
  }

  void MandelScene::constrain(const DoFHandler<3> &dof, double, AffineConstraints<double> &c) const
  {
    constrain_component(dof, symmetry_x, ux, 0.0, c);
    constrain_component(dof, front, uy, 0.0, c);
    constrain_component(dof, back, uy, 0.0, c);
    constrain_component(dof, symmetry_z, uz, 0.0, c);
    drain(dof, drained_side, c);

    // Rigid platen: every u_z dof on z = b equals the master's.
    const auto master = vertex_dof(dof, Point<3>(0, 0, b), uz);
    ComponentMask mask(4, false);
    mask.set(uz, true);
    for (const auto i : DoFTools::extract_boundary_dofs(dof, mask, {platen}))
      if (i != master && !c.is_constrained(i))
        {
          c.add_line(i);
          c.add_entry(i, master, 1.0);
        }
  }

  void MandelScene::add_nodal_forces(const DoFHandler<3> &dof, double, Vector<double> &f) const
  {
    f(vertex_dof(dof, Point<3>(0, 0, b), uz)) -= F * thickness(); // compressive resultant on the platen
  }
} // namespace jointcal
