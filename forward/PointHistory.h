// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// State carried by each quadrature point from one time step to the next.

namespace jointcal
{
  struct PointHistory
  {
    double theta = 1.0;             // growth stretch ϑ used in the current solve
    double Je_old_minus_one = 0.0;  // Je,n − 1, Je,n = J_n/ϑ_n³ of the last converged step with that step's ϑ
    double stimulus_integral = 0.0; // ∫⟨Ξ⟩dt over the growth-active steps
    double pressure = 0.0;          // converged p [kPa]
    double Je = 1.0;                // converged elastic Jacobian
    double biological = 1.0;        // b(X) of the biological rate at the point's reference position
  };
} // namespace jointcal
