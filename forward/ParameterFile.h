// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Reading deal.II .prm files with one-line error messages that name the file, line and parameter.

#include "forward/io/InputError.h"

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace jointcal
{
  // Parses FILE into prm; malformed lines or values become an InputError "FILE:LINE: ...".
  void parse_parameter_file(dealii::ParameterHandler &prm, const std::string &file);
  void parse_parameter_text(dealii::ParameterHandler &prm, const std::string &text);

  // Range checks: throw InputError "parameter 'SECTION/NAME' = VALUE must ...".
  // The number a whole string spells (nan and inf included: callers check finiteness); false if none.
  bool parse_number(const std::string &text, double &value);
  void require_positive(const char *name, double value);
  void require_nonnegative(const char *name, double value);
  void require_open_interval(const char *name, double value, double low, double high);
  void require_closed_interval(const char *name, double value, double low, double high);
} // namespace jointcal
