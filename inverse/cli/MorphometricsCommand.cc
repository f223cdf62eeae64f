// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/MorphometricsCommand.h"

#include "forward/ParameterFile.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/InterpolatedMap.h"
#include "forward/morphometrics/SurfaceInput.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/RunOutputs.h"
#include "inverse/cli/OptionChecks.h"

#include <deal.II/base/hdf5.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <limits>
#include <memory>

namespace jointcal
{
  namespace
  {
    // Steps 2–7 as the frame asks: the given frame is the map's own (no cylinder refit), and its
    // map begins at Y = 0, so it trims nothing unless --trim says otherwise.
    SurfaceMapOptions map_options(const MorphometricsSettings &s)
    {
      SurfaceMapOptions o = s.map;
      if (s.frame == SurfaceFrame::given)
        o.frame = map_frame(o.shaft_height), o.trim_fraction = 0;
      o.trim_fraction = s.trim_fraction.value_or(o.trim_fraction);
      return o;
    }

    // The map of the input: an existing one (steps 8–10 only), that of a point cloud (binned), or
    // that of a VTK surface (interpolated, on the 11 × 11 lattice of each quadrilateral).
    SurfaceMap input_map(const MorphometricsSettings &s, std::size_t &points_read)
    {
      if (!s.map_dataset.empty())
        return read_surface_map(s.surface, s.map_dataset);
      if (s.dataset.empty())
        {
          QuadSurface surface = read_vtk_quadrilaterals(s.surface, s.displacement_scale);
          points_read = surface.vertices.size();
          if (s.frame == SurfaceFrame::fe)
            rotate_half_turn_about_z(surface.vertices);
          return interpolated_surface_map(surface.vertices, surface.quads, 11, map_options(s));
        }
      std::vector<dealii::Point<3>> points = read_point_cloud(s.surface, s.dataset);
      points_read = points.size();
      if (s.frame == SurfaceFrame::fe)
        rotate_half_turn_about_z(points);
      return surface_map(points, map_options(s));
    }

    // What step 9 made of a region, in words.
    std::string role(const RegionChoice &c)
    {
      if (!c.chosen_as.empty())
        return c.chosen_as;
      if (c.candidate)
        return "candidate, not the largest on its side";
      return c.region.touches_proximal_edge ? "no candidate: touches the proximal edge" : "no candidate: area < 0.04";
    }

    // The index in m.features of the feature a region was chosen as, −1 for none.
    int feature_index(const EpicondyleMetrics &m, const RegionChoice &c)
    {
      for (std::size_t k = 0; k < m.features.size(); ++k)
        if (m.features[k].name == c.chosen_as)
          return int(k);
      return -1;
    }

    void print_metrics(const MorphometricsSettings &s, const SurfaceMap &map, const EpicondyleMetrics &m,
                       std::size_t points_read)
    {
      if (!s.map_dataset.empty())
        std::printf("%s: map '%s' (209 x 152 bins), steps 8-10 only\n", s.surface.c_str(), s.map_dataset.c_str());
      else if (s.frame == SurfaceFrame::given)
        std::printf("%s: %zu points read, %u on the map; given frame (no refit): radius %.4g, axis (%.3g, %.3g), "
                    "cap centre z = %.4g\n",
                    s.surface.c_str(), points_read, map.points_used, map.frame.radius, map.frame.axis_x,
                    map.frame.axis_y, map.frame.cap_centre_z);
      else
        std::printf("%s: %zu points read, %u on the map; fitted diameter %.4g (input units), axis (%.3g, %.3g), "
                    "tilt of a free axis %.2f deg, cap centre z = %.4g\n",
                    s.surface.c_str(), points_read, map.points_used, 2 * map.frame.radius, map.frame.axis_x,
                    map.frame.axis_y, map.tilt_deg, map.frame.cap_centre_z);
      std::printf("%-20s %6s %10s %10s %10s %9s %8s\n", "feature", "level", "area [R2]", "volume[R3]", "azimuth", "height",
                  "presence");
      for (const auto &f : m.features)
        if (f.found)
          std::printf("%-20s %+6.1f %10.4f %10.4f %9.1f° %9.3f %8.3f\n", f.name.c_str(), f.region.level, f.area, f.volume,
                      f.region.centroid_azimuth_deg, f.region.centroid_height, f.presence);
        else
          std::printf("%-20s %+6.1f %10s %10s   (absent: counts as area 0, volume 0)\n", f.name.c_str(), f.region.level,
                      "0", "0");
      std::printf("%zu regions beyond +-0.2 (candidacy: 0 below %.3f R2, 1 above %.3f R2, 0 touching the proximal edge; "
                  "each feature the soft maximum of the candidates on its side, %.0f deg ramps at its ends):\n",
                  m.regions.size(), minimum_candidate_area - candidate_area_ramp,
                  minimum_candidate_area + candidate_area_ramp, side_ramp_deg);
      std::printf("  %6s %10s %9s %10s %10s  %s\n", "level", "azimuth", "height", "area [R2]", "volume[R3]", "chosen as");
      for (const auto &c : m.regions)
        std::printf("  %+6.1f %9.1f° %9.3f %10.4f %10.4f  %s\n", c.region.level, c.region.centroid_azimuth_deg,
                    c.region.centroid_height, c.region.area, c.region.volume, role(c).c_str());
    }

