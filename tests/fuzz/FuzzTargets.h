// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The readers the fuzzer drives, one target each: its seeds (real files read in place, truncated to
// a few hundred kB so that each input runs fast, or generated) and how one input file is read.
// A target's read returns an empty string when the reader accepted the file and its result is
// sound, else what is wrong with the result (a NaN or inf the reader let through, sizes that
// disagree); bad input is expected to throw InputError.

#include <functional>
#include <string>
#include <vector>

namespace jointcal
{
  struct FuzzTarget
  {
    std::string name;
    std::string extension; // of the temporary input file
    std::function<std::vector<std::string>()> seeds;
    std::function<std::string(const std::string &file)> read;
  };

  // What is wrong with an InputError's message about file: empty if it is one line naming the file.
  std::string message_problem(const std::string &message, const std::string &file);

  // source_dir: the repository (its data/, configs/ and tests/fuzz/seeds seed the targets).
  std::vector<FuzzTarget> fuzz_targets(const std::string &source_dir);
} // namespace jointcal
