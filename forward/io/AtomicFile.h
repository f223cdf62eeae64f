// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Output files are complete or absent: each is written under a temporary name in its own
// directory and renamed into place when done (rename is atomic within a file system), so a run
// killed while writing leaves the previous file, or none, never half of one. And a command checks
// its output paths before long work starts.

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace jointcal
{
  // Calls write(TEMPORARY), then renames TEMPORARY to file; on an exception the temporary is
  // removed and the exception passed on. Throws InputError "FILE: cannot write ..." if the rename fails.
  void write_atomically(const std::string &file, const std::function<void(const std::string &temporary)> &write);
  // The same for a text file: write(out) puts its contents on the stream (binary: no newline
  // translation). Throws InputError "FILE: cannot write the file" on an I/O error (a full disk).
  void write_text_atomically(const std::string &file, const std::function<void(std::ostream &out)> &write,
                             bool binary = false);

  // Throws InputError "OPTION FILE: ..." when file cannot be created (missing or unwritable
  // directory) or its file system has less than `bytes` free; creates nothing.
  void require_writable(const std::string &option, const std::string &file, std::uintmax_t bytes = 64u << 20);
  void require_writable(const std::vector<std::pair<std::string, std::string>> &outputs); // (option, file)
} // namespace jointcal
