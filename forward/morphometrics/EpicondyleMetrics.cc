#include "forward/morphometrics/EpicondyleMetrics.h"

#include <cmath>
#include <complex>
#include <map>
#include <numeric>
#include <stdexcept>

namespace jointcal
{
  namespace
  {
    struct UnionFind
    {
      std::vector<unsigned int> parent;
      explicit UnionFind(unsigned int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
      unsigned int find(unsigned int a) { return parent[a] == a ? a : parent[a] = find(parent[a]); }
      void join(unsigned int a, unsigned int b) { parent[find(a)] = find(b); }
    };

    // Area and ∫ f of {f > 0} on a triangle of area A with linear f (vertex values f).
    void clip(const double f[3], double A, double &area, double &integral)
    {
      unsigned int positive = 0;
      for (unsigned int k = 0; k < 3; ++k)
        positive += f[k] > 0;
      area = integral = 0;
      if (positive == 0)
        return;
      if (positive == 3)
        {
          area = A;
          integral = A * (f[0] + f[1] + f[2]) / 3;
          return;
        }
      // The lone vertex (positive when one is, negative when two are) cuts a corner triangle.
      unsigned int lone = 0;
      for (unsigned int k = 0; k < 3; ++k)
        if ((f[k] > 0) == (positive == 1))
          lone = k;
      const double a = f[lone], b = f[(lone + 1) % 3], c = f[(lone + 2) % 3];
      const double corner_area = A * a * a / ((a - b) * (a - c)), corner_integral = corner_area * a / 3;
      if (positive == 1)
        area = corner_area, integral = corner_integral;
      else
        area = A - corner_area, integral = A * (f[0] + f[1] + f[2]) / 3 - corner_integral;
    }
  } // namespace

  std::vector<MapRegion> map_regions(const std::vector<double> &h, const double level)
  {
    const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;
    if (h.size() != n * m)
      throw std::invalid_argument("map_regions: a map has 209 x 152 bins");
    const double sign = level >= 0 ? 1.0 : -1.0, s = SurfaceMap::bin_width();
    auto f = [&](unsigned int i, unsigned int j) { return sign * (h[i * m + j] - level); }; // > 0 inside
    auto node = [&](unsigned int i, unsigned int j) { return (i % n) * m + j; };
    // The two triangles of the square right of column i, above row j (NaN-free squares only).
    const unsigned int triangles[2][3][2] = {{{0, 0}, {1, 0}, {1, 1}}, {{0, 0}, {1, 1}, {0, 1}}};

    UnionFind regions(n * m);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j + 1 < m; ++j)
        for (const auto &t : triangles)
          {
            int first = -1;
            for (const auto &v : t)
              if (f((i + v[0]) % n, j + v[1]) > 0)
                {
                  const unsigned int k = node(i + v[0], j + v[1]);
                  if (first < 0)
                    first = int(k);
                  else
                    regions.join(k, unsigned(first));
                }
          }

    struct Sum
    {
      double area = 0, integral = 0, height = 0;
      std::complex<double> direction;
    };
    std::map<unsigned int, Sum> sums;
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j + 1 < m; ++j)
        {
          bool empty = false;
          for (unsigned int di = 0; di < 2; ++di)
            for (unsigned int dj = 0; dj < 2; ++dj)
              empty = empty || std::isnan(h[node(i + di, j + dj)]);
          if (empty)
            continue;
          for (const auto &t : triangles)
            {
              double values[3], area, integral;
              int label = -1;
              for (unsigned int k = 0; k < 3; ++k)
                {
                  values[k] = f((i + t[k][0]) % n, j + t[k][1]);
                  if (values[k] > 0)
                    label = int(regions.find(node(i + t[k][0], j + t[k][1])));
                }
              if (label < 0)
                continue;
              clip(values, 0.5 * s * s, area, integral);
              Sum &sum = sums[unsigned(label)];
              const double azimuth = SurfaceMap::azimuth(i) + s * (t[0][0] + t[1][0] + t[2][0]) / 3.0;
              sum.area += area;
              sum.integral += integral;
              sum.height += area * (SurfaceMap::height(j) + s * (t[0][1] + t[1][1] + t[2][1]) / 3.0);
              sum.direction += area * std::polar(1.0, azimuth);
            }
        }

    std::vector<MapRegion> result;
    for (const auto &[label, sum] : sums)
      if (sum.area > 0)
        result.push_back({level, sum.area, sign * sum.integral, std::arg(sum.direction) * 180 / M_PI,
                          sum.height / sum.area});
    return result;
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
    const std::vector<MapRegion> above = map_regions(map.h, level), below = map_regions(map.h, -level);
    m.regions = above;
    m.regions.insert(m.regions.end(), below.begin(), below.end());
    // Step 9: by side, the region whose centroid azimuth is nearest the side's direction, among
    // the regions nearer it than the opposite side's (so that a lone medial epicondyle is not also
    // taken for the lateral one).
    const struct
    {
      const char *name;
      double azimuth_deg;
      const std::vector<MapRegion> *regions;
    } sides[] = {{"lateral_epicondyle", 90, &above}, {"medial_epicondyle", -90, &above},
                 {"anterior_concavity", 0, &below}, {"posterior_concavity", 180, &below}};
    for (const auto &side : sides)
      {
        Feature f{side.name, false, {}};
        double best = 1e9;
        for (const auto &r : *side.regions)
          {
            const double d = std::abs(std::remainder(r.centroid_azimuth_deg - side.azimuth_deg, 360.0));
            if (d < 90 && d < best)
              best = d, f.region = r, f.found = true;
          }
        if (!f.found)
          f.region.level = side.regions == &above ? level : -level;
        m.features.push_back(f);
      }
    return m;
  }
} // namespace jointcal
