#include "forward/morphometrics/EpicondyleMetrics.h"

#include <algorithm>
#include <stdexcept>

namespace jointcal
{
  namespace
  {
    // Step 9: a feature's sign and azimuth range, open at both ends (degrees); the posterior
    // concavity's range is the complement of the anterior one's.
    struct Side
    {
      const char *name;
      double sign, from_deg, to_deg;
      bool complement;
      bool holds(const MapRegion &r) const
      {
        const bool within = r.centroid_azimuth_deg > from_deg && r.centroid_azimuth_deg < to_deg;
        return (r.level > 0) == (sign > 0) && within != complement;
      }
    };
    const Side sides[] = {{"lateral_epicondyle", +1, 0, 180, false},
                          {"medial_epicondyle", +1, -180, 0, false},
                          {"anterior_concavity", -1, -90, 90, false},
                          {"posterior_concavity", -1, -90, 90, true}};
  } // namespace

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
          m.regions.push_back({r, r.area >= minimum_candidate_area && !r.touches_proximal_edge, ""});
      }
    // Step 9: the largest candidate on each side (the regions are in decreasing area). Not the one
    // nearest the side's direction: on the control mean surface that is a sliver at the proximal edge.
    for (const auto &side : sides)
      {
        Feature f{side.name, false, {}};
        f.region.level = side.sign * level;
        for (auto &choice : m.regions)
          if (choice.candidate && side.holds(choice.region))
            {
              choice.chosen_as = side.name;
              f = {side.name, true, choice.region};
              break;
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
        values[k] = f.found ? (volume ? f.region.volume : f.region.area) : 0.0;
      }
    return values;
  }
} // namespace jointcal
