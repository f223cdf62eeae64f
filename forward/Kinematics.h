// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Kinematics of one material point, F = I + ∇u = F_e F_g with F_g = ϑI (paper eq. 1).
// Strains in the tissue are often 1e-6 … 1e-3 while λ/μ = 50: the deviations J − 1, Je − 1 and
// b_e − I are formed without subtracting numbers close to 1, so the residual keeps its digits.

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace jointcal
{
  struct Kinematics
  {
    dealii::Tensor<2, 3> F;
    double theta;               // ϑ
    double J, J_minus_one;      // det F
    double Je, Je_minus_one;    // J/ϑ³
    dealii::Tensor<2, 3> be_minus_identity; // F_e F_eᵀ − I

    Kinematics(const dealii::Tensor<2, 3> &grad_u, double growth_stretch) : theta(growth_stretch)
    {
      const dealii::Tensor<2, 3> &H = grad_u;
      const dealii::Tensor<2, 3> I = dealii::unit_symmetric_tensor<3>();
      F = I + H;
      const double trH = dealii::trace(H);
      J_minus_one = trH + 0.5 * (trH * trH - dealii::trace(H * H)) + dealii::determinant(H);
      J = 1.0 + J_minus_one;
      const double t1 = theta - 1.0, t3 = theta * theta * theta;
      Je_minus_one = (J_minus_one - t1 * (theta * theta + theta + 1.0)) / t3;
      Je = 1.0 + Je_minus_one;
      const double inv_t2 = 1.0 / (theta * theta);
      be_minus_identity = (H + dealii::transpose(H) + H * dealii::transpose(H)) * inv_t2 - t1 * (theta + 1.0) * inv_t2 * I;
    }
  };
} // namespace jointcal
