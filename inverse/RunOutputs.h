// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The files a command writes besides its printout, the same way for every command: a figure drawn
// by a reports/ script from the result file, the JSON summary (docs/design.md, Files), and the closing
// "wrote A, B, C" line.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace jointcal
{
  // Draws reports/SCRIPT (RESULT → FIGURE) unless figure is empty; adds the figure to outputs when
  // drawn, else warns on stderr (the figure needs python3-matplotlib and python3-h5py).
  void draw_report_figure(const std::string &script, const std::string &result, const std::string &figure,
                          std::vector<std::string> &outputs);
  // Writes summary with "outputs" (the other files of the run) to file, then adds file to outputs;
  // throws InputError "FILE: cannot write the summary".
  void write_json_summary(const std::string &file, nlohmann::json summary, std::vector<std::string> &outputs);
  void print_outputs(const std::vector<std::string> &outputs); // "wrote A, B, C" on stdout
  nlohmann::json finite_or_null(double value);                  // JSON has no NaN or inf
} // namespace jointcal
