// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/io/RunRecord.h"

#include <deal.II/base/revision.h>

#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace jointcal
{
  std::string file_hash(const std::string &file)
  {
    std::ifstream in(file, std::ios::binary);
    std::uint64_t h = 1469598103934665603ull;
    for (std::istreambuf_iterator<char> c(in), end; c != end; ++c)
      h = (h ^ static_cast<unsigned char>(*c)) * 1099511628211ull;
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
  }

  // Bare when it has no special characters, else in single quotes (a quote inside as '\'').
  std::string shell_quoted(const std::string &argument)
  {
    const std::string plain = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%";
    if (!argument.empty() && argument.find_first_not_of(plain) == std::string::npos)
      return argument;
    std::string quoted = "'";
    for (const char c : argument)
      quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
  }

  std::string invocation()
  {
    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    std::string line, argument;
    for (char c; in.get(c);)
      if (c != '\0')
        argument += c;
      else
        {
          line += (line.empty() ? "" : " ") + shell_quoted(argument);
          argument.clear();
        }
    return line;
  }

  std::string run_date_utc()
  {
    char date[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return date;
  }

  void write_run_record(dealii::HDF5::File &file, const std::string &result_type)
  {
    file.set_attribute("result_type", result_type);
    file.set_attribute("command_line", invocation());
    file.set_attribute("version", std::string("jointcal 0.1 (deal.II ") + DEAL_II_PACKAGE_VERSION + ")");
    file.set_attribute("date", run_date_utc());
  }

  void write_file_hash(dealii::HDF5::Group &group, const std::string &name, const std::string &path)
  {
    std::error_code error;
    if (!path.empty() && std::filesystem::is_regular_file(path, error))
      group.set_attribute(name + "_fnv1a64", file_hash(path));
  }
} // namespace jointcal
