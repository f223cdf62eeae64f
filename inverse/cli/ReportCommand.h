// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal report RESULT.h5 [-o F.html]`: the self-contained HTML page of any result file, drawn
// from the file alone by reports/html_report.py; and the index page of several results with each
// result's page beside it (RESULT.html), which `jointcal demo` writes.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace jointcal
{
  // Writes the page of result; on failure the script's one-line message is on stderr. Returns its
  // exit status (0 written, 2 a file it cannot read, other: python3-matplotlib or -h5py missing).
  int write_report(const std::string &result, const std::string &page);
  // Writes each result's page beside it and index linking them; 0 when every page was written.
  int write_report_index(const std::string &index, const std::vector<std::string> &results);
  void add_report_command(CLI::App &app, int &status);
} // namespace jointcal
