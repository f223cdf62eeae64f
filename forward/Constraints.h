// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Building blocks for the Dirichlet conditions of a scene.

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

namespace jointcal
{
  // u_component = value on every dof of one boundary part.
  template <int dim>
  void constrain_component(const dealii::DoFHandler<dim> &dof, dealii::types::boundary_id boundary,
                           unsigned int component, double value, dealii::AffineConstraints<double> &c);
  // A drained face: p = 0 (the last field component).
  template <int dim>
  void drain(const dealii::DoFHandler<dim> &dof, dealii::types::boundary_id boundary,
             dealii::AffineConstraints<double> &c);
  // The in-plane rigid motions of one boundary part removed on average (docs/model.md (M24)):
  // ∫ u_x dA = ∫ u_y dA = 0 and ∫ (x u_y − y u_x) dA = 0 over the part, with the face quadrature
  // weights, as three dense constraint lines. Statically determinate: the part's net lateral load
  // is carried as a uniform traction, not by single vertices. 3-D only.
  void remove_mean_in_plane_motion(const dealii::DoFHandler<3> &dof, dealii::types::boundary_id boundary,
                                   dealii::AffineConstraints<double> &c);
  // The dof of one field component at the mesh vertex nearest to a point.
  template <int dim>
  dealii::types::global_dof_index vertex_dof(const dealii::DoFHandler<dim> &dof, const dealii::Point<dim> &near,
                                             unsigned int component);
} // namespace jointcal
