// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/io/InputError.h"

namespace jointcal
{
  namespace
  {
    std::string without_control_characters(const std::string &text)
    {
      std::string out;
      for (const char c : text)
        if (c == '\n')
          out += "\\n";
        else if (c == '\r')
          out += "\\r";
        else if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == '\x7f')
          {
            static const char hex[] = "0123456789abcdef";
            out += "\\x";
            out += hex[static_cast<unsigned char>(c) >> 4];
            out += hex[static_cast<unsigned char>(c) & 0xf];
          }
        else
          out += c;
      return out;
    }
  } // namespace

  InputError::InputError(const std::string &what) : std::runtime_error(without_control_characters(what)) {}
} // namespace jointcal
