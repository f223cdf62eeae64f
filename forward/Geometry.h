// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The two geometries the solver supports, as seen by the 3-D constitutive laws:
// dim = 3, Cartesian; dim = 2, axisymmetric in (r, z) with the hoop direction as the third axis.
// Axisymmetric: F has F_θθ = 1 + u_r/R, volumes carry 2πR, and a radial test function N e_r has the
// hoop component N/r (r = R + u_r) in its spatial gradient.

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace jointcal
{
  template <int dim>
  struct Geometry;

  template <>
  struct Geometry<3>
  {
    static constexpr bool axisymmetric = false;
    static dealii::Tensor<2, 3> displacement_gradient(const dealii::Tensor<2, 3> &grad_u, const dealii::Tensor<1, 3> &,
                                                      const dealii::Point<3> &)
    {
      return grad_u;
    }
    static dealii::Tensor<1, 3> embed(const dealii::Tensor<1, 3> &v) { return v; }
    static double measure(const dealii::Point<3> &) { return 1.0; }
    static dealii::Point<3> cartesian(const dealii::Point<3> &X) { return X; } // the point in (x, y, z)
    static double hoop(unsigned int, double, const dealii::Tensor<1, 3> &, const dealii::Point<3> &) { return 0.0; }
  };

  template <>
  struct Geometry<2>
  {
    static constexpr bool axisymmetric = true;
    // ∇u in (r, z, θ): the in-plane gradient and u_r/R.
    static dealii::Tensor<2, 3> displacement_gradient(const dealii::Tensor<2, 2> &grad_u, const dealii::Tensor<1, 2> &u,
                                                      const dealii::Point<2> &X)
    {
      dealii::Tensor<2, 3> H;
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = 0; j < 2; ++j)
          H[i][j] = grad_u[i][j];
      H[2][2] = u[0] / X[0];
      return H;
    }
    static dealii::Tensor<1, 3> embed(const dealii::Tensor<1, 2> &v) { return dealii::Tensor<1, 3>({v[0], v[1], 0.0}); }
    static double measure(const dealii::Point<2> &X) { return 2.0 * M_PI * X[0]; } // dV = 2πR dR dZ
    static dealii::Point<3> cartesian(const dealii::Point<2> &X) { return {X[0], 0.0, X[1]}; } // (R, Z) at θ = 0
    // Hoop component of the spatial gradient of the test function N e_component.
    static double hoop(unsigned int component, double N, const dealii::Tensor<1, 2> &u, const dealii::Point<2> &X)
    {
      return component == 0 ? N / (X[0] + u[0]) : 0.0;
    }
  };
} // namespace jointcal
