// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/ParameterFile.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace jointcal
{
  namespace
  {
    // deal.II's parser messages run over several lines; keep the informative part on one.
    std::string one_line(const std::string &text)
    {
      std::string info = text;
      const auto pos = info.find("Additional information:");
      if (pos != std::string::npos)
        info = info.substr(pos + std::string("Additional information:").size());
      const auto stack = info.find("Stacktrace:");
      if (stack != std::string::npos)
        info = info.substr(0, stack);
      std::string out;
      bool space = false;
      for (char c : info)
        {
          if (c == '\n' || c == '\t' || c == ' ' || c == '-')
            {
              if (c == '-' && !space && !out.empty())
                out += c;
              else
                space = !out.empty();
              continue;
            }
          if (space)
            out += ' ';
          space = false;
          out += c;
        }
      // "Line <N> of file <F>: what" → "F:N: what" (read without std::regex, which recurses once per
      // character and overflows the stack on the long values a message quotes)
      const std::string line_mark = "Line <", file_mark = "> of file <", what_mark = ">: ";
      if (out.rfind(line_mark, 0) != 0)
        return out;
      const auto line_end = out.find(file_mark, line_mark.size());
      const auto file_end = line_end == std::string::npos ? line_end : out.find(what_mark, line_end + file_mark.size());
      if (file_end == std::string::npos || line_end == line_mark.size() ||
          out.find_first_not_of("0123456789", line_mark.size()) != line_end)
        return out;
      const std::size_t file_begin = line_end + file_mark.size();
      return out.substr(file_begin, file_end - file_begin) + ":" + out.substr(line_mark.size(), line_end - line_mark.size()) +
             ": " + out.substr(file_end + what_mark.size());
    }

    void parse_stream(dealii::ParameterHandler &prm, std::istream &in, const std::string &name)
    {
      try
        {
          prm.parse_input(in, name);
        }
      catch (const dealii::ExceptionBase &e)
        {
          const std::string what = one_line(e.what());
          throw InputError(what.rfind(name + ":", 0) == 0 ? what : name + ": " + what);
        }
    }
  } // namespace

  void parse_parameter_file(dealii::ParameterHandler &prm, const std::string &file)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file + ": cannot open parameter file");
    parse_stream(prm, in, file);
  }

  void parse_parameter_text(dealii::ParameterHandler &prm, const std::string &text)
  {
    std::istringstream in(text);
    parse_stream(prm, in, "<embedded parameters>");
  }

  namespace
  {
    [[noreturn]] void reject(const char *name, double value, const std::string &rule)
    {
      std::ostringstream s;
      s << "parameter '" << name << "' = " << value << " " << rule;
      throw InputError(s.str());
    }
  } // namespace

  bool parse_number(const std::string &text, double &value)
  {
    std::size_t used = 0;
    try
      {
        value = std::stod(text, &used);
      }
    catch (const std::exception &)
      {
        return false;
      }
    return used == text.size();
  }

  void require_positive(const char *name, double value)
  {
    if (!(value > 0.0) || !std::isfinite(value))
      reject(name, value, "must be a positive finite number");
  }

  void require_nonnegative(const char *name, double value)
  {
    if (!(value >= 0.0) || !std::isfinite(value))
      reject(name, value, "must be a non-negative finite number");
  }

  void require_closed_interval(const char *name, double value, double low, double high)
  {
    if (!(value >= low && value <= high))
      {
        std::ostringstream rule;
        rule << "must lie in [" << low << ", " << high << "]";
        reject(name, value, rule.str());
      }
  }

  void require_open_interval(const char *name, double value, double low, double high)
  {
    if (!(value > low && value < high))
      {
        std::ostringstream rule;
        rule << "must lie in (" << low << ", " << high << ")";
        reject(name, value, rule.str());
      }
  }
} // namespace jointcal