    void write_result(const std::string &file, const MorphometricsSettings &s, const SurfaceMap &map,
                      const EpicondyleMetrics &m)
    {
      using namespace dealii;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const bool framed = map.frame.radius > 0; // not with --map
      write_atomically(file, [&](const std::string &temporary) {
        HDF5::File h5(temporary, HDF5::File::FileAccessMode::create);
        write_run_record(h5, "morphometrics");
        auto in = h5.create_group("inputs");
        in.set_attribute("surface", s.surface);
        write_file_hash(in, "surface", s.surface);
        in.set_attribute("frame", s.map_dataset.empty() ? word(surface_frames(), s.frame) : std::string("(a given map)"));
        in.set_attribute("dataset", s.dataset);
        in.set_attribute("map", s.map_dataset);
        in.set_attribute("displacement_scale", s.displacement_scale);
        in.set_attribute("trim_fraction", framed ? map_options(s).trim_fraction : nan);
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
        f.set_attribute("radius", framed ? map.frame.radius : nan);
        f.set_attribute("axis_x", framed ? map.frame.axis_x : nan);
        f.set_attribute("axis_y", framed ? map.frame.axis_y : nan);
        f.set_attribute("cap_centre_z", framed ? map.frame.cap_centre_z : nan);
        f.set_attribute("tilt_deg", framed ? map.tilt_deg : nan);
        auto features = h5.create_group("features");
        for (const auto &feature : m.features)
          {
            auto k = features.create_group(feature.name);
            k.set_attribute("found", feature.found ? 1u : 0u);
            k.set_attribute("area", feature.area);
            k.set_attribute("volume", feature.volume);
            k.set_attribute("presence", feature.presence);
            k.set_attribute("level", feature.region.level);
            k.set_attribute("centroid_azimuth_deg", feature.found ? feature.region.centroid_azimuth_deg : nan);
            k.set_attribute("centroid_height", feature.found ? feature.region.centroid_height : nan);
          }
        auto r = h5.create_group("regions");
        r.set_attribute("count", unsigned(m.regions.size()));
        std::string names;
        for (const auto &feature : m.features)
          names += (names.empty() ? "" : ", ") + feature.name;
        r.set_attribute("chosen_as", "index of the feature (" + names + "), -1 for none");
        if (m.regions.empty())
          return;
        std::vector<double> level, area, volume, centroid_azimuth, centroid_height, candidacy;
        std::vector<int> candidate, proximal_edge, chosen_as;
        for (const auto &c : m.regions)
          {
            level.push_back(c.region.level), area.push_back(c.region.area), volume.push_back(c.region.volume);
            centroid_azimuth.push_back(c.region.centroid_azimuth_deg), centroid_height.push_back(c.region.centroid_height);
            candidate.push_back(c.candidate), proximal_edge.push_back(c.region.touches_proximal_edge);
            candidacy.push_back(c.candidacy);
            chosen_as.push_back(feature_index(m, c));
          }
        r.write_dataset("level", level);
        r.write_dataset("area", area);
        r.write_dataset("volume", volume);
        r.write_dataset("centroid_azimuth_deg", centroid_azimuth);
        r.write_dataset("centroid_height", centroid_height);
        r.write_dataset("candidate", candidate);
        r.write_dataset("candidacy", candidacy);
        r.write_dataset("touches_proximal_edge", proximal_edge);
        r.write_dataset("chosen_as", chosen_as);
      });
    }

