// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "tests/fuzz/Mutator.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace jointcal
{
  namespace
  {
    bool number_char(char c)
    {
      return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' ||
             c == '-';
    }

    bool starts_number(const std::string &s, std::size_t i)
    {
      const auto digit = [&](std::size_t k) { return k < s.size() && std::isdigit(static_cast<unsigned char>(s[k])); };
      if (i > 0 && (std::isalnum(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '.' || s[i - 1] == '_'))
        return false;
      return digit(i) || ((s[i] == '-' || s[i] == '+' || s[i] == '.') && digit(i + 1));
    }

    // [begin, end) of the line holding position pos (without its '\n').
    std::pair<std::size_t, std::size_t> line_around(const std::string &s, std::size_t pos)
    {
      const std::size_t begin = pos == 0 ? 0 : (s.rfind('\n', pos - 1) == std::string::npos ? 0 : s.rfind('\n', pos - 1) + 1);
      const std::size_t end = std::min(s.find('\n', pos), s.size());
      return {begin, end};
    }
  } // namespace

  std::uint64_t Mutator::below(std::uint64_t n)
  {
    return n == 0 ? 0 : rng_() % n;
  }

  std::string Mutator::mutate(const std::string &input, const std::vector<std::string> &seeds)
  {
    std::string s = input;
    for (std::uint64_t k = 1 + below(4); k > 0; --k)
      mutate_once(s, seeds);
    return s;
  }

  void Mutator::mutate_once(std::string &s, const std::vector<std::string> &seeds)
  {
    switch (below(15))
      {
        case 0: flip_bit(s); break;
        case 1: insert_byte(s); break;
        case 2: delete_bytes(s); break;
        case 3: duplicate_bytes(s); break;
        case 4: splice_chunk(s, seeds); break;
        case 5:
        case 6: edit_line(s); break;
        case 7: truncate(s); break;
        case 8:
        case 9:
        case 10: replace_number(s); break;
        case 11: change_delimiter(s); break;
        case 12: change_line_ends(s); break;
        case 13: swap_bracket(s); break;
        default: insert_special_bytes(s); break;
      }
  }

  void Mutator::flip_bit(std::string &s)
  {
    if (!s.empty())
      s[below(s.size())] ^= char(1u << below(8));
  }

  void Mutator::insert_byte(std::string &s)
  {
    static const std::string interesting = std::string(",;\t \n\r\"#-.e*=[](){}:") + std::string(1, '\0');
    const char c = below(2) == 0 ? interesting[below(interesting.size())] : char(below(256));
    s.insert(s.begin() + long(below(s.size() + 1)), c);
  }

  void Mutator::delete_bytes(std::string &s)
  {
    if (s.empty())
      return;
    const std::size_t at = below(s.size());
    s.erase(at, 1 + below(16));
  }

  void Mutator::duplicate_bytes(std::string &s)
  {
    if (s.empty())
      return;
    const std::size_t at = below(s.size());
    const std::string piece = s.substr(at, 1 + below(64));
    s.insert(at, piece);
  }

  void Mutator::splice_chunk(std::string &s, const std::vector<std::string> &seeds)
  {
    if (seeds.empty())
      return;
    const std::string &other = seeds[below(seeds.size())];
    if (other.empty())
      return;
    const std::size_t from = below(other.size());
    const std::string chunk = other.substr(from, 1 + below(4096));
    const std::size_t at = below(s.size() + 1);
    if (below(2) == 0)
      s.insert(at, chunk);
    else
      s.replace(at, chunk.size(), chunk);
  }

  void Mutator::edit_line(std::string &s)
  {
    if (s.empty())
      return;
    const auto [begin, end] = line_around(s, below(s.size()));
    const std::size_t with_newline = std::min(end + 1, s.size());
    switch (below(3))
      {
        case 0: // delete the line
          s.erase(begin, with_newline - begin);
          break;
        case 1: // duplicate it
          s.insert(begin, s.substr(begin, with_newline - begin) + (with_newline == end ? "\n" : ""));
          break;
        default: // swap it with another line
          {
            const auto [b2, e2] = line_around(s, below(s.size()));
            if (b2 == begin)
              break;
            const std::size_t first_b = std::min(begin, b2), first_e = begin < b2 ? end : e2;
            const std::size_t second_b = std::max(begin, b2), second_e = begin < b2 ? e2 : end;
            const std::string first = s.substr(first_b, first_e - first_b);
            const std::string second = s.substr(second_b, second_e - second_b);
            s.replace(second_b, second_e - second_b, first);
            s.replace(first_b, first_e - first_b, second);
          }
      }
  }

  void Mutator::truncate(std::string &s)
  {
    s.resize(below(s.size() + 1));
  }

  void Mutator::replace_number(std::string &s)
  {
    if (s.empty())
      return;
    // The first number token at or after a random position (wrapping round once).
    const std::size_t start = below(s.size());
    std::size_t at = std::string::npos;
    for (std::size_t k = 0; k < s.size(); ++k)
      {
        const std::size_t i = (start + k) % s.size();
        if (starts_number(s, i))
          {
            at = i;
            break;
          }
      }
    if (at == std::string::npos)
      return;
    std::size_t end = at + 1;
    while (end < s.size() && number_char(s[end]))
      ++end;
    static const std::array<const char *, 13> values = {{"nan", "inf", "-inf", "1e308", "-1", "0", "1e-320", "",
                                                          "NaN", "-0", "1e999", "4294967296", "18446744073709551617"}};
    std::string replacement;
    switch (below(4))
      {
        case 0: replacement = std::string(1 + below(20000), '9'); break; // a very long number
        case 1: replacement = "1" + std::string(400, '0'); break;
        default: replacement = values[below(values.size())];
      }
    s.replace(at, end - at, replacement);
  }

  void Mutator::change_delimiter(std::string &s)
  {
    static const std::array<char, 5> delimiters = {{',', ';', '\t', ' ', '|'}};
    const char from = delimiters[below(delimiters.size())];
    const char to = delimiters[below(delimiters.size())];
    if (below(2) == 0)
      std::replace(s.begin(), s.end(), from, to);
    else if (!s.empty())
      {
        const auto [begin, end] = line_around(s, below(s.size()));
        std::replace(s.begin() + long(begin), s.begin() + long(end), from, to);
      }
  }

  void Mutator::change_line_ends(std::string &s)
  {
    std::string out;
    out.reserve(s.size() + s.size() / 8);
    const auto mode = below(4);
    for (char c : s)
      {
        if (mode == 0 && c == '\n') // LF → CRLF
          out += "\r\n";
        else if (mode == 1 && c == '\r') // CRLF → LF
          continue;
        else if (mode == 2 && c == '\n') // LF → CR
          out += '\r';
        else
          out += c;
      }
    if (mode == 3) // no newline at the end, or one more
      {
        if (!out.empty() && out.back() == '\n')
          out.pop_back();
        else
          out += '\n';
      }
    s = out;
  }

  void Mutator::swap_bracket(std::string &s)
  {
    // An object made an array or the other way round (one bracket, at a random occurrence).
    if (s.empty())
      return;
    const std::size_t at = s.find_first_of("{}[]", below(s.size()));
    if (at == std::string::npos)
      return;
    s[at] = s[at] == '{' ? '[' : s[at] == '[' ? '{' : s[at] == '}' ? ']' : '}';
  }

  void Mutator::insert_special_bytes(std::string &s)
  {
    static const std::array<std::string, 7> bytes = {{std::string(1, '\0'), std::string(4, '\0'), "\xff", "\xfe\xff",
                                                      "\xc0\x80", "\xed\xa0\x80", "\x80\x80\x80"}};
    const std::string &b = bytes[below(bytes.size())];
    const std::size_t at = below(s.size() + 1);
    if (below(2) == 0 || s.empty())
      s.insert(at, b);
    else
      s.replace(std::min(at, s.size() - 1), b.size(), b);
  }
} // namespace jointcal
