// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The shape-metric pipeline (docs/morphometrics.md, Checks): Gaussian bumps of known area and volume,
// on the map and through the whole surface → map → metrics pipeline, also across the cap base and
// the seam; filling of empty rows and columns; regions at the proximal edge never chosen; a pure
// bullet; invariance under scaling and translation along z; the published mean surfaces giving back
// the published mean maps and their metrics, with and without the cylinder refit; bad map input.
#include "forward/ParameterFile.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/InterpolatedMap.h"
#include "forward/morphometrics/SurfaceInput.h"
#include "forward/morphometrics/SurfaceMap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace jointcal;
using dealii::Point;

namespace
{
  const double degree = M_PI / 180, H = 3.0, s = SurfaceMap::bin_width();
  const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;

  struct Bump
  {
    double amplitude, sigma, azimuth, height; // h = A exp(−r²/(2σ²)) about (azimuth, height) of the map
    double operator()(double X, double Y) const
    {
      const double dx = std::remainder(X - azimuth, 2 * M_PI), dy = Y - height;
      return amplitude * std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
    }
    // docs/morphometrics.md, Checks: the region above 0.2 (below −0.2 for A < 0).
    double area() const { return 2 * M_PI * sigma * sigma * std::log(std::abs(amplitude) / 0.2); }
    double volume() const
    {
      const double a = std::abs(amplitude);
      return std::copysign(2 * M_PI * sigma * sigma * (a - 0.2 - 0.2 * std::log(a / 0.2)), amplitude);
    }
    // The larger relative change of area and volume per unit rise δ of the level (or fall of h):
    // with L = 0.2, dA/dL = −2πσ²/L and dV/dL = −2πσ² ln(A/L).
    double level_sensitivity() const
    {
      const double a = std::abs(amplitude), L = 0.2, ln = std::log(a / L);
      return std::max(1 / (L * ln), ln / (a - L - L * ln));
    }
    // Bound of the relative error of area and volume from the map's linear interpolation on
    // triangles of legs s: it differs from h by at most (s²/4) max|D²h| = (s/σ)² A/4.
    double discretisation() const { return level_sensitivity() * (s / sigma) * (s / sigma) * std::abs(amplitude) / 4; }
    // The same for a frame error that shifts h by at most δ, which also stretches the map by δ.
    double frame_error(double delta) const { return (1 + level_sensitivity()) * delta; }
  };

  using Field = std::function<double(double, double)>;
  Field sum_of(const std::vector<Bump> &bumps)
  {
    return [bumps](double X, double Y) {
      double h = 0;
      for (const auto &b : bumps)
        h += b(X, Y);
      return h;
    };
  }

  // On the cap, clear of the shaft points the cylinder is fitted to (a feature on those biases the
  // fitted axis, as it would in the paper's pipeline).
  const std::vector<Bump> cap_bumps = {{0.6, 0.2, 110 * degree, 3.75},  // lateral epicondyle
                                       {0.4, 0.15, -75 * degree, 3.8},  // medial
                                       {-0.5, 0.2, 20 * degree, 3.8}};  // anterior concavity
  const char *const cap_bump_features[] = {"lateral_epicondyle", "medial_epicondyle", "anterior_concavity"};

  // Centred on the cap base (Y = H) and on the seam (θ = π).
  const std::vector<Bump> boundary_bumps = {{0.6, 0.2, 105 * degree, H},    // lateral epicondyle
                                            {0.4, 0.15, -75 * degree, H},   // medial
                                            {-0.5, 0.2, M_PI, 2.6}};        // posterior concavity
  const char *const boundary_bump_features[] = {"lateral_epicondyle", "medial_epicondyle", "posterior_concavity"};

  // A bullet of radius R (shaft of 3.5 R under a hemispherical cap centred at z0) whose normalised
  // distance is h(azimuth, map height), sampled at a third of a bin in both map coordinates, at
  // and symmetrically about every bin's coordinates: a bin's mean is h there to second order. (A
  // step incommensurate with the bins shifts the points' mean in a bin by up to half a step, and h
  // by |∇h| times that: 8e-3 on the flanks of the bumps below at a step of 0.01.)
  std::vector<Point<3>> bullet(double R, double z0, const Field &h)
  {
    std::vector<Point<3>> p;
    const double step = s / 3;
    for (int a = 0; a < 3 * int(n); ++a)
      for (int b = -48; b <= int(std::floor((H + M_PI / 2) / step)); ++b)
        {
          const double X = -M_PI + a * step, Y = b * step, r = R * (1 + h(X, Y));
          if (Y <= H)
            p.emplace_back(r * std::cos(X), r * std::sin(X), z0 + R * (Y - H));
          else
            {
              const double e = Y - H;
              p.emplace_back(r * std::cos(e) * std::cos(X), r * std::cos(e) * std::sin(X), z0 + r * std::sin(e));
            }
        }
    p.emplace_back(0, 0, z0 + R * (1 + h(0, H + M_PI / 2))); // the pole
    return p;
  }

