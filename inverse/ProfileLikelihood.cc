#include "inverse/ProfileLikelihood.h"

#include <algorithm>
#include <cstdio>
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
} // namespace jointcal
