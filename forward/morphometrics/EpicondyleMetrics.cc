// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/morphometrics/EpicondyleMetrics.h"

#include "forward/morphometrics/Smoothstep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace jointcal
{
  namespace
  {
    // Step 9: a feature's sign and the centre of its side (the side spans ±90° about it).
    struct Side
    {
      const char *name;
      double sign, centre_deg;
    };
    const Side sides[] = {{"lateral_epicondyle", +1, 90},
                          {"medial_epicondyle", +1, -90},
                          {"anterior_concavity", -1, 0},
                          {"posterior_concavity", -1, 180}};
  } // namespace

  double candidacy(const double area) { return smoothstep((area - minimum_candidate_area) / candidate_area_ramp); }

  double side_share(const double azimuth_deg, const double centre_deg)
  {
    // How far inside the side the azimuth lies [deg] (negative outside): 90° less its angle from the centre.
    const double inside = 90 - std::abs(std::remainder(azimuth_deg - centre_deg, 360.0));
    return smoothstep(inside / side_ramp_deg);
  }

  const Feature &EpicondyleMetrics::feature(const std::string &name) const
  {
    for (const auto &f : features)
      if (f.name == name)
        return f;
    throw std::invalid_argument("no feature " + name);
  }

  EpicondyleMetrics epicondyle_metrics(const SurfaceMap &map, const double level)
  {
    EpicondyleMetrics m;
    for (const double l : {level, -level})
      {
        std::vector<MapRegion> found = map_regions(map.h, l);
        std::sort(found.begin(), found.end(), [](const MapRegion &a, const MapRegion &b) { return a.area > b.area; });
        for (const auto &r : found)
          {
            const double c = r.touches_proximal_edge ? 0.0 : candidacy(r.area);
            m.regions.push_back({r, c, c > 0, ""});
          }
      }
    // The soft maximum over the regions of each side (EpicondyleMetrics.h).
    for (const auto &side : sides)
      {
        Feature f{side.name, false, 0, 0, 0, {}};
        f.region.level = side.sign * level;
        std::vector<double> q(m.regions.size(), 0.0);
        double largest = 0;
        for (std::size_t k = 0; k < m.regions.size(); ++k)
          {
            const MapRegion &r = m.regions[k].region;
            if ((r.level > 0) == (side.sign > 0))
              q[k] = m.regions[k].candidacy * side_share(r.centroid_azimuth_deg, side.centre_deg);
            largest = std::max(largest, q[k] * r.area);
          }
        std::vector<double> w(q.size(), 0.0);
        double total = 0;
        for (std::size_t k = 0; k < q.size(); ++k)
          if (q[k] > 0)
            total += w[k] = q[k] * std::exp((q[k] * m.regions[k].region.area - largest) / largest_temperature);
        std::size_t dominant = q.size();
        for (std::size_t k = 0; k < q.size(); ++k)
          if (w[k] > 0)
            {
              w[k] /= std::max(1.0, total);
              f.area += w[k] * m.regions[k].region.area;
              f.volume += w[k] * m.regions[k].region.volume;
              f.presence += w[k];
              if (dominant == q.size() || w[k] > w[dominant])
                dominant = k;
            }
        if (dominant < q.size())
          {
            f.found = true;
            f.region = m.regions[dominant].region;
            // A region weighs most in one feature of its sign (the shares of opposite sides add to 1).
            if (m.regions[dominant].chosen_as.empty())
              m.regions[dominant].chosen_as = side.name;
          }
        m.features.push_back(f);
      }
    return m;
  }

  const std::array<std::string, n_fitted_metrics> fitted_metrics = {
    {"lateral_epicondyle_area", "lateral_epicondyle_volume", "medial_epicondyle_area", "medial_epicondyle_volume"}};

  MetricValues fitted_metric_values(const EpicondyleMetrics &m)
  {
    MetricValues values{};
    for (std::size_t k = 0; k < n_fitted_metrics; ++k)
      {
        const std::string &name = fitted_metrics[k];
        const bool volume = name.find("_volume") != std::string::npos;
        const Feature &f = m.feature(name.substr(0, name.rfind('_')));
        values[k] = volume ? f.volume : f.area;
      }
    return values;
  }
} // namespace jointcal