  // The same bullet as a quadrilateral surface: vertices on a grid of `per_bin` steps per bin in
  // azimuth and map height, rows of quadrilaterals between them, periodic in azimuth, closed at the
  // pole by a ring of quadrilaterals with two corners on it; shifted by `turn` radians in azimuth.
  struct QuadBullet
  {
    std::vector<Point<3>> vertices;
    std::vector<Quadrilateral> quads;
  };
  QuadBullet quad_bullet(double R, double z0, const Field &h, double per_bin = 1.5, double turn = 0)
  {
    QuadBullet b;
    const double step = s / per_bin;
    const unsigned int columns = unsigned(std::lround(2 * M_PI / step));
    const double dX = 2 * M_PI / columns;
    const int first = -int(std::ceil(0.5 / step)), last = int(std::floor((H + M_PI / 2 - 0.5 * step) / step));
    for (int row = first; row <= last; ++row)
      for (unsigned int a = 0; a < columns; ++a)
        {
          const double X = -M_PI + a * dX + turn, Y = row * step, r = R * (1 + h(X, Y));
          if (Y <= H)
            b.vertices.emplace_back(r * std::cos(X), r * std::sin(X), z0 + R * (Y - H));
          else
            b.vertices.emplace_back(r * std::cos(Y - H) * std::cos(X), r * std::cos(Y - H) * std::sin(X),
                                    z0 + r * std::sin(Y - H));
        }
    const unsigned int rows = unsigned(last - first + 1), pole = unsigned(b.vertices.size());
    b.vertices.emplace_back(0, 0, z0 + R * (1 + h(0, H + M_PI / 2)));
    const auto at = [columns](unsigned int row, unsigned int a) { return row * columns + a % columns; };
    for (unsigned int row = 0; row + 1 < rows; ++row)
      for (unsigned int a = 0; a < columns; ++a)
        b.quads.push_back({{at(row, a), at(row, a + 1), at(row + 1, a + 1), at(row + 1, a)}});
    for (unsigned int a = 0; a < columns; ++a)
      b.quads.push_back({{at(rows - 1, a), at(rows - 1, a + 1), pole, pole}});
    return b;
  }

  // The map whose bins hold h at their coordinates.
  SurfaceMap map_of(const Field &h)
  {
    SurfaceMap map;
    map.h.resize(n * m);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < m; ++j)
        map.h[i * m + j] = h(SurfaceMap::azimuth(i), SurfaceMap::height(j));
    return map;
  }

  const SurfaceMapOptions no_trim = [] {
    SurfaceMapOptions o;
    o.trim_fraction = 0;
    return o;
  }();

  const SurfaceMapOptions in_map_frame = [] {
    SurfaceMapOptions o = no_trim;
    o.frame = map_frame(H);
    return o;
  }();

  // Each bump is one feature of the map, whole: one region of its area and volume within the
  // relative tolerance, its centroid within azimuth_tolerance_deg; the other features are absent
  // and no other region is found.
  void expect_whole(const EpicondyleMetrics &m, const std::vector<Bump> &bumps, const char *const features[],
                    const std::function<double(const Bump &)> &tolerance, double azimuth_tolerance_deg = 0.5)
  {
    EXPECT_EQ(m.regions.size(), bumps.size());
    unsigned int found = 0;
    for (unsigned int k = 0; k < bumps.size(); ++k)
      {
        const Feature &f = m.feature(features[k]);
        ASSERT_TRUE(f.found) << features[k];
        EXPECT_NEAR(f.region.area / bumps[k].area(), 1.0, tolerance(bumps[k])) << features[k];
        EXPECT_NEAR(f.region.volume / bumps[k].volume(), 1.0, tolerance(bumps[k])) << features[k];
        EXPECT_NEAR(std::remainder(f.region.centroid_azimuth_deg - bumps[k].azimuth / degree, 360.0), 0.0,
                    azimuth_tolerance_deg)
          << features[k];
      }
    for (const auto &f : m.features)
      if (f.found)
        ++found;
      else
        EXPECT_EQ(f.region.area, 0.0) << f.name;
    EXPECT_EQ(found, bumps.size());
  }

  double discretisation(const Bump &b) { return b.discretisation(); }

  std::vector<Point<3>> mean_surface(const std::string &group)
  {
    return read_point_cloud(JOINTCAL_DATA "/maps/mean_surfaces.h5", "/humerus_" + group + "/Location");
  }
  SurfaceMap published_map(const std::string &group)
  {
    return read_surface_map(JOINTCAL_DATA "/maps/heatmap_means.h5", "/" + group + "_HeatmapMean");
  }

  // The candidates of a side's sign whose centroid lies on it (step 9's ranges).
  unsigned int candidates_within(const EpicondyleMetrics &m, double level, double from_deg, double to_deg)
  {
    unsigned int count = 0;
    for (const auto &c : m.regions)
      count += c.candidate && c.region.level == level && c.region.centroid_azimuth_deg > from_deg &&
               c.region.centroid_azimuth_deg < to_deg;
    return count;
  }
} // namespace

