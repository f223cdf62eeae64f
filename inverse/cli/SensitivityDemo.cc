// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/SensitivityDemo.h"

#include "inverse/cli/SensitivityCommand.h"

#include <cstdio>
#include <filesystem>

namespace jointcal
{
  int run_sensitivity_demo(const std::string &directory, std::vector<std::string> &results)
  {
    std::filesystem::create_directories(directory);
    std::printf("\nsensitivity: Sobol' indices of the closed-form indentation (N = 512 base samples over "
                "configs/sensitivity-indentation.csv)\n");
    SensitivitySettings indentation;
    indentation.scene = "indentation";
    indentation.options.method = SensitivityMethod::sobol, indentation.options.samples = 512;
    indentation.output = directory + "/sensitivity-indentation.h5";
    indentation.summary = directory + "/sensitivity-indentation.json";
    indentation.quiet = true;
    const int status = run_sensitivity_command(indentation);
    results.push_back(indentation.output);
    return status;
  }
} // namespace jointcal
