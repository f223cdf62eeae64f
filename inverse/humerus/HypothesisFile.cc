// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/HypothesisFile.h"

#include "forward/ParameterFile.h"
#include "forward/io/InputError.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace jointcal
{
  std::vector<Hypothesis> read_hypotheses(const std::string &file)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file + ": cannot open the list of hypotheses");
    const std::filesystem::path folder = std::filesystem::path(file).parent_path();
    std::vector<Hypothesis> list;
    std::string text;
    for (std::size_t line = 1; std::getline(in, text); ++line)
      {
        const std::string at = file + ":" + std::to_string(line) + ": ";
        text = text.substr(0, text.find('#'));
        std::istringstream cells(text);
        std::vector<std::string> column;
        for (std::string c; cells >> c;)
          column.push_back(c);
        if (column.empty())
          continue;
        if (column.size() < 3)
          throw InputError(at + "expected NAME CONFIGURATION FREE (3 columns), found " + std::to_string(column.size()));
        Hypothesis h;
        h.name = column[0];
        if (!std::all_of(h.name.begin(), h.name.end(),
                         [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_'; }))
          throw InputError(at + "the name '" + h.name + "' may hold only letters, digits, '-' and '_'");
        for (const auto &other : list)
          if (other.name == h.name)
            throw InputError(at + "the name '" + h.name + "' is given twice");
        if (column[1] != "-")
          {
            const std::filesystem::path config = std::filesystem::path(column[1]).is_absolute()
                                                   ? std::filesystem::path(column[1])
                                                   : folder / column[1];
            if (!std::filesystem::is_regular_file(config))
              throw InputError(at + "no configuration file " + config.string());
            h.configuration = config.string();
          }
        std::istringstream names(column[2]);
        for (std::string name; std::getline(names, name, ',');)
          if (!name.empty())
            h.free.push_back(name);
        for (std::size_t c = 3; c < column.size(); ++c)
          {
            const std::string key = "km-range=";
            if (column[c].rfind(key, 0) != 0)
              throw InputError(at + "unknown setting '" + column[c] + "' (known: km-range=LOWER,UPPER)");
            std::istringstream range(column[c].substr(key.size()));
            for (std::string v; std::getline(range, v, ',');)
              {
                double x = 0;
                if (!parse_number(v, x))
                  throw InputError(at + "km-range: '" + v + "' is not a number");
                h.km_range.push_back(x);
              }
            if (h.km_range.size() != 2 || !(h.km_range[0] > 0) || !(h.km_range[1] > h.km_range[0]))
              throw InputError(at + "km-range: give two positive rates, lower < upper");
          }
        list.push_back(h);
      }
    if (list.empty())
      throw InputError(file + ": no hypothesis (one per line: NAME CONFIGURATION FREE)");
    return list;
  }
} // namespace jointcal