TEST(Morphometrics, GaussianBumpsOnTheMapHaveTheirExactAreaAndVolume)
{
  expect_whole(epicondyle_metrics(map_of(sum_of(cap_bumps))), cap_bumps, cap_bump_features, discretisation);
}

TEST(Morphometrics, PipelineRecoversBumpsOfASyntheticBullet)
{
  const SurfaceMap map = surface_map(bullet(250.0, 0.0, sum_of(cap_bumps)), no_trim);
  EXPECT_NEAR(map.frame.radius, 250.0, 0.1);
  expect_whole(epicondyle_metrics(map), cap_bumps, cap_bump_features, discretisation);
}

TEST(Morphometrics, InterpolatedMapOfASurfaceRecoversBumpsAndIsContinuousInIt)
{
  // A quadrilateral bullet (vertices every 2/3 bin, each quadrilateral on a 3 × 3 lattice): h on the
  // grid is the surface's interpolant, whose error from the bumps' h is of the map's own order.
  const double R = 250.0;
  const QuadBullet b = quad_bullet(R, 0.0, sum_of(cap_bumps));
  const SurfaceMap map = interpolated_surface_map(b.vertices, b.quads, 3, no_trim);
  EXPECT_NEAR(map.frame.radius, R, 0.1);
  EXPECT_NEAR(map.frame.cap_centre_z, 0.0, 1e-3 * R);
  expect_whole(epicondyle_metrics(map), cap_bumps, cap_bump_features,
               [](const Bump &bump) { return 3 * bump.discretisation(); });
  // Nodes on the shaft hold h of the surface's chords: within (step²/8) max|h''| of the bumps' h.
  const Field exact = sum_of(cap_bumps);
  double largest = 0;
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = 10; j < 95; ++j)
      largest = std::max(largest, std::abs(map.at(i, j) - exact(SurfaceMap::azimuth(i), SurfaceMap::height(j))));
  EXPECT_LT(largest, 1e-3);

  // Turned by a fraction of a bin, the surface's metrics change by little and continuously: in 10
  // turns of 0.01 bin, the lateral epicondyle's area moves by at most 1e-3 of itself per turn.
  double previous = epicondyle_metrics(map).feature("lateral_epicondyle").area;
  for (int k = 1; k <= 10; ++k)
    {
      const QuadBullet turned = quad_bullet(R, 0.0, sum_of(cap_bumps), 1.5, 0.01 * k * s);
      const double area =
        epicondyle_metrics(interpolated_surface_map(turned.vertices, turned.quads, 3, no_trim)).feature("lateral_epicondyle").area;
      EXPECT_LT(std::abs(area - previous), 1e-3 * area) << "turn " << k;
      previous = area;
    }
}

