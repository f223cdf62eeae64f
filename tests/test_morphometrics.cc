// The shape-metric pipeline (MORPHOMETRICS.md checks): Gaussian bumps of known area and volume,
// on the map and through the whole surface → map → metrics pipeline; a pure bullet; invariance
// under scaling and translation along z; the published mean surfaces giving back the published
// mean maps.
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/SurfaceInput.h"
#include "forward/morphometrics/SurfaceMap.h"

#include <deal.II/base/hdf5.h>
#include <deal.II/lac/full_matrix.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace jointcal;
using dealii::Point;

namespace
{
  struct Bump
  {
    double amplitude, sigma, azimuth, height; // h = A exp(−r²/(2σ²)) about (azimuth, height) of the map
    double operator()(double X, double Y) const
    {
      const double dx = std::remainder(X - azimuth, 2 * M_PI), dy = Y - height;
      return amplitude * std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
    }
    // MORPHOMETRICS.md: the region above 0.2 (below −0.2 for A < 0).
    double area() const { return 2 * M_PI * sigma * sigma * std::log(std::abs(amplitude) / 0.2); }
    double volume() const
    {
      const double a = std::abs(amplitude);
      return std::copysign(2 * M_PI * sigma * sigma * (a - 0.2 - 0.2 * std::log(a / 0.2)), amplitude);
    }
  };

  // On the cap, clear of the shaft points the cylinder is fitted to (a feature on those biases the
  // fitted axis, as it would in the paper's pipeline).
  const std::vector<Bump> bumps = {{0.6, 0.2, 110 * M_PI / 180, 3.75},  // lateral epicondyle
                                   {0.4, 0.15, -75 * M_PI / 180, 3.8},  // medial
                                   {-0.5, 0.2, 20 * M_PI / 180, 3.8}};  // anterior concavity

  double bumpy(double X, double Y)
  {
    double h = 0;
    for (const auto &b : bumps)
      h += b(X, Y);
    return h;
  }

  // A bullet of radius R (shaft of 3.5 R under a hemispherical cap centred at z0) whose normalised
  // distance is h(azimuth, map height), sampled every `step` in both map coordinates.
  std::vector<Point<3>> bullet(double R, double z0, const std::function<double(double, double)> &h, double step = 0.01)
  {
    std::vector<Point<3>> p;
    for (double X = -M_PI; X < M_PI; X += step)
      for (double Y = -0.5; Y <= 3.0 + M_PI / 2; Y += step)
        {
          const double r = R * (1 + h(X, Y));
          if (Y <= 3.0)
            p.emplace_back(r * std::cos(X), r * std::sin(X), z0 + R * (Y - 3.0));
          else
            {
              const double e = Y - 3.0;
              p.emplace_back(r * std::cos(e) * std::cos(X), r * std::cos(e) * std::sin(X), z0 + r * std::sin(e));
            }
        }
    p.emplace_back(0, 0, z0 + R * (1 + h(0, 3.0 + M_PI / 2))); // the pole
    return p;
  }

  const SurfaceMapOptions no_trim = [] {
    SurfaceMapOptions o;
    o.trim_fraction = 0;
    return o;
  }();

  void expect_bumps(const EpicondyleMetrics &m, double tolerance)
  {
    const char *names[] = {"lateral_epicondyle", "medial_epicondyle", "anterior_concavity"};
    for (unsigned int k = 0; k < 3; ++k)
      {
        const Feature &f = m.feature(names[k]);
        ASSERT_TRUE(f.found) << names[k];
        EXPECT_NEAR(f.region.area / bumps[k].area(), 1.0, tolerance) << names[k];
        EXPECT_NEAR(f.region.volume / bumps[k].volume(), 1.0, tolerance) << names[k];
      }
    EXPECT_FALSE(m.feature("posterior_concavity").found);
    EXPECT_EQ(m.feature("posterior_concavity").region.area, 0.0);
  }
} // namespace

TEST(Morphometrics, GaussianBumpsOnTheMapHaveTheirExactAreaAndVolume)
{
  SurfaceMap map;
  map.h.resize(SurfaceMap::n_azimuth * SurfaceMap::n_height);
  for (unsigned int i = 0; i < SurfaceMap::n_azimuth; ++i)
    for (unsigned int j = 0; j < SurfaceMap::n_height; ++j)
      map.h[i * SurfaceMap::n_height + j] = bumpy(SurfaceMap::azimuth(i), SurfaceMap::height(j));
  // Linear interpolation on bins of s = 0.03 against σ ≥ 0.15: relative errors of order (s/σ)²
  // = 0.04 times a constant below one half (measured: areas 3e-3, volumes 1.5e-2).
  expect_bumps(epicondyle_metrics(map), 0.02);
  EXPECT_NEAR(epicondyle_metrics(map).feature("lateral_epicondyle").region.centroid_azimuth_deg, 110, 0.5);
}

TEST(Morphometrics, PipelineRecoversBumpsOfASyntheticBullet)
{
  const SurfaceMap map = surface_map(bullet(250.0, 0.0, bumpy), no_trim);
  EXPECT_NEAR(map.frame.radius, 250.0, 0.1);
  expect_bumps(epicondyle_metrics(map), 0.02);
}

