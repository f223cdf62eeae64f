// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// What every sensitivity method reports: an index with its 95 % interval, per parameter, for each
// observable the analysis reports. A reported observable is a set of model output columns: one for
// a scalar, all of a functional observable's times for its integrated index.

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace jointcal
{
  struct IndexEstimate
  {
    double value = std::numeric_limits<double>::quiet_NaN();
    double lower95 = std::numeric_limits<double>::quiet_NaN(), upper95 = std::numeric_limits<double>::quiet_NaN();
  };

  struct ReportedObservable
  {
    std::string name;
    std::vector<std::size_t> columns;
  };

  // index name (first_order, total, mu_star, ...) → one estimate per parameter
  using ParameterIndices = std::map<std::string, std::vector<IndexEstimate>>;

  // The model outputs of a design: outputs[row][column]; valid[row] false where the evaluation failed.
  struct DesignOutputs
  {
    std::vector<std::vector<double>> outputs;
    std::vector<bool> valid;
  };

  // The percentile 95 % interval of bootstrap replicates around an estimate.
  IndexEstimate percentile_interval(double value, std::vector<double> replicates);
} // namespace jointcal
