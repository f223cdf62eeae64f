// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The mutations of the readers' fuzzer: byte-level (bit flips, inserted, deleted and duplicated
// bytes, NUL and non-UTF-8 bytes, truncation), structural (chunks spliced from another seed, lines
// deleted, duplicated or swapped, delimiters and line ends changed) and numeric (a number token
// replaced by an extreme or empty value, or a very long token; a bracket swapped). Every choice comes from one seeded
// generator, so a run is reproduced by its seed.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace jointcal
{
  class Mutator
  {
  public:
    explicit Mutator(std::uint64_t seed) : rng_(seed) {}

    // A mutant of input (one to four mutations stacked); seeds supply the spliced chunks.
    std::string mutate(const std::string &input, const std::vector<std::string> &seeds);
    std::uint64_t below(std::uint64_t n); // uniform in [0, n), 0 when n is 0

  private:
    void mutate_once(std::string &s, const std::vector<std::string> &seeds);
    void flip_bit(std::string &s);
    void insert_byte(std::string &s);
    void delete_bytes(std::string &s);
    void duplicate_bytes(std::string &s);
    void splice_chunk(std::string &s, const std::vector<std::string> &seeds);
    void edit_line(std::string &s);
    void truncate(std::string &s);
    void replace_number(std::string &s);
    void change_delimiter(std::string &s);
    void change_line_ends(std::string &s);
    void swap_bracket(std::string &s);
    void insert_special_bytes(std::string &s);

    std::mt19937_64 rng_;
  };
} // namespace jointcal
