// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/humerus/GrowthResponse.h"

#include "forward/ParameterFile.h"

namespace jointcal
{
  namespace
  {
    // [u_rate − u_none]/rate at every surface point, and at every dof when both cycles kept them.
    void per_unit(const HumerusCycleResult &at_rate, const HumerusCycleResult &none, const double rate,
                  std::vector<dealii::Tensor<1, 3>> &surface, std::vector<double> &dofs)
    {
      if (at_rate.surface.points.size() != none.surface.points.size())
        throw InputError("growth response: the cycles have different surfaces (not the same mesh)");
      if (!(rate > 0))
        throw InputError("growth response: the reference rates must be positive (" + std::to_string(rate) + ")");
      surface.clear(), dofs.clear();
      for (std::size_t k = 0; k < none.surface.points.size(); ++k)
        surface.push_back((at_rate.surface.displacement[k] - none.surface.displacement[k]) / rate);
      if (at_rate.solution.size() == none.solution.size())
        for (std::size_t i = 0; i < none.solution.size(); ++i)
          dofs.push_back((at_rate.solution[i] - none.solution[i]) / rate);
    }
  } // namespace

  GrowthResponse growth_response(const HumerusCycleResult &none, const HumerusCycleResult &biological,
                                 const double kb, const HumerusCycleResult &mechanical, const double km,
                                 const double window)
  {
    GrowthResponse r;
    r.growth_window_s = window;
    per_unit(biological, none, kb, r.per_biological, r.per_biological_dofs);
    for (const double theta : biological.theta) // the biological cycle grew k_b t_active b(χ) at each point
      r.biological_increment.push_back((theta - 1) / kb);
    return with_mechanical(std::move(r), none, mechanical, km);
  }

  GrowthResponse with_mechanical(GrowthResponse r, const HumerusCycleResult &none, const HumerusCycleResult &mechanical,
                                 const double km)
  {
    if (r.per_biological.size() != none.surface.points.size())
      throw InputError("growth response: the cycles have different surfaces (not the same mesh)");
    r.surface = none.surface;
    r.stimulus_integral = none.stimulus_integral;
    per_unit(mechanical, none, km, r.per_mechanical, r.per_mechanical_dofs);
    if (r.per_mechanical_dofs.size() != r.per_biological_dofs.size())
      r.per_biological_dofs.clear(), r.per_mechanical_dofs.clear();
    return r;
  }

  SurfaceSample extrapolated_shape(const GrowthResponse &r, const double kb, const double km, const double S)
  {
    SurfaceSample s = r.surface;
    for (std::size_t k = 0; k < s.points.size(); ++k)
      s.displacement[k] = S * (kb * r.per_biological[k] + km * r.per_mechanical[k]); // X + S·(u(k_b, k_m) − u(0, 0))
    return s;
  }

  std::vector<double> extrapolated_dofs(const GrowthResponse &r, const double kb, const double km, const double S)
  {
    std::vector<double> u(r.per_biological_dofs.size());
    for (std::size_t i = 0; i < u.size(); ++i)
      u[i] = S * (kb * r.per_biological_dofs[i] + km * r.per_mechanical_dofs[i]);
    return u;
  }

  std::vector<double> growth_increment(const GrowthResponse &r, const double kb, const double km)
  {
    std::vector<double> d;
    d.reserve(r.stimulus_integral.size());
    for (std::size_t q = 0; q < r.stimulus_integral.size(); ++q) // Δϑ = k_b t_active b(χ) + k_m ∫Ξ_ref⟨Ξ/Ξ_ref⟩^γ dt
      d.push_back(kb * (r.biological_increment.empty() ? r.growth_window_s : r.biological_increment[q]) +
                  km * r.stimulus_integral[q]);
    return d;
  }

  double growth_window_seconds(const HumerusCycleScene &scene)
  {
    std::vector<double> t = scene.output_times();
    t.insert(t.begin(), 0.0);
    double window = 0;
    for (std::size_t k = 1; k < t.size(); ++k)
      if (scene.growth_active(t[k - 1], t[k]))
        window += t[k] - t[k - 1];
    return window;
  }
} // namespace jointcal
