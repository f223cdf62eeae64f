// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The columns of an indentation curve named in a header row: which quantity a header cell names
// (time, depth or force, with the instruments' synonyms) and the factor from its unit to the
// internal ones (s, µm, nN). A cell gives its unit as `name_unit`, `name (unit)` or `name [unit]`;
// µ may be written in UTF-8 (µ or μ), as the Latin-1 byte 0xB5, or as `u`; names are case-blind.

#include <optional>
#include <string>

namespace jointcal
{
  enum class CurveQuantity
  {
    time,
    depth,
    force
  };
  const char *to_string(CurveQuantity q);

  struct CurveColumn
  {
    CurveQuantity quantity;
    double factor = 1; // to s, µm or nN
  };

  // The text with µ in UTF-8 (U+00B5 micro sign, U+03BC Greek mu) or Latin-1 (0xB5) written as u.
  std::string ascii_micro(const std::string &text);
  // Whether a header cell names one of the three quantities, ignoring its unit.
  bool names_curve_quantity(const std::string &cell);
  // The quantity and unit factor of a header cell; nullopt when it names none of them (another
  // column of the export). Throws InputError "<at>unknown unit ..." or "<at>column ... has no unit".
  std::optional<CurveColumn> curve_column(const std::string &cell, const std::string &at);
} // namespace jointcal
