#include "forward/humerus/GrowthResponse.h"

#include "forward/ParameterFile.h"

namespace jointcal
{
  GrowthResponse growth_response(const HumerusCycleResult &none, const HumerusCycleResult &biological,
                                 const double kb, const HumerusCycleResult &mechanical, const double km,
                                 const double window)
  {
    const std::size_t n = none.surface.points.size();
    if (biological.surface.points.size() != n || mechanical.surface.points.size() != n)
      throw InputError("growth response: the three cycles have different surfaces (not the same mesh)");
    if (!(kb > 0) || !(km > 0))
      throw InputError("growth response: the reference rates must be positive (k_b " + std::to_string(kb) +
                       " 1/s, k_m " + std::to_string(km) + " 1/(kPa s))");
    GrowthResponse r;
    r.surface = none.surface;
    r.stimulus_integral = none.stimulus_integral;
    r.growth_window_s = window;
    for (std::size_t k = 0; k < n; ++k)
      {
        r.per_biological.push_back((biological.surface.displacement[k] - none.surface.displacement[k]) / kb);
        r.per_mechanical.push_back((mechanical.surface.displacement[k] - none.surface.displacement[k]) / km);
      }
    const std::size_t dofs = none.solution.size();
    if (biological.solution.size() == dofs && mechanical.solution.size() == dofs)
      for (std::size_t i = 0; i < dofs; ++i)
        {
          r.per_biological_dofs.push_back((biological.solution[i] - none.solution[i]) / kb);
          r.per_mechanical_dofs.push_back((mechanical.solution[i] - none.solution[i]) / km);
        }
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
    for (const double I : r.stimulus_integral)
      d.push_back(kb * r.growth_window_s + km * I); // Δϑ = k_b·t_active + k_m ∫⟨p⟩dt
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
