// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/Constraints.h"

#include "forward/ParameterFile.h"
#include "forward/Scene.h"

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace jointcal
{
  using namespace dealii;

  template <int dim>
  void constrain_component(const DoFHandler<dim> &dof, const types::boundary_id boundary, const unsigned int component,
                           const double value, AffineConstraints<double> &c)
  {
    const unsigned int n = dof.get_fe().n_components();
    ComponentMask mask(n, false);
    mask.set(component, true);
    VectorTools::interpolate_boundary_values(dof, boundary, Functions::ConstantFunction<dim>(value, n), c, mask);
  }

  template <int dim>
  void drain(const DoFHandler<dim> &dof, const types::boundary_id boundary, AffineConstraints<double> &c)
  {
    constrain_component(dof, boundary, dof.get_fe().n_components() - 1, 0.0, c);
  }

  void remove_mean_in_plane_motion(const DoFHandler<3> &dof, const types::boundary_id boundary,
                                   AffineConstraints<double> &c)
  {
    // The three constraint rows, by dof: ∫ φ_i dA for u_x (row 0) and u_y (row 1) dofs, and the
    // moment about z, ∫ x φ_i dA for u_y and −∫ y φ_i dA for u_x dofs (row 2).
    const FiniteElement<3> &fe = dof.get_fe();
    FEFaceValues<3> fv(fe, QGauss<2>(fe.degree + 1), update_values | update_quadrature_points | update_JxW_values);
    std::vector<types::global_dof_index> local(fe.n_dofs_per_cell());
    std::map<types::global_dof_index, Tensor<1, 3>> rows;
    std::map<types::global_dof_index, unsigned int> component;
    for (const auto &cell : dof.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == boundary)
          {
            fv.reinit(cell, f);
            cell->get_dof_indices(local);
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
              {
                const unsigned int d = fe.system_to_component_index(i).first;
                if ((d != ux && d != uy) || !fe.has_support_on_face(i, f))
                  continue;
                Tensor<1, 3> &row = rows[local[i]];
                component[local[i]] = d;
                for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
                  {
                    const double w = fv.shape_value(i, q) * fv.JxW(q);
                    const Point<3> &x = fv.quadrature_point(q);
                    row[d] += w;
                    row[2] += d == ux ? -x[1] * w : x[0] * w;
                  }
              }
          }
    if (rows.empty())
      throw InputError("supports: boundary part " + std::to_string(boundary) +
                       " has no faces to remove the in-plane rigid motions on (a mesh without a flat bottom?)");

    // Pivots: the u_x and the u_y dof of largest weight, and the u_y dof that best separates the
    // moment from the u_y mean (the largest 2 × 2 minor); then u_pivots = −C_pivots⁻¹ C_others u_others.
    types::global_dof_index a = 0, b = 0, r = 0;
    double wa = 0, wb = 0, minor = 0;
    for (const auto &[i, row] : rows)
      {
        if (component[i] == ux && row[0] > wa)
          wa = row[0], a = i;
        if (component[i] == uy && row[1] > wb)
          wb = row[1], b = i;
      }
    for (const auto &[i, row] : rows)
      if (component[i] == uy && i != b && std::abs(rows[b][1] * row[2] - row[1] * rows[b][2]) > minor)
        minor = std::abs(rows[b][1] * row[2] - row[1] * rows[b][2]), r = i;
    if (!(wa > 0 && wb > 0 && minor > 0))
      throw InputError("supports: boundary part " + std::to_string(boundary) +
                       " cannot fix the in-plane rigid motions (its faces are degenerate or on one line)");
    const types::global_dof_index pivots[3] = {a, b, r};
    Tensor<2, 3> C;
    for (unsigned int k = 0; k < 3; ++k)
      for (unsigned int row = 0; row < 3; ++row)
        C[row][k] = rows[pivots[k]][row];
    const Tensor<2, 3> C_inverse = invert(C);
    for (const auto p : pivots)
      {
        if (c.is_constrained(p))
          throw InputError("supports: a dof of boundary part " + std::to_string(boundary) +
                           " chosen to fix the in-plane motions is already constrained (hanging nodes on the face?)");
        c.add_line(p);
      }
    for (const auto &[i, row] : rows)
      if (i != a && i != b && i != r)
        {
          const Tensor<1, 3> e = -(C_inverse * row);
          for (unsigned int k = 0; k < 3; ++k)
            c.add_entry(pivots[k], i, e[k]);
        }
  }

  template <int dim>
  types::global_dof_index vertex_dof(const DoFHandler<dim> &dof, const Point<dim> &near, const unsigned int component)
  {
    double best = std::numeric_limits<double>::max();
    types::global_dof_index found = numbers::invalid_dof_index;
    for (const auto &cell : dof.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        {
          const double d = cell->vertex(v).distance(near);
          if (d < best)
            {
              best = d;
              found = cell->vertex_dof_index(v, component);
            }
        }
    return found;
  }
#define JOINTCAL_INSTANTIATE(dim)                                                                               \
  template void constrain_component(const DoFHandler<dim> &, types::boundary_id, unsigned int, double,             \
                                    AffineConstraints<double> &);                                                  \
  template void drain(const DoFHandler<dim> &, types::boundary_id, AffineConstraints<double> &);                   \
  template types::global_dof_index vertex_dof(const DoFHandler<dim> &, const Point<dim> &, unsigned int);
  JOINTCAL_INSTANTIATE(2)
  JOINTCAL_INSTANTIATE(3)
#undef JOINTCAL_INSTANTIATE
} // namespace jointcal
