// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// A scene: geometry, supports, drainage, loads, growth window and the times a run must land on.
// dim = 3: Cartesian; dim = 2: axisymmetric in (r, z) (forward/Geometry.h).

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <string>
#include <vector>

namespace jointcal
{
  // Field components of the u–p system: 3-D (x, y, z, p) and axisymmetric (r, z, p).
  constexpr unsigned int ux = 0, uy = 1, uz = 2, pressure_component = 3;
  namespace axisymmetric
  {
    constexpr unsigned int ur = 0, uz = 1, pressure = 2;
  }

  // A deformation-dependent load at one point of a boundary (e.g. frictionless contact with a
  // rigid body): the traction [kPa per reference area] at the current position, its derivative
  // with respect to that position, and whether the surface drains freely there.
  template <int dim>
  struct SurfaceResponse
  {
    dealii::Tensor<1, dim> traction;
    dealii::Tensor<2, dim> dtraction_dx;
    bool drained = false;
  };

  template <int dim>
  class Scene
  {
  public:
    virtual ~Scene() = default;

    virtual std::string name() const = 0;
    virtual void make_mesh(dealii::Triangulation<dim> &tria) const = 0;

    // Dirichlet conditions at time t: prescribed displacement components and drained (p = 0) faces.
    virtual void constrain(const dealii::DoFHandler<dim> &dof, double t, dealii::AffineConstraints<double> &c) const = 0;

    // Dead traction T* [kPa] on reference boundary face points with outward normal N.
    virtual bool is_loaded(dealii::types::boundary_id) const { return false; }
    virtual dealii::Tensor<1, dim> traction(const dealii::Point<dim> &, const dealii::Tensor<1, dim> &,
                                            dealii::types::boundary_id, double) const
    {
      return {};
    }

    // Boundary parts with a deformation-dependent response; X reference, x current position [µm],
    // h the face size [µm]. Drained points get an outflow conductance large against k/h.
    virtual bool has_surface_response(dealii::types::boundary_id) const { return false; }
    virtual SurfaceResponse<dim> surface_response(const dealii::Point<dim> &, const dealii::Point<dim> &, double,
                                                  double) const
    {
      return {};
    }

    // Concentrated forces [nN] on individual dofs (e.g. the resultant on a rigid platen's master dof).
    virtual void add_nodal_forces(const dealii::DoFHandler<dim> &, double, dealii::Vector<double> &) const {}

    virtual double end_time() const = 0;
    // Times the step sequence must hit exactly (outputs, load kinks); end_time() is always one.
    virtual std::vector<double> output_times() const { return {end_time()}; }
    // Whether the step (t_begin, t_end] adds growth (none while loading or unloading).
    virtual bool growth_active(double, double) const { return true; }
  };
} // namespace jointcal
