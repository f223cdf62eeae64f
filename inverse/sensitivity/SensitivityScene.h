// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// A model as the sensitivity analysis sees it: named parameters (each with a default, so that a
// range file varies only some of them), named scalar observables with units, optionally one
// functional observable sampled at fixed times, and one evaluation: parameter values → observables.
// Evaluations are pure functions of their point, so they can run in any order, on any MPI rank,
// and be read back from a journal.

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace jointcal
{
  struct Observable
  {
    std::string name, unit;
  };

  // A curve observed at fixed times (e.g. the peak-normalised indentation force).
  struct FunctionalObservable
  {
    std::string name, unit;
    std::vector<double> times_s;
    bool empty() const { return times_s.empty(); }
  };

  using ParameterValues = std::map<std::string, double>; // name → value; absent: the scene's default

  class SensitivityScene
  {
  public:
    virtual ~SensitivityScene() = default;
    virtual std::string name() const = 0;
    virtual std::string level() const = 0;
    virtual std::vector<std::string> parameters() const = 0; // every parameter the scene knows
    // Parameters this level does not depend on (their indices are zero by construction).
    virtual std::vector<std::string> unseen() const { return {}; }
    virtual std::vector<Observable> observables() const = 0;
    virtual FunctionalObservable functional() const { return {}; }
    // The scalar observables, then the functional one at its times. Throws (InputError,
    // SolverFailure) with the reason when the point cannot be evaluated.
    virtual std::vector<double> evaluate(const ParameterValues &p) const = 0;
    // Everything besides the point that changes a result (the journal's identity).
    virtual nlohmann::json inputs() const = 0;
    // The default ranges (CSV text of ParameterRange's layout) and where they come from.
    virtual std::string default_ranges() const = 0;
    virtual std::string default_ranges_source() const = 0;
    // Points sharing a key share costly work (the humerus scene's response cycles): the pool keeps
    // them on one rank. "" when every point stands alone.
    virtual std::string shared_work(const ParameterValues &) const { return ""; }
    // What a set of points will cost, said before the run starts ("" when cheap). Called on every
    // MPI rank; it may do (and time) the shared work of the pool's first round.
    virtual std::string plan(const std::vector<ParameterValues> &) const { return ""; }
    // Exact indices of analytic test functions: {"first_order": {P: v}, "total": {P: v}}, else null.
    virtual nlohmann::json exact_indices() const { return nullptr; }
  };
} // namespace jointcal
