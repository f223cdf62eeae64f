// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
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
    return read_humerus_configuration(config.empty() ? std::vector<std::string>{} : std::vector<std::string>{config});
  }

  HumerusConfiguration read_humerus_configuration(const std::vector<std::string> &configs)
  {
    const HumerusConfiguration defaults = humerus_defaults();
    dealii::ParameterHandler prm;
    MaterialParameters::declare(prm, defaults.material);
    GrowthParameters::declare(prm, defaults.growth);
    SolverParameters::declare(prm, defaults.solver);
    HumerusLoading::declare(prm, defaults.loading);
    std::string files; // as an error names them
    for (const auto &config : configs)
      if (!config.empty())
        parse_parameter_file(prm, config), files += (files.empty() ? "" : " + ") + config;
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
        throw InputError(files.empty() ? e.what() : files + ": " + e.what());
      }
    return c;
  }

  nlohmann::json identity(const HumerusConfiguration &c)
  {
    return {{"material", identity(c.material)}, {"growth", identity(c.growth)}, {"solver", identity(c.solver)}};
  }
} // namespace jointcal
