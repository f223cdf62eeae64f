// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Checks of numeric command-line options, applied where an option is declared: every number must
// be finite and in its range, or the command is refused with a message naming the option
// ("--kb: must be a non-negative finite number, not 'nan'"). CLI11's own PositiveNumber and Range
// let NaN through, hence these.

#include "forward/ParameterFile.h" // parse_number
#include "forward/Words.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

namespace jointcal::checks
{
  // A finite number for which `ok` holds; `rule` says which ("a positive finite number"), `tag`
  // shows it in the help ("FLOAT:>0").
  inline CLI::Validator number(const std::string &rule, const std::string &tag, const std::function<bool(double)> &ok)
  {
    return CLI::Validator(
      [rule, ok](std::string &text) -> std::string {
        double value = 0;
        if (!parse_number(text, value) || !std::isfinite(value) || !ok(value))
          return "must be " + rule + ", not '" + text + "'";
        return {};
      },
      tag, rule);
  }

  inline CLI::Validator finite() { return number("a finite number", "finite", [](double) { return true; }); }
  inline CLI::Validator positive() { return number("a positive finite number", ">0", [](double x) { return x > 0; }); }
  inline CLI::Validator nonnegative()
  {
    return number("a non-negative finite number", ">=0", [](double x) { return x >= 0; });
  }
  // low <= x <= high
  inline CLI::Validator closed_interval(double low, double high)
  {
    std::ostringstream range;
    range << "[" << low << "," << high << "]";
    return number("a number in " + range.str(), range.str(), [low, high](double x) { return x >= low && x <= high; });
  }
} // namespace jointcal::checks

namespace jointcal
{
  // An option whose value is one of an enum's words; any other is refused naming the option and the
  // words it knows ("--fidelity: unknown value 'x' (known: closed-form, fe)").
  template <class E>
  CLI::Option *add_choice(CLI::App &cmd, const std::string &name, E &value, const Words<E> &words,
                          const std::string &description)
  {
    return cmd
      .add_option_function<std::string>(
        name,
        [&value, words, name](const std::string &text) {
          if (!from_word(words, text, value))
            throw CLI::ValidationError(name, "unknown value '" + text + "' (known: " + known_words(words) + ")");
        },
        description)
      ->type_name("WORD");
  }
} // namespace jointcal
