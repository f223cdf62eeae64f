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
} // namespace jointcal
