// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/ForwardHumerusCommand.h"
#include "forward/humerus/HumerusConfiguration.h"
#include "inverse/cli/HumerusSceneOptions.h"
#include "inverse/cli/OptionChecks.h"

#include "forward/ParameterFile.h"
#include "forward/humerus/HumerusCycle.h"
#include "forward/io/FieldOutput.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"

#include <deal.II/base/hdf5.h>
#include <deal.II/base/parameter_handler.h>

#include <cstdio>
#include <memory>
#include <optional>

namespace jointcal
{
  namespace
  {
    struct ForwardHumerusSettings
    {
      std::string config, output = "humerus-cycle.h5", vtu, surface_vtk;
      HumerusCycleParameters scene;
      std::optional<double> kb, km; // unset: the configuration's
      bool verbose = false;
    };

    std::vector<double> flatten(const std::vector<dealii::Point<3>> &points)
    {
      std::vector<double> v;
      for (const auto &p : points)
        v.insert(v.end(), {p[0], p[1], p[2]});
      return v;
    }

    void write_result(const std::string &file, const ForwardHumerusSettings &s, const GrowthParameters &g,
                      const HumerusCycleResult &r)
    {
      using namespace dealii;
      write_atomically(file, [&](const std::string &temporary) {
        HDF5::File h5(temporary, HDF5::File::FileAccessMode::create);
        write_run_record(h5, "forward humerus");
        auto in = h5.create_group("inputs");
        in.set_attribute("mesh", s.scene.mesh.empty() ? std::string("(idealised humerus)") : s.scene.mesh);
        write_file_hash(in, "mesh", s.scene.mesh);
        in.set_attribute("configuration", s.config.empty() ? std::string("(embedded defaults)") : s.config);
        write_file_hash(in, "configuration", s.config);
        in.set_attribute("grid_scale", s.scene.grid_scale);
        in.set_attribute("drainage", word(humerus_drainages(), s.scene.drainage));
        in.set_attribute("supports", word(humerus_supports(), s.scene.supports));
        in.set_attribute("growth_law", word(growth_laws(), g.law));
        in.set_attribute("biological_rate_per_s", g.biological_rate);
        in.set_attribute("mechanical_rate_per_kPa_s", g.mechanical_rate);
        in.set_attribute("units", std::string("um, s, kPa"));
        auto surface = h5.create_group("surface");
        surface.set_attribute("layout", std::string("per boundary face its 3 x 3 Q2 node lattice, index i + 3 j"));
        surface.write_dataset("reference_um", flatten(r.surface.points));
        std::vector<double> u, part;
        for (std::size_t i = 0; i < r.surface.points.size(); ++i)
          {
            u.insert(u.end(), {r.surface.displacement[i][0], r.surface.displacement[i][1], r.surface.displacement[i][2]});
            part.push_back(r.surface.part[i]);
          }
        surface.write_dataset("displacement_um", u);
        surface.write_dataset("boundary_part", part);
        auto growth = h5.create_group("growth");
        growth.write_dataset("theta", r.theta);
        growth.write_dataset("stimulus_integral_kPa_s", r.stimulus_integral);
        growth.write_dataset("quadrature_points_um", flatten(r.quadrature_points));
        auto tracked = h5.create_group("tracked");
        tracked.set_attribute("points", std::string("cap centre, distal tip, start of the radius patch, start of the ulna patch"));
        tracked.write_dataset("reference_um", flatten(r.tracked_points));
        tracked.write_dataset("time_s", r.times);
        for (std::size_t k = 0; k < r.tracked_pressure.size(); ++k)
          {
            tracked.write_dataset("pressure_kPa_" + std::to_string(k), r.tracked_pressure[k]);
            tracked.write_dataset("displacement_norm_um_" + std::to_string(k), r.tracked_displacement[k]);
          }
        auto stats = h5.create_group("statistics");
        stats.set_attribute("seconds", r.seconds);
        stats.set_attribute("dofs", r.dofs);
        stats.set_attribute("newton_iterations", r.statistics.newton_iterations);
        stats.set_attribute("factorisations", r.statistics.factorisations);
        stats.set_attribute("krylov_iterations", r.statistics.krylov_iterations);
        stats.set_attribute("assembly_seconds", r.statistics.assembly_seconds);
        stats.set_attribute("factorisation_seconds", r.statistics.factorisation_seconds);
        stats.set_attribute("solve_seconds", r.statistics.solve_seconds);
      });
    }