TEST(Morphometrics, PureBulletHasNoFeaturesAndItsCylinderIsExact)
{
  const SurfaceMap map = surface_map(bullet(120.0, 40.0, [](double, double) { return 0.0; }), no_trim);
  EXPECT_NEAR(2 * map.frame.radius, 240.0, 1e-9);
  EXPECT_NEAR(map.tilt_deg, 0.0, 1e-6);
  EXPECT_NEAR(map.frame.cap_centre_z, 40.0, 1e-9);
  double largest = 0;
  for (const double h : map.h)
    if (!std::isnan(h))
      largest = std::max(largest, std::abs(h));
  EXPECT_LT(largest, 1e-9);
  EXPECT_TRUE(epicondyle_metrics(map).regions.empty());
}

TEST(Morphometrics, MetricsAreInvariantToScaleAndTranslationAlongZ)
{
  const EpicondyleMetrics a = epicondyle_metrics(surface_map(bullet(250.0, 0.0, bumpy), no_trim));
  const EpicondyleMetrics b = epicondyle_metrics(surface_map(bullet(750.0, 300.0, bumpy), no_trim));
  for (unsigned int k = 0; k < a.features.size(); ++k)
    {
      EXPECT_NEAR(a.features[k].region.area, b.features[k].region.area, 1e-9);
      EXPECT_NEAR(a.features[k].region.volume, b.features[k].region.volume, 1e-9);
    }
}

TEST(Morphometrics, MeanSurfacesGiveBackThePublishedMeanMaps)
{
  // The clouds were built from the maps in units of the radius, the shaft axis on z and the cap
  // centred at z = 3 (their attributes): steps 5–7 in that frame must give the maps back. Refitting
  // the frame does not: the maps' shaft rows average h = −0.059 (DMSO) and −0.031 (GSK), since
  // every limb's cylinder was fitted to its whole shaft, of which a map shows the top 3 radii.
  using namespace dealii;
  HDF5::File surfaces(JOINTCAL_SHARED_DATA "/maps/mean_surfaces.h5", HDF5::File::FileAccessMode::open);
  HDF5::File maps(JOINTCAL_SHARED_DATA "/maps/heatmap_means.h5", HDF5::File::FileAccessMode::open);
  SurfaceMapOptions o = no_trim;
  o.frame = {1.0, 0.0, 0.0, 3.0};
  for (const auto &[cloud, stored] : {std::pair<std::string, std::string>{"humerus_DMSO", "DMSO_HeatmapMean"},
                                      {"humerus_GSK", "GSK_HeatmapMean"}})
    {
      const auto xyz = surfaces.open_group(cloud).open_dataset("Location").read<FullMatrix<double>>();
      std::vector<Point<3>> points;
      for (unsigned int k = 0; k < xyz.m(); ++k)
        if (std::isfinite(xyz(k, 0)))
          points.emplace_back(xyz(k, 0), xyz(k, 1), xyz(k, 2));
      const SurfaceMap map = surface_map(points, o);
      const auto reference = maps.open_dataset(stored).read<FullMatrix<double>>();
      double worst = 0;
      unsigned int compared = 0, empty_here = 0;
      for (unsigned int i = 0; i < SurfaceMap::n_azimuth; ++i)
        for (unsigned int j = 1; j < SurfaceMap::n_height; ++j) // row 0 is not in the clouds
          if (std::isfinite(reference(i, j)))
            {
              if (!std::isfinite(map.at(i, j)))
                ++empty_here;
              else
                worst = std::max(worst, std::abs(map.at(i, j) - reference(i, j))), ++compared;
            }
      std::printf("%s: %u bins compared, %u empty here, max |h - stored| = %.3e\n", cloud.c_str(), compared, empty_here,
                  worst);
      EXPECT_EQ(empty_here, 0u);
      EXPECT_LT(worst, 1e-9);
    }
}

TEST(Morphometrics, PublishedSeventeenDaySurfaceHasAMedialButNoRealLateralEpicondyle)
{
  // MODEL.md: the 17-dpa mesh has no lateral epicondyle. Its published surface (FE frame, turned
  // 180° about z) shows a medial one near −90° and, on the radius side, only a sliver of 0.011 R²
  // at the cap top, against 1.02 ± 0.07 R² in the GSK101 group at 33 dpa.
  std::vector<Point<3>> points = read_vtk_surface(JOINTCAL_SHARED_DATA "/humerus/humerus_surface_17dpa_coarse.vtk", 0.0);
  EXPECT_EQ(points.size(), 896u * 121u); // 11 × 11 per quadrilateral
  rotate_half_turn_about_z(points);
  const EpicondyleMetrics m = epicondyle_metrics(surface_map(points, {}));
  const Feature &medial = m.feature("medial_epicondyle"), &lateral = m.feature("lateral_epicondyle");
  ASSERT_TRUE(medial.found);
  EXPECT_NEAR(medial.region.centroid_azimuth_deg, -88, 2);
  EXPECT_NEAR(medial.region.area, 0.69, 0.01);
  EXPECT_LT(lateral.region.area, 0.02);
}
