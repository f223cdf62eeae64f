#include "inverse/morphometrics/MorphometricsCommand.h"

#include "forward/ParameterFile.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/SurfaceInput.h"
#include "inverse/RunOutputs.h"

#include <deal.II/base/hdf5.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

namespace jointcal
{
  namespace
  {
    void write_map(const std::string &file, const MorphometricsSettings &s, const SurfaceMap &map,
                   const EpicondyleMetrics &m)
    {
      using namespace dealii;
      HDF5::File h5(file, HDF5::File::FileAccessMode::create);
      auto in = h5.create_group("inputs");
      in.set_attribute("surface", s.surface);
      in.set_attribute("frame", s.frame);
      in.set_attribute("displacement_scale", s.displacement_scale);
      in.set_attribute("trim_fraction", s.map.trim_fraction);
      auto g = h5.create_group("map");
      g.set_attribute("layout", std::string("h[i * 152 + j]: azimuth bin i (theta = -pi + (i + 1) 2pi/209), "
                                            "height bin j (Y = j 2pi/209); NaN = empty"));
      g.write_dataset("h", map.h);
      std::vector<double> azimuth, height;
      for (unsigned int i = 0; i < SurfaceMap::n_azimuth; ++i)
        azimuth.push_back(SurfaceMap::azimuth(i));
      for (unsigned int j = 0; j < SurfaceMap::n_height; ++j)
        height.push_back(SurfaceMap::height(j));
      g.write_dataset("azimuth_rad", azimuth);
      g.write_dataset("height", height);
      auto f = h5.create_group("frame");
      f.set_attribute("radius", map.frame.radius);
      f.set_attribute("axis_x", map.frame.axis_x);
      f.set_attribute("axis_y", map.frame.axis_y);
      f.set_attribute("cap_centre_z", map.frame.cap_centre_z);
      f.set_attribute("tilt_deg", map.tilt_deg);
      auto features = h5.create_group("features");
      for (const auto &feature : m.features)
        {
          auto k = features.create_group(feature.name);
          k.set_attribute("found", feature.found ? 1u : 0u);
          k.set_attribute("area", feature.region.area);
          k.set_attribute("volume", feature.region.volume);
          k.set_attribute("level", feature.region.level);
          k.set_attribute("centroid_azimuth_deg", feature.region.centroid_azimuth_deg);
          k.set_attribute("centroid_height", feature.region.centroid_height);
        }
    }

  } // namespace

  int run_morphometrics(const MorphometricsSettings &s)
    {
      if (s.frame != "aligned" && s.frame != "fe")
        throw InputError("option --frame: unknown frame '" + s.frame + "' (known: aligned, fe)");
      std::vector<dealii::Point<3>> points = s.dataset.empty() ? read_vtk_surface(s.surface, s.displacement_scale)
                                                               : read_point_cloud(s.surface, s.dataset);
      if (s.frame == "fe")
        rotate_half_turn_about_z(points);
      const SurfaceMap map = surface_map(points, s.map);
      const EpicondyleMetrics m = epicondyle_metrics(map);
      std::printf("%s: %zu points sampled, %u on the map; fitted diameter %.4g (input units), axis (%.3g, %.3g), "
                  "tilt of a free axis %.2f deg, cap centre z = %.4g\n",
                  s.surface.c_str(), points.size(), map.points_used, 2 * map.frame.radius, map.frame.axis_x,
                  map.frame.axis_y, map.tilt_deg, map.frame.cap_centre_z);
      std::printf("%-20s %6s %10s %10s %10s %9s\n", "feature", "level", "area [R2]", "volume[R3]", "azimuth", "height");
      for (const auto &f : m.features)
        if (f.found)
          std::printf("%-20s %+6.1f %10.4f %10.4f %9.1f° %9.3f\n", f.name.c_str(), f.region.level, f.region.area,
                      f.region.volume, f.region.centroid_azimuth_deg, f.region.centroid_height);
        else
          std::printf("%-20s %+6.1f %10s %10s   (absent: counts as area 0, volume 0)\n", f.name.c_str(), f.region.level,
                      "0", "0");
      std::printf("%zu regions beyond +-0.2 in all\n", m.regions.size());

      write_map(s.output, s, map, m);
      std::vector<std::string> outputs = {s.output};
      draw_report_figure("surface_map.py", s.output, s.figure, outputs);
      if (!s.summary.empty())
        {
          nlohmann::json j;
          j["command"] = "morphometrics";
          j["input"] = s.surface;
          j["units"] = "areas in R^2, volumes in R^3 of the fitted radius R; diameter in the input's length unit";
          j["fitted_diameter"] = 2 * map.frame.radius;
          j["tilt_deg"] = map.tilt_deg;
          for (const auto &f : m.features)
            j["features"][f.name] = {{"found", f.found}, {"area", f.region.area}, {"volume", f.region.volume},
                                     {"centroid_azimuth_deg", f.region.centroid_azimuth_deg}};
          j["status"] = "done";
          write_json_summary(s.summary, j, outputs);
        }
      print_outputs(outputs);
      return 0;
    }

  void add_morphometrics_command(CLI::App &app, int &status)
  {
    auto s = std::make_shared<MorphometricsSettings>();
    auto *cmd = app.add_subcommand("morphometrics", "2-D surface map and epicondyle metrics of a humerus surface "
                                                    "(MORPHOMETRICS.md)");
    cmd->add_option("SURFACE", s->surface, "legacy-VTK quadrilateral surface (e.g. the output of forward humerus "
                                           "--surface-vtk), or an HDF5 point cloud with --dataset")
      ->required()->check(CLI::ExistingFile);
    cmd->add_option("--dataset", s->dataset, "HDF5 dataset of shape (points, 3), e.g. /humerus_DMSO/Location");
    cmd->add_option("--frame", s->frame, "aligned (z distal up, lateral +y; default) | fe (the paper's FE frame: "
                                         "turned 180 deg about z first)");
    cmd->add_option("--displacement-scale", s->displacement_scale,
                    "VTK: shape = X + S u (e.g. 3600 cycles of a cycle's displacement; default 0)");
    cmd->add_option("--trim", s->map.trim_fraction, "proximal fraction of the z-extent cut (FE 0.02, segmented 0.2)");
    cmd->add_option("--cylinder-loss", s->map.cylinder_loss, "none | huber: loss of the cylinder fit");
    cmd->add_option("--output", s->output, "HDF5 file of the map and metrics (default morphometrics.h5)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--figure", s->figure, "figure of the map with its +-0.2 contours (PNG; empty: none)");
    cmd->callback([s, &status]() { status = run_morphometrics(*s); });
  }
} // namespace jointcal
