// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Closed-form solutions of linear poroelasticity used to verify the solver (docs/model.md,
// Exact solutions and convergence orders, (M36)–(M39)). Lengths µm, time s, stress kPa.

#include <vector>

namespace jointcal::exact
{
  // Terzaghi consolidation of a column of height L under a step load σ0 on its drained face;
  // z is the distance from the drained face, c the consolidation coefficient k·H_A.
  double terzaghi_pressure(double z, double t, double sigma0, double L, double c);
  double terzaghi_settlement(double t, double sigma0, double L, double c, double aggregate_modulus);

  // Confined compression with a displacement ramp of rate V0 up to t0, then hold
  // (Mow, Kuei, Lai & Armstrong 1980): stress at the drained face, negative in compression.
  double ramp_hold_stress(double t, double V0, double t0, double h, double aggregate_modulus,
                          double permeability);

  // Mandel's problem (plane strain, half-width a, incompressible constituents: B = 1, ν_u = ½):
  // pore pressure normalised by its undrained value p0 = F/(2a) for a force F per unit length
  // on the half-width.
  class MandelSolution
  {
  public:
    MandelSolution(double poisson_ratio, double consolidation_coefficient, double half_width, unsigned int terms = 200);
    double normalised_pressure(double x, double t) const;

  private:
    double c_, a_;
    std::vector<double> roots_; // α_n with tan α = (1 − ν)/(½ − ν) α
  };
} // namespace jointcal::exact
