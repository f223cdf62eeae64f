// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/MeanMaps.h"

#include "forward/ParameterFile.h"
#include "forward/io/Hdf5Probe.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/SurfaceMap.h"

#include <cmath>
#include <limits>

namespace jointcal
{
  MeanMaps read_mean_maps(const std::string &file)
  {
    MeanMaps m;
    m.file = file;
    const std::string what = "heatmap_means.h5 layout: 209 x 152 azimuth x proximo-distal bins";
    const Hdf5Dataset dmso = read_hdf5_dataset(file, "/DMSO_HeatmapMean", what); // read-only: ranks read at once
    const Hdf5Dataset gsk = read_hdf5_dataset(file, "/GSK_HeatmapMean", what);
    const std::vector<hsize_t> shape{SurfaceMap::n_azimuth, SurfaceMap::n_height};
    if (dmso.shape != shape || gsk.shape != shape)
      throw InputError(file + ": the mean maps must be 209 x 152 (azimuth x proximo-distal bins), not " +
                       dmso.shape_text() + " and " + gsk.shape_text());
    m.control = dmso.values, m.gsk101 = gsk.values; // row-major [i * 152 + j], the layout of SurfaceMap::h
    return m;
  }

  double map_rms(const std::vector<double> &a, const std::vector<double> &b, const double from_height)
  {
    double sum = 0;
    unsigned int n = 0;
    for (unsigned int i = 0; i < SurfaceMap::n_azimuth; ++i)
      for (unsigned int j = 0; j < SurfaceMap::n_height; ++j)
        {
          const std::size_t k = i * SurfaceMap::n_height + j;
          if (SurfaceMap::height(j) >= from_height && std::isfinite(a[k]) && std::isfinite(b[k]))
            sum += (a[k] - b[k]) * (a[k] - b[k]), ++n;
        }
    return n > 0 ? std::sqrt(sum / n) : std::numeric_limits<double>::quiet_NaN();
  }

  MapMisfit map_misfit(const MeanMaps &m, const std::vector<double> &control, const std::vector<double> &gsk101,
                       const double from_height)
  {
    std::vector<double> predicted_effect(control.size()), measured_effect(control.size());
    for (std::size_t k = 0; k < control.size(); ++k)
      predicted_effect[k] = control[k] - gsk101[k], measured_effect[k] = m.control[k] - m.gsk101[k];
    return {map_rms(control, m.control, from_height), map_rms(gsk101, m.gsk101, from_height),
            map_rms(predicted_effect, measured_effect, from_height)};
  }

  std::vector<std::pair<std::string, double>> centroid_azimuths(const std::vector<double> &h)
  {
    SurfaceMap map;
    map.h = h;
    std::vector<std::pair<std::string, double>> azimuth;
    for (const Feature &f : epicondyle_metrics(map).features)
      azimuth.emplace_back(f.name, f.found ? f.region.centroid_azimuth_deg : std::numeric_limits<double>::quiet_NaN());
    return azimuth;
  }
} // namespace jointcal