TEST(Morphometrics, CandidacyAndSideSharesAreSmoothsteps)
{
  EXPECT_EQ(candidacy(0.039), 0.0);
  EXPECT_DOUBLE_EQ(candidacy(minimum_candidate_area), 0.5);
  EXPECT_DOUBLE_EQ(candidacy(0.055), 0.84375); // smoothstep at 3/4 of its ramp: 3(3/4)² − 2(3/4)³
  EXPECT_EQ(candidacy(0.061), 1.0);
  EXPECT_EQ(side_share(90, 90), 1.0);
  EXPECT_EQ(side_share(-90, 90), 0.0);
  EXPECT_DOUBLE_EQ(side_share(0, 90), 0.5);
  EXPECT_DOUBLE_EQ(side_share(180, 90), 0.5);
  EXPECT_DOUBLE_EQ(side_share(5, 90), 0.84375);
  EXPECT_DOUBLE_EQ(side_share(5, 90) + side_share(5, -90), 1.0);
  EXPECT_DOUBLE_EQ(side_share(-175, 180), side_share(175, 180));
  EXPECT_EQ(side_share(10, 90), 1.0);
}

TEST(Morphometrics, AFeatureCrossingASidesEndIsSharedContinuously)
{
  // A bump on the cap moved from +20° to −20° in azimuth: lateral and medial areas add up to its
  // area at every step (the shares of opposite sides add to 1), each changes monotonically, and at
  // 0° each side holds exactly half.
  double lateral_before = 1, medial_before = 0;
  for (int k = 0; k <= 8; ++k)
    {
      const Bump bump{0.5, 0.2, (20 - 5 * k) * degree, 3.9};
      const EpicondyleMetrics m = epicondyle_metrics(map_of(bump));
      const Feature &lateral = m.feature("lateral_epicondyle"), &medial = m.feature("medial_epicondyle");
      ASSERT_EQ(m.regions.size(), 1u);
      const MapRegion &r = m.regions[0].region;
      EXPECT_NEAR(lateral.area + medial.area, r.area, 1e-12 * r.area);
      EXPECT_NEAR(lateral.volume + medial.volume, r.volume, 1e-12 * r.volume);
      EXPECT_NEAR(lateral.area, side_share(r.centroid_azimuth_deg, 90) * r.area, 1e-12);
      // The shares change monotonically (the region's own area only by the discretisation).
      EXPECT_LE(lateral.area / r.area, lateral_before);
      EXPECT_GE(medial.area / r.area, medial_before);
      lateral_before = lateral.area / r.area, medial_before = medial.area / r.area;
      if (k == 4)
        {
          EXPECT_NEAR(lateral.presence, 0.5, std::abs(r.centroid_azimuth_deg) / side_ramp_deg + 1e-9);
        }
    }
  // A region of candidacy c, alone on its side, counts c of its area: a bump near the cut.
  const Bump small{0.4, 0.1, 100 * degree, 3.9}; // area 2π 0.1² ln 2 = 0.044 R²
  const EpicondyleMetrics m = epicondyle_metrics(map_of(small));
  ASSERT_EQ(m.regions.size(), 1u);
  const double c = candidacy(m.regions[0].region.area);
  EXPECT_GT(c, 0.0);
  EXPECT_LT(c, 1.0);
  EXPECT_NEAR(m.feature("lateral_epicondyle").area, c * m.regions[0].region.area, 1e-12);
}

TEST(Morphometrics, BumpsAcrossTheCapBaseAndTheSeamAreWhole)
{
  // On the map, and through steps 5–7 in the map's frame (no refit): discretisation only.
  expect_whole(epicondyle_metrics(map_of(sum_of(boundary_bumps))), boundary_bumps, boundary_bump_features,
               discretisation);
  const SurfaceMap given = surface_map(bullet(1.0, H, sum_of(boundary_bumps)), in_map_frame);
  expect_whole(epicondyle_metrics(given), boundary_bumps, boundary_bump_features, discretisation);

  // With the cylinder refit, the shaft halves of the bumps move the fitted frame: h shifts by at
  // most δ = |ΔR|/R + |axis offset|/R, and the centroids turn by at most δ radians.
  const double R = 250.0;
  const SurfaceMap fitted = surface_map(bullet(R, 0.0, sum_of(boundary_bumps)), no_trim);
  const double delta = std::abs(fitted.frame.radius - R) / R + std::hypot(fitted.frame.axis_x, fitted.frame.axis_y) / R;
  std::printf("refit of the bumpy bullet: radius %.4f, axis (%.4f, %.4f): delta = %.2e\n", fitted.frame.radius,
              fitted.frame.axis_x, fitted.frame.axis_y, delta);
  expect_whole(
    epicondyle_metrics(fitted), boundary_bumps, boundary_bump_features,
    [delta](const Bump &b) { return b.discretisation() + b.frame_error(delta); }, 0.5 + delta / degree);
}

