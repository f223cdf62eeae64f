// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// A solution's state at the quadrature points of one cell: the kinematics of F = I + ∇u = F_e ϑI
// (with the hoop stretch of an axisymmetric scene) at each point's ϑ, the pore pressure and its
// gradient, and the volume element. One piece for the assembly, the step's commit, field output and
// the verification, over the dof layout of BiphasicSolver (dim displacement components, then p).

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/vector.h>

#include "forward/Geometry.h"
#include "forward/Kinematics.h"

#include <vector>

namespace jointcal
{
  template <int dim>
  class CellPoints
  {
  public:
    // shape: further FEValues flags for a caller that needs the shape functions too (assembly).
    CellPoints(const dealii::FiniteElement<dim> &fe, const dealii::Quadrature<dim> &quadrature,
               const dealii::UpdateFlags shape = dealii::update_default)
      : values_(fe, quadrature,
                shape | dealii::update_values | dealii::update_gradients | dealii::update_JxW_values |
                  dealii::update_quadrature_points)
      , grad_u_(quadrature.size()), u_(quadrature.size()), p_(quadrature.size()), grad_p_(quadrature.size())
    {}
    CellPoints(const CellPoints &c)
      : CellPoints(c.values_.get_fe(), c.values_.get_quadrature(), c.values_.get_update_flags())
    {}

    template <class CellIterator>
    void reinit(const CellIterator &cell, const dealii::Vector<double> &state)
    {
      values_.reinit(cell);
      values_[displacement_].get_function_gradients(state, grad_u_);
      if (Geometry<dim>::axisymmetric)
        values_[displacement_].get_function_values(state, u_);
      values_[pressure_].get_function_values(state, p_);
      values_[pressure_].get_function_gradients(state, grad_p_);
    }

    unsigned int size() const { return p_.size(); }
    const dealii::FEValues<dim> &fe_values() const { return values_; }
    const dealii::Point<dim> &point(const unsigned int q) const { return values_.quadrature_point(q); }
    Kinematics kinematics(const unsigned int q, const double theta) const
    {
      return Kinematics(Geometry<dim>::displacement_gradient(grad_u_[q], u_[q], point(q)), theta);
    }
    // u at the point: filled for an axisymmetric scene only (its hoop terms need u_r).
    const dealii::Tensor<1, dim> &displacement(const unsigned int q) const { return u_[q]; }
    double pressure(const unsigned int q) const { return p_[q]; }
    const dealii::Tensor<1, dim> &pressure_gradient(const unsigned int q) const { return grad_p_[q]; }
    // ∇ₓp = F⁻ᵀ ∇p, in 3-D.
    dealii::Tensor<1, 3> spatial_pressure_gradient(const unsigned int q, const dealii::Tensor<2, 3> &FinvT) const
    {
      return FinvT * Geometry<dim>::embed(grad_p_[q]);
    }
    double volume(const unsigned int q) const { return values_.JxW(q) * Geometry<dim>::measure(point(q)); } // dV

  private:
    const dealii::FEValuesExtractors::Vector displacement_{0};
    const dealii::FEValuesExtractors::Scalar pressure_{dim};
    dealii::FEValues<dim> values_;
    std::vector<dealii::Tensor<2, dim>> grad_u_;
    std::vector<dealii::Tensor<1, dim>> u_;
    std::vector<double> p_;
    std::vector<dealii::Tensor<1, dim>> grad_p_;
  };
} // namespace jointcal
