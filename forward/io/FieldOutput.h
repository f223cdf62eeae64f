// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// ParaView output of a converged state: displacement and pore pressure at the nodes; growth stretch
// ϑ, elastic Jacobian Je, stimulus integral ∫⟨Ξ⟩dt and seepage velocity w = −k ∇ₓp as cell averages
// of their quadrature-point values.

#include "forward/BiphasicSolver.h"

#include <string>

namespace jointcal
{
  template <int dim>
  void write_vtu(const BiphasicSolver<dim> &solver, const std::string &filename);
} // namespace jointcal