TEST(Morphometrics, EmptyRowsAndColumnsAreFilledAndBumpsAcrossThemAreWhole)
{
  // A lateral epicondyle across the rows the mean surfaces leave empty after the refit (Y ≈ 1.05
  // and 1.55), a medial one across the cap base with the row under it empty from −98° to −35°
  // (data on the rest of the row, as on the control mean surface), empty columns at the seam.
  const std::vector<Bump> bumps = {{0.6, 0.4, 110 * degree, 1.3}, {0.4, 0.15, -70 * degree, H}};
  const char *const features[] = {"lateral_epicondyle", "medial_epicondyle"};
  const SurfaceMap exact = map_of(sum_of(bumps));
  SurfaceMap holed = exact;
  auto bin = [](unsigned int i, unsigned int j) { return i * m + j; };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const unsigned int empty_rows[] = {18, 35, 51, 68, 84}, under_cap_base = 99;
  for (unsigned int i = 0; i < n; ++i)
    {
      for (const unsigned int j : empty_rows)
        holed.h[bin(i, j)] = nan;
      if (SurfaceMap::azimuth(i) > -98 * degree && SurfaceMap::azimuth(i) < -35 * degree)
        holed.h[bin(i, under_cap_base)] = nan;
    }
  for (const unsigned int i : {n - 1, 0u})
    for (unsigned int j = 0; j < m; ++j)
      holed.h[bin(i, j)] = nan;
  fill_empty_bins(holed.h);

  // Each empty bin is the linear interpolant of its nearest data in the direction where they are
  // nearer: along the column for the rows, around the row (periodic) for the seam's columns.
  for (const double h : holed.h)
    ASSERT_FALSE(std::isnan(h));
  const unsigned int medial_column = unsigned(std::lround((-70 * degree + M_PI) / s)) - 1;
  EXPECT_DOUBLE_EQ(holed.h[bin(medial_column, under_cap_base)],
                   0.5 * (exact.h[bin(medial_column, 98)] + exact.h[bin(medial_column, 100)]));
  EXPECT_DOUBLE_EQ(holed.h[bin(100, 35)], 0.5 * (exact.h[bin(100, 34)] + exact.h[bin(100, 36)]));
  EXPECT_DOUBLE_EQ(holed.h[bin(n - 1, 120)], (2 * exact.h[bin(n - 2, 120)] + exact.h[bin(1, 120)]) / 3);
  // A filled bin differs from h by (s²/2)|h''| at most, the same order as the interpolation on
  // triangles: the bumps come out whole within the same tolerance.
  expect_whole(epicondyle_metrics(holed), bumps, features, discretisation);
}

TEST(Morphometrics, RegionsTouchingTheProximalEdgeAreNeverChosen)
{
  // A bump cut by the proximal edge, larger and nearer +90° than the lateral epicondyle (as the
  // control mean surface's at 98.7° after the refit), and a small region that is no candidate.
  // (The small one is centred on a bin, its only one above 0.2.)
  const Bump cut{0.8, 0.3, 92 * degree, 0.0}, epicondyle{0.4, 0.15, 115 * degree, 3.5},
    small{0.3, 0.03, SurfaceMap::azimuth(155), SurfaceMap::height(66)};
  SurfaceMap map = map_of(sum_of({cut, epicondyle, small}));
  for (const bool row_zero_empty : {false, true}) // the published GSK101 map and the mean surfaces have no row 0
    {
      if (row_zero_empty)
        for (unsigned int i = 0; i < n; ++i)
          map.h[i * m] = std::numeric_limits<double>::quiet_NaN();
      const EpicondyleMetrics metrics = epicondyle_metrics(map);
      const Feature &lateral = metrics.feature("lateral_epicondyle");
      ASSERT_TRUE(lateral.found);
      EXPECT_NEAR(lateral.region.centroid_azimuth_deg, 115, 0.5);
      EXPECT_NEAR(lateral.region.area / epicondyle.area(), 1.0, epicondyle.discretisation());
      ASSERT_EQ(metrics.regions.size(), 3u);
      const RegionChoice &largest = metrics.regions[0], &smallest = metrics.regions[2];
      EXPECT_GT(largest.region.area, lateral.region.area);
      EXPECT_TRUE(largest.region.touches_proximal_edge);
      EXPECT_FALSE(largest.candidate);
      EXPECT_TRUE(largest.chosen_as.empty());
      EXPECT_EQ(metrics.regions[1].chosen_as, "lateral_epicondyle");
      EXPECT_LT(smallest.region.area, minimum_candidate_area);
      EXPECT_FALSE(smallest.region.touches_proximal_edge);
      EXPECT_FALSE(smallest.candidate);
      EXPECT_FALSE(metrics.feature("medial_epicondyle").found);
    }
}

