// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Every input that changes a result, as named JSON values: the identity a journal is written
// with and checked against on --resume. A journal of other inputs is refused with the first
// value that differs ("solver.time_step_s is 0.05 in the journal, 0.01 now").

#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/SolverParameters.h"
#include "forward/humerus/HumerusCycleScene.h"
#include "forward/indentation/IndentationModel.h"

#include <nlohmann/json.hpp>

#include <string>

namespace jointcal
{
  nlohmann::json identity(const MaterialParameters &m);
  nlohmann::json identity(const GrowthParameters &g);
  nlohmann::json identity(const SolverParameters &s);     // every setting but the verbosity
  nlohmann::json identity(const HumerusCycleParameters &p); // the mesh by its hash
  nlohmann::json identity(const IndentationFeOptions &o);

  // "mesh hash" for a file, "(none)" for an empty name.
  std::string hash_or_none(const std::string &file);

  // The first difference between two identities, as "PATH is A in the journal, B now"; empty if equal.
  std::string first_difference(const nlohmann::json &journal, const nlohmann::json &now);
} // namespace jointcal
