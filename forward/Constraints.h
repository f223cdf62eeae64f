#pragma once
// Building blocks for the Dirichlet conditions of a scene.

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

namespace jointcal
{
  // u_component = value on every dof of one boundary part.
  void constrain_component(const dealii::DoFHandler<3> &dof, dealii::types::boundary_id boundary,
                           unsigned int component, double value, dealii::AffineConstraints<double> &c);
  // A drained face: p = 0.
  void drain(const dealii::DoFHandler<3> &dof, dealii::types::boundary_id boundary,
             dealii::AffineConstraints<double> &c);
  // The dof of one field component at the mesh vertex nearest to a point.
  dealii::types::global_dof_index vertex_dof(const dealii::DoFHandler<3> &dof, const dealii::Point<3> &near,
                                             unsigned int component);
} // namespace jointcal