    nlohmann::json summary(const MorphometricsSettings &s, const SurfaceMap &map, const EpicondyleMetrics &m)
    {
      const bool framed = map.frame.radius > 0;
      nlohmann::json j;
      j["command"] = "morphometrics";
      j["input"] = s.surface;
      j["dataset"] = s.map_dataset.empty() ? s.dataset : s.map_dataset;
      j["frame"] = s.map_dataset.empty() ? word(surface_frames(), s.frame) : "(a given map)";
      j["units"] = "areas in R^2, volumes in R^3 of the fitted radius R; diameter in the input's length unit";
      j["fitted_diameter"] = framed ? nlohmann::json(2 * map.frame.radius) : nlohmann::json();
      j["tilt_deg"] = framed ? nlohmann::json(map.tilt_deg) : nlohmann::json();
      for (const auto &f : m.features)
        j["features"][f.name] = {{"found", f.found},
                                 {"level", f.region.level},
                                 {"area", f.area},
                                 {"volume", f.volume},
                                 {"presence", f.presence},
                                 {"centroid_azimuth_deg", f.found ? nlohmann::json(f.region.centroid_azimuth_deg) : nlohmann::json()},
                                 {"centroid_height", f.found ? nlohmann::json(f.region.centroid_height) : nlohmann::json()}};
      j["candidates"] = "candidacy 0 below 0.04 R^2, 1 above 0.06 R^2 (a smoothstep), 0 touching the proximal edge; "
                        "each feature the soft maximum (tau 0.01 R^2) of the candidates on its side, 10 deg ramps at its ends";
      j["regions"] = nlohmann::json::array();
      for (const auto &c : m.regions)
        j["regions"].push_back({{"level", c.region.level},
                                {"centroid_azimuth_deg", c.region.centroid_azimuth_deg},
                                {"centroid_height", c.region.centroid_height},
                                {"area", c.region.area},
                                {"volume", c.region.volume},
                                {"candidate", c.candidate},
                                {"candidacy", c.candidacy},
                                {"touches_proximal_edge", c.region.touches_proximal_edge},
                                {"chosen_as", c.chosen_as.empty() ? nlohmann::json() : nlohmann::json(c.chosen_as)}});
      j["status"] = "done";
      return j;
    }
  } // namespace

  int run_morphometrics(const MorphometricsSettings &s)
  {
    require_writable({{"--output", s.output}, {"--summary", s.summary}, {"--figure", s.figure}});
    std::size_t points_read = 0;
    const SurfaceMap map = input_map(s, points_read);
    const EpicondyleMetrics m = epicondyle_metrics(map);
    print_metrics(s, map, m, points_read);

    write_result(s.output, s, map, m);
    std::vector<std::string> outputs = {s.output};
    draw_report_figure("surface_map.py", s.output, s.figure, outputs);
    if (!s.summary.empty())
      write_json_summary(s.summary, summary(s, map, m), outputs);
    print_outputs(outputs);
    return 0;
  }

  void add_morphometrics_command(CLI::App &app, int &status)
  {
    auto s = std::make_shared<MorphometricsSettings>();
    auto *cmd = app.add_subcommand("morphometrics", "2-D surface map and epicondyle metrics of a humerus surface "
                                                    "(docs/morphometrics.md)");
    cmd->add_option("SURFACE", s->surface, "legacy-VTK quadrilateral surface (e.g. the output of forward humerus "
                                           "--surface-vtk), or an HDF5 file with --dataset or --map")
      ->required()->check(CLI::ExistingFile);
    auto *dataset = cmd->add_option("--dataset", s->dataset,
                                    "HDF5 point cloud of shape (points, 3), e.g. /humerus_DMSO/Location");
    auto *frame = add_choice(*cmd, "--frame", s->frame, surface_frames(),
                             "aligned (z distal up, lateral +y; default) | fe (the paper's FE frame: turned 180 deg "
                                  "about z first) | given (already in the map's frame: axis z, radius 1, cap centre "
                                  "at z = 3; no cylinder refit, no trim)");
    auto *scale = cmd->add_option("--displacement-scale", s->displacement_scale,
                                  "VTK: shape = X + S u (e.g. 3600 cycles of a cycle's displacement; default 0)")
      ->check(checks::finite());
    auto *trim = cmd->add_option("--trim", s->trim_fraction,
                                 "proximal fraction of the z-extent cut (default 0.02 as for FE surfaces, 0 with "
                                 "--frame given; segmented surfaces 0.2)")
      ->check(checks::closed_interval(0, 0.9));
    auto *loss = add_choice(*cmd, "--cylinder-loss", s->map.cylinder_loss, cylinder_losses(),
                           "none | huber (scale 0.05 R): loss of the cylinder fit");
    cmd->add_option("--map", s->map_dataset, "HDF5 dataset of an existing 209 x 152 map (the layout of "
                                             "heatmap_means.h5, e.g. /DMSO_HeatmapMean): its metrics, steps 8-10 only")
      ->excludes(dataset)->excludes(frame)->excludes(scale)->excludes(trim)->excludes(loss);
    cmd->add_option("--output", s->output, "HDF5 file of the map and metrics (default morphometrics.h5)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--figure", s->figure, "figure of the map with its +-0.2 contours (PNG; empty: none)");
    cmd->callback([s, &status]() { status = run_morphometrics(*s); });
  }
} // namespace jointcal
