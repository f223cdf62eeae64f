#include "inverse/humerus/MeanMaps.h"

#include "forward/ParameterFile.h"
#include "forward/io/Hdf5Probe.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/SurfaceMap.h"

#include <deal.II/base/hdf5.h>
#include <deal.II/lac/full_matrix.h>

#include <cmath>
#include <limits>

namespace jointcal
{
  MeanMaps read_mean_maps(const std::string &file)
  {
    const std::string layout = file + ": no readable datasets DMSO_HeatmapMean and GSK_HeatmapMean (heatmap_means.h5 layout)";
    if (!hdf5_has_object(file, "/DMSO_HeatmapMean") || !hdf5_has_object(file, "/GSK_HeatmapMean"))
      throw InputError(layout);
    MeanMaps m;
    m.file = file;
    try
      {
        dealii::HDF5::File h5(file, dealii::HDF5::File::FileAccessMode::open);
        const auto dmso = h5.open_dataset("DMSO_HeatmapMean").read<dealii::FullMatrix<double>>();
        const auto gsk = h5.open_dataset("GSK_HeatmapMean").read<dealii::FullMatrix<double>>();
        if (dmso.m() != SurfaceMap::n_azimuth || dmso.n() != SurfaceMap::n_height || gsk.m() != dmso.m() ||
            gsk.n() != dmso.n())
          throw InputError(file + ": the mean maps must be 209 x 152 (azimuth x proximo-distal bins)");
        for (unsigned int i = 0; i < SurfaceMap::n_azimuth; ++i)
          for (unsigned int j = 0; j < SurfaceMap::n_height; ++j)
            m.control.push_back(dmso(i, j)), m.gsk101.push_back(gsk(i, j));
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &)
      {
        throw InputError(layout);
      }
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
