// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/ProfileLikelihood.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <tuple>
#include <utility>

namespace jointcal
{
  ProfileLikelihood profile_likelihood(std::vector<double> x_values, std::vector<double> objective, const double minimum,
                                       const double rise, const ProfileCrossing &crossing)
  {
    ProfileLikelihood p;
    p.x = std::move(x_values), p.objective = std::move(objective);
    if (p.x.empty())
      return p;
    const auto &x = p.x, &y = p.objective;
    const double t = p.threshold = std::min(minimum, *std::min_element(y.begin(), y.end())) + rise;
    const auto cross = [&](std::size_t in, std::size_t out) {
      return crossing ? crossing(in, out, t) : x[in] + (t - y[in]) / (y[out] - y[in]) * (x[out] - x[in]);
    };
    for (std::size_t i = 0; i < x.size(); ++i)
      if (y[i] <= t && (i == 0 || y[i - 1] > t))
        {
          std::size_t j = i;
          while (j + 1 < x.size() && y[j + 1] <= t)
            ++j;
          p.pieces.emplace_back(i == 0 ? x.front() : cross(i, i - 1), j + 1 == x.size() ? x.back() : cross(j, j + 1));
        }
    p.open_below = y.front() <= t, p.open_above = y.back() <= t;
    return p;
  }

  std::string ProfileLikelihood::shape(const std::string &name, const double unit, const std::string &unit_name) const
  {
    const auto &y = objective;
    if (y.empty())
      return "";
    const std::size_t m = std::min_element(y.begin(), y.end()) - y.begin();
    const double range = *std::max_element(y.begin(), y.end()) - y[m];
    const double tolerance = std::max(0.5 * unit, 1e-9 * range), scale = unit > 0 ? unit : 1.0;
    auto valley = [&](long step) -> std::pair<long, double> {
      double highest = y[m];
      for (long j = long(m) + step; j >= 0 && j < long(y.size()); j += step)
        {
          if (y[j] < highest - tolerance)
            {
              long low = j;
              while (low + step >= 0 && low + step < long(y.size()) && y[low + step] <= y[low])
                low += step;
              return {low, (y[low] - y[m]) / scale};
            }
          highest = std::max(highest, y[j]);
        }
      return {-1, 0.0};
    };
    auto [low, height] = valley(1);
    if (low < 0)
      std::tie(low, height) = valley(-1);
    if (low < 0)
      return "unimodal";
    char text[240];
    std::snprintf(text, sizeof text, "%s a second valley at %s = %.3f, %.3g %s above the minimum",
                  height > 100 ? "unimodal near its minimum; far from it" : "not unimodal:", name.c_str(), x[low], height,
                  unit_name.c_str());
    return text;
  }

  std::string describe_profile_set(const std::string &name, const std::string &unit, const ProfileLikelihood &i,
                                   const std::function<double(double)> &value, const std::string &width)
  {
    const auto v = [&](double x) { return value ? value(x) : x; };
    std::ostringstream s;
    s.precision(3);
    if (i.empty())
      s << name << ": no profile point came within the 95 % threshold of the least chi2 (the profile's inner "
        << "searches did not reach the minimum; more evaluations would)";
    else if (i.open_below && i.open_above)
      s << name << " is not identified: chi2 stays within 3.84 of its minimum over the whole range searched ("
        << v(i.lower()) << " to " << v(i.upper()) << " " << unit << ")";
    else if (i.open_below)
      s << name << " has only an upper bound: " << name << " < " << v(i.upper()) << " " << unit
        << " (95 % profile; the profile is flat down to the lower bound " << v(i.lower()) << ")";
    else if (i.open_above)
      s << name << " has only a lower bound: " << name << " > " << v(i.lower()) << " " << unit
        << " (95 % profile; the profile is flat up to the upper bound " << v(i.upper()) << ")";
    else
      {
        s << name << " is identified: 95 % profile interval [" << v(i.lower()) << ", " << v(i.upper()) << "] " << unit;
        if (!width.empty())
          s << " (" << i.upper() - i.lower() << " " << width << ")";
      }
    return s.str();
  }
} // namespace jointcal
