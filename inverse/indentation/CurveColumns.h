// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The columns of an indentation curve named in a header: which quantity a header cell names (time,
// depth or force, with the names instruments and testing machines use: `Elapsed Time`, `Disp`,
// `Load 2`, ...; a trailing channel number is ignored) and the factor from its unit to the
// internal ones (s, µm, nN). A cell gives its unit as `name_unit`, `name (unit)` or `name [unit]`,
// or a units row under the names gives it alone (`Sec`, `(mm)`, `[N]`). Names and units are
// case-blind; µ may be written in UTF-8 (µ or μ), as the Latin-1 byte 0xB5, or as `u`; `g` and
// `kg` are a load cell's grams- and kilograms-force.

#include <array>
#include <optional>
#include <string>

namespace jointcal
{
  constexpr double gram_force_nN = 9.80665e6; // a load cell's gram-force: 1 gf = 9.80665 mN

  enum class CurveQuantity
  {
    time,
    depth,
    force
  };
  const char *to_string(CurveQuantity q);

  // The text with µ in UTF-8 (U+00B5 micro sign, U+03BC Greek mu) or Latin-1 (0xB5) written as u.
  std::string ascii_micro(const std::string &text);

  // A header cell's name (lower case, blanks trimmed) and unit (µ as u; empty when the cell gives none).
  struct NameAndUnit
  {
    std::string name, unit;
  };
  NameAndUnit split_name_and_unit(const std::string &cell);
  // A units row's cell: the unit alone, or in parentheses or brackets.
  std::string bare_unit(const std::string &cell);

  // The quantity a name means, if any.
  std::optional<CurveQuantity> quantity_named(const std::string &name);
  // Whether a header cell names one of the three quantities, ignoring its unit.
  bool names_curve_quantity(const std::string &cell);
  // Whether a name is one of the plain ones (time; depth, indentation, displacement; force, load),
  // preferred to the testing machines' synonyms where both name a quantity.
  bool is_primary_name(const std::string &name);
  // Whether unit is one of q's.
  bool is_unit_of(CurveQuantity q, const std::string &unit);
  // The factor from unit to q's internal unit. Throws InputError "<at>unknown unit 'U' in column
  // 'C' (known: ...)", or "<at>column 'C' has no unit (e.g. ...)" for an empty unit.
  double unit_factor(CurveQuantity q, const std::string &unit, const std::string &column, const std::string &at);

  // The columns chosen by name, `time=NAME,depth=NAME,force=NAME` (any of them; empty: not chosen).
  // Throws InputError "option --columns: ..." for a malformed list.
  std::array<std::string, 3> parse_column_choice(const std::string &list);
} // namespace jointcal
