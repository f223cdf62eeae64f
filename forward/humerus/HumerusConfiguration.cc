#include "forward/humerus/HumerusConfiguration.h"

#include "forward/ParameterFile.h"
#include "forward/io/InputIdentity.h"

namespace jointcal
{
  HumerusConfiguration humerus_defaults()
  {
    HumerusConfiguration c;
    c.growth.law = GrowthLawKind::pressure;
    c.solver.adaptive_time_step = false;
    c.solver.reuse_factorisation = true;
    return c;
  }

  HumerusConfiguration read_humerus_configuration(const std::string &config)
  {
    const HumerusConfiguration defaults = humerus_defaults();
    dealii::ParameterHandler prm;
    MaterialParameters::declare(prm, defaults.material);
    GrowthParameters::declare(prm, defaults.growth);
    SolverParameters::declare(prm, defaults.solver);
    HumerusLoading::declare(prm, defaults.loading);
    if (!config.empty())
      parse_parameter_file(prm, config);
    HumerusConfiguration c;
    try
      {
        c.material.parse(prm);
        c.growth.parse(prm);
        c.solver.parse(prm);
        c.loading.parse(prm);
      }
    catch (const InputError &e) // a value out of range: name the file too
      {
        throw InputError(config.empty() ? e.what() : config + ": " + e.what());
      }
    return c;
  }

  nlohmann::json identity(const HumerusConfiguration &c)
  {
    return {{"material", identity(c.material)}, {"growth", identity(c.growth)}, {"solver", identity(c.solver)}};
  }
} // namespace jointcal