    int run_forward_humerus(ForwardHumerusSettings s)
    {
      require_writable({{"--output", s.output}, {"--vtu", s.vtu}, {"--surface-vtk", s.surface_vtk}});
      HumerusConfiguration c = read_humerus_configuration(s.config);
      s.scene.loading = c.loading;
      const MaterialParameters &m = c.material;
      GrowthParameters &g = c.growth;
      SolverParameters &sp = c.solver;
      g.biological_rate = s.kb.value_or(g.biological_rate);
      g.mechanical_rate = s.km.value_or(g.mechanical_rate);
      g.validate();
      sp.time_step = s.scene.time_step_s;
      sp.verbose = s.verbose;
      std::fprintf(stderr, "humerus cycle on %s: k_b = %g 1/s, k_m = %g 1/(kPa s), drainage: %s, supports: %s\n",
                   s.scene.mesh.empty() ? "the idealised humerus" : s.scene.mesh.c_str(), g.biological_rate,
                   g.mechanical_rate, word(humerus_drainages(), s.scene.drainage).c_str(),
                   word(humerus_supports(), s.scene.supports).c_str());
      const HumerusCycleResult r = run_humerus_cycle(s.scene, m, g, sp, [&](const BiphasicSolver<3> &solver) {
        if (!s.vtu.empty())
          write_vtu(solver, s.vtu);
      });
      const SolverStatistics &t = r.statistics;
      std::printf("%u cells, %u dofs: %u steps, %u Newton iterations, %u factorisations, %.1f s (assembly %.1f s, "
                  "factorisation %.1f s, solves %.1f s)\n",
                  r.cells, r.dofs, t.steps, t.newton_iterations, t.factorisations, r.seconds, t.assembly_seconds,
                  t.factorisation_seconds, t.solve_seconds);
      std::printf("largest displacement: %.4g um during loading, %.4g um at the end of the cycle; cap centre "
                  "|u| = %.4g um after the first step\n",
                  r.max_load_displacement_um, r.max_displacement_um, r.tracked_displacement[0].front());
      double theta_max = 0;
      for (const double theta : r.theta)
        theta_max = std::max(theta_max, theta - 1);
      const StimulusPeak peak = stimulus_peak(r, r.cells > 0 ? unsigned(r.theta.size() / r.cells) : 1);
      std::printf("growth: max (theta - 1) = %.4g; integral of <p> dt: largest %.4g kPa s at (%.1f, %.1f, %.1f) um, "
                  "largest cell mean %.4g kPa s at (%.1f, %.1f, %.1f) um\n",
                  theta_max, peak.point_value, peak.point[0], peak.point[1], peak.point[2], peak.cell_mean,
                  peak.cell_centre[0], peak.cell_centre[1], peak.cell_centre[2]);
      write_result(s.output, s, g, r);
      std::printf("wrote %s", s.output.c_str());
      if (!s.vtu.empty())
        std::printf(", %s", s.vtu.c_str());
      if (!s.surface_vtk.empty())
        {
          write_surface_vtk(r.surface, s.surface_vtk);
          std::printf(", %s", s.surface_vtk.c_str());
        }
      std::printf("\n");
      return 0;
    }
  } // namespace

  void add_forward_humerus_command(CLI::App &forward, int &status)
  {
    auto s = std::make_shared<ForwardHumerusSettings>();
    auto *cmd = forward.add_subcommand("humerus", "one flexion-extension growth cycle of the humerus (docs/model.md, "
                                                  "Scene: humerus flexion-extension cycle)");
    add_humerus_scene_options(*cmd, s->scene);
    cmd->add_option("--config", s->config, "parameter file (.prm): material, growth, time stepping, Newton")
      ->check(CLI::ExistingFile);
    cmd->add_option("--kb", s->kb, "biological growth rate k_b [1/s] (default: the configuration's, 2e-5)")
      ->check(checks::nonnegative());
    cmd->add_option("--km", s->km, "mechanical growth rate k_m [1/(kPa s)] (default: the configuration's, 1e-5)")
      ->check(checks::nonnegative());
    cmd->add_option("--output", s->output, "HDF5 result (default humerus-cycle.h5)");
    cmd->add_option("--vtu", s->vtu, "ParaView file of the end of the cycle");
    cmd->add_option("--surface-vtk", s->surface_vtk, "legacy-VTK boundary surface with the displacement "
                                                     "(the layout of the published results)");
    cmd->add_flag("--verbose", s->verbose, "print every Newton iteration");
    cmd->callback([s, &status]() { status = run_forward_humerus(*s); });
  }
} // namespace jointcal
