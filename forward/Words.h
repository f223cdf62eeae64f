// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The words by which an enum's values are written in options, parameter files, journals and
// results ("closed-form", "fe"): a list of (word, value) pairs, read once at the edge.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jointcal
{
  template <class E>
  using Words = std::vector<std::pair<std::string, E>>;

  template <class E>
  std::string word(const Words<E> &words, const E value)
  {
    for (const auto &[w, v] : words)
      if (v == value)
        return w;
    throw std::logic_error("an enum value without its word");
  }

  // "a, b, c"
  template <class E>
  std::string known_words(const Words<E> &words)
  {
    std::string s;
    for (const auto &[w, v] : words)
      s += (s.empty() ? "" : ", ") + w;
    return s;
  }

  // false when text is none of the words.
  template <class E>
  bool from_word(const Words<E> &words, const std::string &text, E &value)
  {
    for (const auto &[w, v] : words)
      if (w == text)
        {
          value = v;
          return true;
        }
    return false;
  }
} // namespace jointcal
