#include "inverse/humerus/HumerusConfiguration.h"

#include "forward/ParameterFile.h"

namespace jointcal
{
  HumerusConfiguration read_humerus_configuration(const std::string &config)
  {
    dealii::ParameterHandler prm;
    MaterialParameters::declare(prm);
    GrowthParameters::declare(prm);
    SolverParameters::declare(prm);
    if (!config.empty())
      parse_parameter_file(prm, config);
    HumerusConfiguration c;
    c.material.parse(prm);
    c.growth.parse(prm);
    c.solver.parse(prm);
    if (config.empty())
      {
        c.growth.law = "pressure";
        c.solver.adaptive_time_step = false;
        c.solver.reuse_factorisation = true;
      }
    return c;
  }
  nlohmann::json identity(const HumerusConfiguration &c)
  {
    const auto &m = c.material;
    const auto &g = c.growth;
    const auto &s = c.solver;
    return {{"material", {m.shear_modulus, m.lame_lambda, m.initial_solid_fraction, m.initial_permeability,
                          m.fluid_viscosity, m.permeability_exponent}},
            {"growth", {g.law, g.biological_rate, g.mechanical_rate, g.consistent_volume}},
            {"solver", {s.time_step, s.adaptive_time_step, s.min_time_step, s.max_time_step, s.step_growth_factor,
                        s.easy_iterations, s.max_cutbacks, s.max_newton_iterations, s.residual_tolerance,
                        s.max_line_search_halvings, s.residual_line_search, s.reuse_factorisation,
                        s.max_contraction, s.krylov_iterations, s.krylov_tolerance, s.quadrature_order,
                        s.displacement_degree}}};
  }
} // namespace jointcal
