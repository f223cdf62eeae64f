#include "inverse/cli/SensitivityDemo.h"

#include "inverse/cli/SensitivityCommand.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace jointcal
{
  int run_sensitivity_demo(const std::string &directory, std::vector<std::string> &results)
  {
    std::filesystem::create_directories(directory);
    int status = 0;
    std::printf("\nsensitivity: Sobol' indices of the closed-form indentation (N = 512 base samples over "
                "configs/sensitivity-indentation.csv), then the local elasticities of the humerus growth at level (a) (cycles at dt = 0.05 s)\n");
    SensitivitySettings indentation;
    indentation.scene = "indentation";
    indentation.options.method = SensitivityMethod::sobol, indentation.options.samples = 512;
    indentation.output = directory + "/sensitivity-indentation.h5";
    indentation.summary = directory + "/sensitivity-indentation.json";
    indentation.quiet = true;
    status = std::max(status, run_sensitivity_command(indentation));
    results.push_back(indentation.output);

    SensitivitySettings humerus;
    humerus.scene = "humerus";
    humerus.options.method = SensitivityMethod::local;
    humerus.humerus.time_step_s = 0.05; // coarse cycles (21 steps): the demo's rates, not its accuracy
    humerus.output = directory + "/sensitivity-humerus.h5";
    humerus.summary = directory + "/sensitivity-humerus.json";
    humerus.quiet = true;
    status = std::max(status, run_sensitivity_command(humerus));
    results.push_back(humerus.output);
    return status;
  }
} // namespace jointcal
