// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The confidence set of one parameter from the profile of an objective along it (the objective
// minimised over the other parameters): where the profile stays within a rise of its minimum, by
// Wilks' theorem χ²₁(0.95) = 3.84 for a χ², s² χ²₁(0.95) for a residual sum of squares. The set
// may fall in several pieces; each end lies between two profile points and is located by linear
// interpolation, or by a caller's refinement (the permeability fit bisects with refits).

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace jointcal
{
  struct ProfileLikelihood
  {
    std::vector<double> x, objective;              // the profile, x increasing
    double threshold = 0;                          // least objective + rise
    std::vector<std::pair<double, double>> pieces; // the confidence set
    bool open_below = false, open_above = false;   // it reaches the first or the last profile point

    bool empty() const { return pieces.empty(); }
    double lower() const { return pieces.empty() ? 0.0 : pieces.front().first; }
    double upper() const { return pieces.empty() ? 0.0 : pieces.back().second; }

    // "unimodal" when the profile rises from its minimum outwards, falling nowhere by more than
    // half of `unit` (or 1e-9 of its range when `unit` is 0); else where its second valley lies (x
    // named `name`), and how high above the minimum in units of `unit`. A valley more than 100 units
    // above the minimum is far outside any confidence set: the profile is then called unimodal near
    // its minimum, and the valley is named.
    std::string shape(const std::string &name, double unit, const std::string &unit_name) const;
  };

  // What the set says of parameter `name` [unit]: "is identified: 95 % profile interval [a, b] unit",
  // "has only an upper (lower) bound", "is not identified", or, for an empty set, that no profile
  // point came within the threshold; value maps x to the parameter (e.g.
  // 10^x of a log10 profile; empty: x itself) and `width` names the interval's width in x (e.g.
  // "decades"; empty: none).
  std::string describe_profile_set(const std::string &name, const std::string &unit, const ProfileLikelihood &set,
                                   const std::function<double(double)> &value = {}, const std::string &width = "");

  // Where the profile crosses the threshold between point `inside` (below it) and point `outside`.
  using ProfileCrossing = std::function<double(std::size_t inside, std::size_t outside, double threshold)>;

  // x increasing, the objective at each x, the least objective found (the profile's own least when
  // it is lower) and the rise (> 0).
  ProfileLikelihood profile_likelihood(std::vector<double> x, std::vector<double> objective, double minimum, double rise,
                                       const ProfileCrossing &crossing = {});
} // namespace jointcal
