// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Fidelity level (a) of the humerus growth (docs/design.md, Fidelity levels): the paper's linear extrapolation of one
// cycle's growth displacement. Three cycles at reference rates, (0, 0), (k_b, 0) and (0, k_m), give
// the end-of-cycle growth displacement per unit k_b and per unit k_m; u(k_b, k_m) − u(0, 0) is their
// superposition (measured additive to 2e-5 and linear in k_m to 2 % per 1e-5 1/(kPa·s),
// BENCHMARKS.md "What one response cycle stands for"), and the shape after a horizon of S cycles is X + S·(k_b·U_b + k_m·U_m). The consolidation
// displacement u(0, 0) does not depend on growth and is not extrapolated (docs/model.md (M30)).

#include "forward/humerus/HumerusCycle.h"

#include <deal.II/base/tensor.h>

#include <vector>

namespace jointcal
{
  struct GrowthResponse
  {
    SurfaceSample surface;                              // reference positions X; displacement u(0, 0)
    std::vector<dealii::Tensor<1, 3>> per_biological;   // U_b = [u(k_b, 0) − u(0, 0)]/k_b [µm·s]
    std::vector<dealii::Tensor<1, 3>> per_mechanical;   // U_m = [u(0, k_m) − u(0, 0)]/k_m [µm·kPa·s]
    std::vector<double> per_biological_dofs, per_mechanical_dofs; // the same for every dof (pressure dofs 0)
    std::vector<double> stimulus_integral;              // ∫⟨p⟩dt per quadrature point of the (0, 0) cycle [kPa·s]
    std::vector<double> biological_increment;           // Δϑ per unit k_b of one cycle, per quadrature point: t_active b(χ) [s]
    double growth_window_s = 0;                         // t_active: the growth-active time of one cycle
  };

  // From the three cycles; the reference rates are those the last two were run with.
  GrowthResponse growth_response(const HumerusCycleResult &no_growth, const HumerusCycleResult &biological,
                                 double reference_kb, const HumerusCycleResult &mechanical, double reference_km,
                                 double growth_window_s);

  // The response at another loading: the no-growth and mechanical cycles run with it, the
  // biological response U_b kept from `base`. Uniform growth is stress-free, so U_b is the dilation
  // t_active (z − z0) whatever the load (tests: to 1e-6 of it at two loadings).
  GrowthResponse with_mechanical(GrowthResponse base, const HumerusCycleResult &no_growth,
                                 const HumerusCycleResult &mechanical, double reference_km);

  // The surface after S cycles at (k_b [1/s], k_m [1/(kPa·s)]): displacement S·(k_b·U_b + k_m·U_m).
  SurfaceSample extrapolated_shape(const GrowthResponse &response, double kb, double km, double horizon_cycles);

  // S·(k_b·U_b + k_m·U_m) at every dof: the level-(a) displacement, the predictor of level (b).
  std::vector<double> extrapolated_dofs(const GrowthResponse &response, double kb, double km, double horizon_cycles);

  // Per-cycle growth increment Δϑ(X) = k_b·t_active·b(χ) + k_m·∫Ξ_ref⟨Ξ/Ξ_ref⟩^γ dt per quadrature point (docs/design.md, Fidelity levels).
  std::vector<double> growth_increment(const GrowthResponse &response, double kb, double km);

  // The growth-active time of one cycle of the scene [s] (its steps land on its output times).
  double growth_window_seconds(const HumerusCycleScene &scene);
} // namespace jointcal