TEST(Morphometrics, PureBulletHasNoFeaturesAndItsCylinderIsExact)
{
  const double R = 120.0;
  const SurfaceMap map = surface_map(bullet(R, 40.0, [](double, double) { return 0.0; }), no_trim);
  EXPECT_NEAR(2 * map.frame.radius, 2 * R, 1e-9);
  EXPECT_NEAR(map.tilt_deg, 0.0, 1e-6);
  // The cap top's quadratic fit leaves out the sphere's quartic term: below (3w)⁴/(8R³), w = 0.05 R
  // (the pole is a sample); h on the cap then errs by the shift of its centre over R at most.
  const double w = 0.05 * R, shift = map.frame.cap_centre_z - 40.0;
  std::printf("cap centre of the pure bullet: shift %.3e (bound %.3e)\n", shift, std::pow(3 * w, 4) / (8 * R * R * R));
  EXPECT_LT(std::abs(shift), std::pow(3 * w, 4) / (8 * R * R * R));
  double largest = 0;
  for (const double h : map.h)
    if (!std::isnan(h))
      largest = std::max(largest, std::abs(h));
  EXPECT_LE(largest, std::abs(shift) / R + 1e-9);
  EXPECT_TRUE(epicondyle_metrics(map).regions.empty());
}

// Points on one vertical line have no radius about their centroid: refused by name, not fitted.
TEST(Morphometrics, ASurfaceOnItsAxisIsRefusedByName)
{
  std::vector<dealii::Point<3>> line;
  for (unsigned int k = 0; k < 20; ++k)
    line.emplace_back(5.0, -3.0, 10.0 * k);
  try
    {
      surface_map(line, no_trim);
      FAIL() << "a surface on its axis was fitted";
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), "morphometrics: the cylinder fit gave no positive radius");
    }
}

TEST(Morphometrics, MetricsAreInvariantToScaleAndTranslationAlongZ)
{
  const EpicondyleMetrics a = epicondyle_metrics(surface_map(bullet(250.0, 0.0, sum_of(cap_bumps)), no_trim));
  const EpicondyleMetrics b = epicondyle_metrics(surface_map(bullet(750.0, 300.0, sum_of(cap_bumps)), no_trim));
  for (unsigned int k = 0; k < a.features.size(); ++k)
    {
      EXPECT_NEAR(a.features[k].region.area, b.features[k].region.area, 1e-9);
      EXPECT_NEAR(a.features[k].region.volume, b.features[k].region.volume, 1e-9);
    }
}

TEST(Morphometrics, MeanSurfacesGiveBackThePublishedMeanMapsAndTheirMetrics)
{
  // The clouds were built from the maps in the map's own frame (their attributes): steps 5–7 in
  // that frame must give the maps back, and the same metrics.
  for (const std::string group : {"DMSO", "GSK"})
    {
      const SurfaceMap map = surface_map(mean_surface(group), in_map_frame), published = published_map(group);
      double worst = 0;
      unsigned int compared = 0, empty_here = 0;
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 1; j < m; ++j) // row 0 is not in the clouds
          if (std::isfinite(published.at(i, j)))
            {
              if (!std::isfinite(map.at(i, j)))
                ++empty_here;
              else
                worst = std::max(worst, std::abs(map.at(i, j) - published.at(i, j))), ++compared;
            }
      std::printf("%s: %u bins compared, %u empty here, max |h - stored| = %.3e\n", group.c_str(), compared, empty_here,
                  worst);
      EXPECT_EQ(empty_here, 0u);
      EXPECT_LT(worst, 1e-9);

      // The maps differ only in row 0 (not in the clouds; 0 or empty in the published maps) and
      // the 11 empty bins at the GSK101 pole (filled here), which no region reaches.
      const EpicondyleMetrics from_surface = epicondyle_metrics(map), from_map = epicondyle_metrics(published);
      ASSERT_EQ(from_surface.regions.size(), from_map.regions.size()) << group;
      for (unsigned int k = 0; k < from_map.features.size(); ++k)
        {
          const MapRegion &a = from_surface.features[k].region, &b = from_map.features[k].region;
          EXPECT_EQ(from_surface.features[k].found, from_map.features[k].found);
          EXPECT_NEAR(a.area, b.area, 1e-9) << group << " " << from_map.features[k].name;
          EXPECT_NEAR(a.volume, b.volume, 1e-9) << group << " " << from_map.features[k].name;
          EXPECT_NEAR(a.centroid_azimuth_deg, b.centroid_azimuth_deg, 1e-6) << group << " " << from_map.features[k].name;
        }
    }
  // The published maps' epicondyles (the numbers): control lateral 1.61 R² at 111.5°,
  // GSK101 medial 0.82 R².
  const EpicondyleMetrics control = epicondyle_metrics(published_map("DMSO")), gsk = epicondyle_metrics(published_map("GSK"));
  EXPECT_NEAR(control.feature("lateral_epicondyle").region.area, 1.612, 0.001);
  EXPECT_NEAR(control.feature("lateral_epicondyle").region.centroid_azimuth_deg, 111.5, 0.1);
  EXPECT_NEAR(gsk.feature("medial_epicondyle").region.area, 0.818, 0.001);
}

