// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Fitting every curve on its own (`fit-permeability --each`): each curve of each file is read,
// prepared and fitted with each solid model given (the one the data support kept when several are
// compared), over threads and MPI ranks. A file or curve that fails is a row with its message and
// does not stop the others. Finished rows go to a journal round by round (EvaluationJournal.h), so
// an interrupted run resumes without refitting them. The rows and the group statistics of each
// estimate are one result tree (ResultTree.h): the HDF5 result, the JSON summary and the CSV table
// are all drawn from it.

#include "inverse/indentation/IndentationCurve.h"
#include "inverse/indentation/PermeabilityFit.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace jointcal
{
  // What to read and how to prepare it.
  struct CurveSources
  {
    std::vector<std::string> files;   // curve files (directories expanded: curve_files_in)
    CurveMetadata defaults;           // radius and thickness of every curve
    std::string metadata;             // JSON sidecar (empty: none)
    std::array<std::string, 3> columns; // chosen by name (empty: from the header and the data)
    CurveCorrections corrections;
    std::size_t min_hold = 10;
  };

  struct EachCurveSettings
  {
    CurveSources sources;
    MaterialParameters start;
    std::vector<PermeabilityFitOptions> models; // one per solid model, compared on each curve
    unsigned int threads = 1;                   // curves fitted at once on each rank
    std::string journal;                        // finished rows (empty: none)
    nlohmann::json identity;                    // the journal's: every setting that changes a row
    bool resume = false, progress = true;
  };

  // The files of paths, a directory standing for its regular files (sorted by name; hidden files
  // skipped). Throws InputError "DIR: no files" for an empty directory.
  std::vector<std::string> curve_files_in(const std::vector<std::string> &paths);

  // The result tree: "rows" (one per curve, or per file that could not be read, in file and curve
  // order: file, curve, status fitted | not converged | failed, message, model, estimates with
  // their 95 % intervals, RMS, lag-1 autocorrelation, notes, warnings, seconds, and the fitted
  // and measured curve for the figure), "group_statistics" of each estimate over the fitted rows
  // and "counts". Every rank must call it; every rank gets the tree.
  nlohmann::json fit_each_curve(const EachCurveSettings &s);

  // The group statistics of each estimate over the rows fitted: n, mean, SD and the 95 % interval
  // of the mean (Student t); K0, the moduli, D, k and the Prony times on the log scale (mean and
  // interval as geometric, SD in decades), the others (ν, weights) linear.
  nlohmann::json each_curve_statistics(const nlohmann::json &rows);

  // The rows as CSV, one per curve: file, curve, status, model, each estimate with its 95 %
  // interval (unit in the column name), RMS, lag-1 autocorrelation, notes, warnings, message.
  void write_each_curve_table(const std::string &file, const nlohmann::json &tree);
  // The printout: one line per curve, then the group statistics.
  void print_each_curve_fits(const nlohmann::json &tree, std::FILE *out);
} // namespace jointcal
