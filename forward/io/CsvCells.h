// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The cell-level pieces every CSV reader of the project shares: splitting a line into trimmed
// cells and reading a finite number with a "FILE:LINE: column 'C': ..." message when it is not one.

#include <fstream>
#include <istream>
#include <string>
#include <vector>

namespace jointcal
{
  std::string csv_trim(const std::string &s);                       // without surrounding blanks and quotes
  std::string lower_case(std::string s);                            // ASCII letters in lower case (names, units)
  // Cells of a delimited line, trimmed of blanks and quotes.
  std::vector<std::string> split_cells(const std::string &line, char delimiter);
  std::vector<std::string> split_csv_line(const std::string &line); // split_cells(line, ',')
  std::string csv_where(const std::string &file, std::size_t line); // "FILE:LINE: "
  // The next line that is neither blank nor a '#' comment; line_no counts every line read. False at the end.
  bool next_csv_line(std::istream &in, std::string &text, std::size_t &line_no);
  // Opens a CSV file into in and reads its header row (the first line that is neither blank nor a
  // comment) into text and its cells; throws InputError "FILE: cannot open the file" or
  // "FILE: empty file (no header row)". line_no is then the header's line.
  std::vector<std::string> open_csv(std::ifstream &in, const std::string &file, std::string &text, std::size_t &line_no);
  // The cells of a data line, as many as the header has, else InputError "<at>N cells, the header has M".
  std::vector<std::string> csv_row(const std::string &text, std::size_t header_cells, const std::string &at);
  // The finite number in cell; throws InputError "<at>column '<column>': '<cell>' is not a number"
  // (or "is not finite" for nan and inf).
  double csv_number(const std::string &cell, const std::string &column, const std::string &at);
} // namespace jointcal
