// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Bad input reported to the user: one line, naming what is wrong and where. Control characters
// the message quotes from the input (a carriage return or NUL inside a cell) are written as
// escapes (\r, \x00), so that the message stays one line.

#include <stdexcept>
#include <string>

namespace jointcal
{
  struct InputError : std::runtime_error
  {
    explicit InputError(const std::string &what);
  };
} // namespace jointcal
