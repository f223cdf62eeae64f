// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/CurveColumns.h"

#include "forward/ParameterFile.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <utility>
#include <vector>

namespace jointcal
{
  namespace
  {
    struct QuantityNames
    {
      CurveQuantity quantity;
      std::vector<std::string> names;       // lower case
      std::map<std::string, double> units; // µ written as u
      const char *known, *example;
    };

    const QuantityNames quantities[] = {
      {CurveQuantity::time, {"time"}, {{"s", 1.0}, {"ms", 1e-3}}, "s, ms", "s"},
      {CurveQuantity::depth, {"depth", "indentation", "displacement"},
       {{"um", 1.0}, {"nm", 1e-3}, {"mm", 1e3}, {"m", 1e6}}, "um, nm, mm, m", "um"},
      {CurveQuantity::force, {"force", "load"}, {{"nN", 1.0}, {"uN", 1e3}, {"mN", 1e6}, {"N", 1e9}}, "nN, uN, mN, N", "uN"},
    };

    std::string lower(std::string s)
    {
      std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
      return s;
    }

    std::string trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t");
      const auto e = s.find_last_not_of(" \t");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    }

    // The name and unit of a header cell: `name (unit)`, `name [unit]` or `name_unit`.
    struct NameAndUnit
    {
      std::string name, unit;
    };

    NameAndUnit split_name_and_unit(const std::string &cell)
    {
      const std::string c = trim(cell);
      for (const auto &[open, close] : {std::pair<char, char>{'(', ')'}, std::pair<char, char>{'[', ']'}})
        if (!c.empty() && c.back() == close)
          {
            const auto b = c.rfind(open);
            if (b != std::string::npos)
              return {lower(trim(c.substr(0, b))), ascii_micro(trim(c.substr(b + 1, c.size() - b - 2)))};
          }
      const auto underscore = c.rfind('_');
      if (underscore == std::string::npos)
        return {lower(c), ""};
      return {lower(c.substr(0, underscore)), ascii_micro(c.substr(underscore + 1))};
    }

    const QuantityNames *named(const std::string &name)
    {
      for (const auto &q : quantities)
        if (std::find(q.names.begin(), q.names.end(), name) != q.names.end())
          return &q;
      return nullptr;
    }
  } // namespace

  std::string ascii_micro(const std::string &unit)
  {
    std::string out;
    for (std::size_t i = 0; i < unit.size(); ++i)
      {
        const unsigned char c = static_cast<unsigned char>(unit[i]);
        const unsigned char next = i + 1 < unit.size() ? static_cast<unsigned char>(unit[i + 1]) : 0;
        if ((c == 0xC2 && next == 0xB5) || (c == 0xCE && next == 0xBC))
          out += 'u', ++i;
        else if (c == 0xB5)
          out += 'u';
        else
          out += char(c);
      }
    return out;
  }

  const char *to_string(const CurveQuantity q)
  {
    return q == CurveQuantity::time ? "time" : q == CurveQuantity::depth ? "depth" : "force";
  }

  bool names_curve_quantity(const std::string &cell)
  {
    return named(split_name_and_unit(cell).name) != nullptr || named(lower(trim(cell))) != nullptr;
  }

  std::optional<CurveColumn> curve_column(const std::string &cell, const std::string &at)
  {
    const NameAndUnit n = split_name_and_unit(cell);
    const QuantityNames *q = named(n.name);
    const QuantityNames *bare = q ? nullptr : named(lower(trim(cell)));
    if (bare || (q && n.unit.empty()))
      {
        const QuantityNames &b = bare ? *bare : *q;
        throw InputError(at + "column '" + ascii_micro(trim(cell)) + "' has no unit (e.g. " + b.names.front() + "_" +
                         b.example + " or " + b.names.front() + " (" + b.example + "))");
      }
    if (!q)
      return std::nullopt;
    const auto u = q->units.find(n.unit);
    if (u == q->units.end())
      throw InputError(at + "unknown unit '" + n.unit + "' in column '" + ascii_micro(trim(cell)) + "' (known: " +
                       q->known + ")");
    return CurveColumn{q->quantity, u->second};
  }
} // namespace jointcal
