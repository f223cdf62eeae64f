// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/CurveColumns.h"

#include "forward/ParameterFile.h"
#include "forward/io/CsvCells.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace jointcal
{
  namespace
  {
    struct QuantityNames
    {
      CurveQuantity quantity;
      std::vector<std::string> names;       // lower case; the first `primary` are preferred
      std::size_t primary;
      std::map<std::string, double> units; // lower case, µ written as u
      const char *known, *example;
    };

    const QuantityNames quantities[] = {
      {CurveQuantity::time,
       {"time", "elapsed time", "test time", "total time", "time elapsed", "step time", "running time"},
       1,
       {{"s", 1.0}, {"sec", 1.0}, {"secs", 1.0}, {"second", 1.0}, {"seconds", 1.0}, {"ms", 1e-3}, {"msec", 1e-3},
        {"min", 60.0}},
       "s, sec, ms, min", "s"},
      {CurveQuantity::depth,
       {"depth", "indentation", "displacement", "indentation depth", "disp", "extension", "position", "crosshead"},
       3,
       {{"um", 1.0}, {"micron", 1.0}, {"microns", 1.0}, {"nm", 1e-3}, {"mm", 1e3}, {"m", 1e6}},
       "um, nm, mm, m", "um"},
      {CurveQuantity::force,
       {"force", "load", "normal force"},
       2,
       {{"nn", 1.0}, {"un", 1e3}, {"mn", 1e6}, {"n", 1e9}, {"kn", 1e12}, {"g", gram_force_nN}, {"gf", gram_force_nN},
        {"kg", 1e3 * gram_force_nN}, {"kgf", 1e3 * gram_force_nN}},
       "nN, uN, mN, N, kN, g, kg (grams- and kilograms-force)", "uN"},
    };

    std::string trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t");
      const auto e = s.find_last_not_of(" \t");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    }

    // The name without a trailing channel number or full stop: `load 2` and `disp.` name load and disp.
    std::string without_channel(std::string name)
    {
      while (!name.empty() && (std::isdigit(static_cast<unsigned char>(name.back())) || name.back() == '.'))
        name.pop_back();
      return trim(name);
    }

    const QuantityNames *named(const std::string &name)
    {
      for (const std::string &n : {name, without_channel(name)})
        for (const auto &q : quantities)
          if (std::find(q.names.begin(), q.names.end(), n) != q.names.end())
            return &q;
      return nullptr;
    }

    const QuantityNames &of(CurveQuantity q) { return quantities[unsigned(q)]; }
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

  NameAndUnit split_name_and_unit(const std::string &cell)
  {
    const std::string c = trim(cell);
    for (const auto &[open, close] : {std::pair<char, char>{'(', ')'}, std::pair<char, char>{'[', ']'}})
      if (!c.empty() && c.back() == close)
        {
          const auto b = c.rfind(open);
          if (b != std::string::npos)
            return {lower_case(trim(c.substr(0, b))), ascii_micro(trim(c.substr(b + 1, c.size() - b - 2)))};
        }
    if (named(lower_case(c)))
      return {lower_case(c), ""};
    const auto underscore = c.rfind('_');
    if (underscore == std::string::npos)
      return {lower_case(c), ""};
    return {lower_case(c.substr(0, underscore)), ascii_micro(c.substr(underscore + 1))};
  }

  std::string bare_unit(const std::string &cell)
  {
    std::string u = trim(csv_trim(cell));
    if (u.size() >= 2 && ((u.front() == '(' && u.back() == ')') || (u.front() == '[' && u.back() == ']')))
      u = trim(u.substr(1, u.size() - 2));
    return ascii_micro(u);
  }

  std::optional<CurveQuantity> quantity_named(const std::string &name)
  {
    const QuantityNames *q = named(lower_case(trim(name)));
    return q ? std::optional<CurveQuantity>(q->quantity) : std::nullopt;
  }

  bool names_curve_quantity(const std::string &cell) { return quantity_named(split_name_and_unit(cell).name).has_value(); }

  bool is_primary_name(const std::string &name)
  {
    const std::string n = lower_case(trim(name));
    for (const std::string &candidate : {n, without_channel(n)})
      for (const auto &q : quantities)
        if (std::find(q.names.begin(), q.names.begin() + q.primary, candidate) != q.names.begin() + q.primary)
          return true;
    return false;
  }

  bool is_unit_of(const CurveQuantity q, const std::string &unit) { return of(q).units.count(lower_case(unit)) > 0; }

  double unit_factor(const CurveQuantity q, const std::string &unit, const std::string &column, const std::string &at)
  {
    const QuantityNames &n = of(q);
    if (unit.empty())
      throw InputError(at + "column '" + column + "' has no unit (e.g. " + n.names.front() + "_" + n.example + " or " +
                       n.names.front() + " (" + n.example + "), or a units row under the names)");
    const auto u = n.units.find(lower_case(unit));
    if (u == n.units.end())
      throw InputError(at + "unknown unit '" + unit + "' in column '" + column + "' (known: " + n.known + ")");
    return u->second;
  }

  std::array<std::string, 3> parse_column_choice(const std::string &list)
  {
    std::array<std::string, 3> chosen;
    std::stringstream ss(list);
    for (std::string item; std::getline(ss, item, ',');)
      {
        const auto equals = item.find('=');
        const std::string key = lower_case(trim(item.substr(0, equals)));
        const std::string value = equals == std::string::npos ? "" : trim(item.substr(equals + 1));
        const auto q = std::find_if(std::begin(quantities), std::end(quantities),
                                    [&](const QuantityNames &n) { return key == to_string(n.quantity); });
        if (q == std::end(quantities) || value.empty())
          throw InputError("option --columns: '" + trim(item) + "' is not QUANTITY=NAME with QUANTITY time, depth or "
                           "force (e.g. --columns force='Load 2')");
        std::string &c = chosen[unsigned(q->quantity)];
        if (!c.empty())
          throw InputError("option --columns: " + key + " is chosen twice");
        c = value;
      }
    return chosen;
  }
} // namespace jointcal
