// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The verification scenes with exact solutions: each run returns its errors, each with the
// tolerance that its default discretisation must meet (used by tests, the CLI and the benchmark).

#include "forward/BiphasicSolver.h"

#include <string>
#include <vector>

namespace jointcal
{
  struct VerificationCheck
  {
    std::string quantity; // what is compared, with its normalisation
    double error;
    double tolerance;
    bool passed() const { return error <= tolerance; }
  };

  struct VerificationReport
  {
    std::string scene;
    std::string description;
    std::vector<VerificationCheck> checks;
    SolverStatistics statistics;
    double seconds = 0;
    dealii::types::global_dof_index dofs = 0;
    bool passed() const;
    const VerificationCheck &check(const std::string &quantity) const;
  };

  struct VerificationOptions
  {
    unsigned int refinement = 1;   // elements along each refined direction × this factor
    double time_step_factor = 1.0; // time step × this factor
    std::string output_directory;  // if set: NAME.h5 (every output time) and NAME-NNNN.vtu there
  };

  std::vector<std::string> verification_names();
  // Throws InputError for an unknown name.
  VerificationReport verify(const std::string &name, const VerificationOptions &options = {});
} // namespace jointcal