TEST(Morphometrics, RefittedMeanSurfacesShowTheirEpicondylesWhole)
{
  // The default path (trim, cylinder refit): the control lateral epicondyle near +115° and the
  // GSK101 lateral and medial ones, each one region: the only candidate on its side, centred
  // within 5° of the published map's. The refit radius R' is below 1 (0.939, 0.967: the shaft of
  // the maps lies inside the cylinder each limb's whole shaft gave), which raises h to
  // (1 + h)/R' − 1, so the area lies between the published map's above 0.2 and above the level
  // 1.2 R' − 1 − |axis offset|/R' (before the fix: control lateral 0.000 R², GSK101 medial 0.55
  // R² for 0.82, cut at the cap base).
  struct Expected
  {
    std::string group, feature;
    double from_deg, to_deg;
  };
  for (const Expected &e : {Expected{"DMSO", "lateral_epicondyle", 0, 180}, Expected{"GSK", "lateral_epicondyle", 0, 180},
                            Expected{"GSK", "medial_epicondyle", -180, 0}})
    {
      const SurfaceMap map = surface_map(mean_surface(e.group), {}), published_h = published_map(e.group);
      const EpicondyleMetrics refit = epicondyle_metrics(map), published = epicondyle_metrics(published_h);
      const Feature &f = refit.feature(e.feature), &p = published.feature(e.feature);
      const double R = map.frame.radius, raised_level = 1.2 * R - 1 - std::hypot(map.frame.axis_x, map.frame.axis_y) / R;
      double largest_possible = 0;
      for (const MapRegion &r : map_regions(published_h.h, raised_level))
        if (std::abs(std::remainder(r.centroid_azimuth_deg - p.region.centroid_azimuth_deg, 360.0)) < 10)
          largest_possible = std::max(largest_possible, r.area);
      std::printf("%s %s: refit (R' = %.4f) %.4f R2 at %.1f deg; published map %.4f R2 at %.1f deg, %.4f above %.4f\n",
                  e.group.c_str(), e.feature.c_str(), R, f.region.area, f.region.centroid_azimuth_deg, p.region.area,
                  p.region.centroid_azimuth_deg, largest_possible, raised_level);
      ASSERT_TRUE(f.found) << e.group << " " << e.feature;
      EXPECT_EQ(candidates_within(refit, 0.2, e.from_deg, e.to_deg), 1u) << e.group << " " << e.feature;
      EXPECT_NEAR(f.region.centroid_azimuth_deg, p.region.centroid_azimuth_deg, 5) << e.group << " " << e.feature;
      EXPECT_GT(f.region.area, p.region.area) << e.group << " " << e.feature;
      EXPECT_LT(f.region.area, largest_possible) << e.group << " " << e.feature;
    }
}

