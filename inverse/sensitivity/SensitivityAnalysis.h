// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// A sensitivity analysis end to end: the method's design over the parameter ranges, its
// evaluations through the pool (journaled, spread over MPI ranks), and its indices, written into
// one result tree (ResultTree.h) that the printout, the JSON summary and the HDF5 result share.
// Layout of the tree: data/README.md, "Sensitivity result".

#include "inverse/EvaluationPool.h"
#include "inverse/sensitivity/ParameterRange.h"
#include "inverse/sensitivity/SensitivityScene.h"
#include "forward/Words.h"

#include <cstdint>
#include <limits>
#include <optional>

namespace jointcal
{
  // local: elasticities and the Fisher information at the nominal point; oat: one-at-a-time
  // sweeps; morris: elementary effects; sobol: variance-based indices (Saltelli).
  enum class SensitivityMethod
  {
    local,
    oat,
    morris,
    sobol
  };
  inline const Words<SensitivityMethod> &sensitivity_methods()
  {
    static const Words<SensitivityMethod> words{{"local", SensitivityMethod::local},
                                                {"oat", SensitivityMethod::oat},
                                                {"morris", SensitivityMethod::morris},
                                                {"sobol", SensitivityMethod::sobol}};
    return words;
  }

  struct SensitivityOptions
  {
    SensitivityMethod method = SensitivityMethod::sobol;
    std::optional<unsigned int> samples; // sobol: base samples N (default 1024); oat: points per parameter (default 9)
    unsigned int trajectories = 20; // morris: R
    unsigned int levels = 4;        // morris: grid levels p
    std::uint64_t seed = 1;         // morris trajectories and every bootstrap
    unsigned int bootstrap = 1000;  // resamples of the 95 % intervals
    double step = 0.02;             // local: the relative step h in ln θ (and h/2)
    double noise = 0.01;            // local: relative noise of every observation, for the Fisher information
    double max_seconds = std::numeric_limits<double>::infinity(); // stop starting evaluations after this
    bool progress = true;

    void validate() const;          // InputError naming the option
    unsigned int base_samples() const; // samples, or the method's default
  };

  // The result tree (complete = false when the time limit stopped it: then it has no indices).
  // evaluations (out): the design points (parameter values) and their outputs, for the HDF5 file.
  nlohmann::json run_sensitivity(const SensitivityScene &scene, const std::vector<ParameterRange> &ranges,
                                 const SensitivityOptions &options, EvaluationPool &pool, nlohmann::json &evaluations);

  // The printout of a result tree.
  void print_sensitivity(const nlohmann::json &tree, std::FILE *out);
} // namespace jointcal