TEST(Morphometrics, PublishedSeventeenDaySurfaceHasAMedialButNoLateralEpicondyle)
{
  // docs/model.md, after (M32): the 17-dpa mesh has no lateral epicondyle. Its published surface (FE frame, turned
  // 180° about z) shows a medial one near −90° of 0.680 R² (0.690 with the cap top at the point
  // nearest the axis instead of the smooth fit) and, on the radius side, only slivers: 0.010 R² at
  // the cap top and 0.030 R² at 141°, no candidates (against 1.02 ± 0.07 R² in the GSK101 group at
  // 33 dpa).
  std::vector<Point<3>> points = read_vtk_surface(JOINTCAL_DATA "/humerus/humerus_surface_17dpa_coarse.vtk", 0.0);
  EXPECT_EQ(points.size(), 896u * 121u); // 11 × 11 per quadrilateral
  rotate_half_turn_about_z(points);
  const EpicondyleMetrics m = epicondyle_metrics(surface_map(points, {}));
  const Feature &medial = m.feature("medial_epicondyle"), &lateral = m.feature("lateral_epicondyle");
  ASSERT_TRUE(medial.found);
  EXPECT_NEAR(medial.region.centroid_azimuth_deg, -88, 2);
  EXPECT_NEAR(medial.region.area, 0.68, 0.01);
  EXPECT_FALSE(lateral.found);
  EXPECT_EQ(lateral.region.area, 0.0);
  bool sliver = false;
  for (const auto &c : m.regions)
    if (c.region.level > 0 && c.region.centroid_azimuth_deg > 0 && c.region.centroid_azimuth_deg < 180)
      sliver = sliver || (!c.candidate && c.region.area < minimum_candidate_area && c.region.area > 0.005);
  EXPECT_TRUE(sliver);

  // Its quadrilaterals interpolated onto the map (as `morphometrics` maps a VTK surface and the fit
  // its FE shapes) give the same features within 2 % of the binned lattice's.
  QuadSurface surface = read_vtk_quadrilaterals(JOINTCAL_DATA "/humerus/humerus_surface_17dpa_coarse.vtk", 0.0);
  rotate_half_turn_about_z(surface.vertices);
  const EpicondyleMetrics interpolated = epicondyle_metrics(interpolated_surface_map(surface.vertices, surface.quads, 11, {}));
  std::printf("17-dpa medial epicondyle: binned %.4f R2, interpolated %.4f R2\n", medial.area,
              interpolated.feature("medial_epicondyle").area);
  EXPECT_NEAR(interpolated.feature("medial_epicondyle").area / medial.area, 1.0, 0.02);
  EXPECT_FALSE(interpolated.feature("lateral_epicondyle").found);
}

TEST(Morphometrics, BadMapOrPointCloudDatasetsAreOneLineMessagesNamingFileAndDataset)
{
  const std::string maps = JOINTCAL_DATA "/maps/heatmap_means.h5",
                    surfaces = JOINTCAL_DATA "/maps/mean_surfaces.h5";
  auto message = [](const std::function<void()> &read) {
    try
      {
        read();
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string("(no error)");
  };
  const struct
  {
    std::function<void()> read;
    std::string expected;
  } cases[] = {
    {[&] { read_surface_map(maps, "/NoSuchMap"); }, maps + ": no readable dataset '/NoSuchMap' (a map of 209 x 152 bins)"},
    {[&] { read_surface_map(surfaces, "/humerus_DMSO/Location"); },
     surfaces + ": dataset '/humerus_DMSO/Location' is 31559 x 3, a map is 209 x 152 (azimuth x proximo-distal bins) "
                "or those 31768 values in a row"},
    {[&] { read_surface_map(maps, "/azimuth_rad"); },
     maps + ": dataset '/azimuth_rad' is 209, a map is 209 x 152 (azimuth x proximo-distal bins) or those 31768 "
            "values in a row"},
    {[&] { read_surface_map(surfaces, "/humerus_DMSO"); },
     surfaces + ": no readable dataset '/humerus_DMSO' (a map of 209 x 152 bins)"},
    {[&] { read_point_cloud(maps, "/DMSO_HeatmapMean"); },
     maps + ": dataset '/DMSO_HeatmapMean' is 209 x 152, a point cloud is (points) x 3"},
    {[&] { read_surface_map(JOINTCAL_DATA "/humerus/humerus_surface_17dpa_coarse.vtk", "/x"); },
     JOINTCAL_DATA "/humerus/humerus_surface_17dpa_coarse.vtk: no readable dataset '/x' (a map of 209 x 152 bins)"},
  };
  for (const auto &c : cases)
    EXPECT_EQ(message(c.read), c.expected);
}
