// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The `tradeoff humerus` command: the study of inverse/tradeoff/HumerusTradeoff at a fit's estimate
// or given rates, with its result file, summary and figure.
#include "inverse/cli/HumerusTradeoffCommand.h"

#include "forward/ParameterFile.h"
#include "forward/io/Hdf5Probe.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/EvaluationPool.h"
#include "inverse/RunOutputs.h"
#include "inverse/cli/HumerusSceneOptions.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/tradeoff/HumerusTradeoff.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/hdf5.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

namespace jointcal
{
  namespace
  {
    struct HumerusTradeoffSettings
    {
      HumerusCycleParameters scene;
      GrowthModelSettings model;
      std::string config, fit, levels = "extrapolated,equilibrium,epochs";
      SampleUnit se_unit = SampleUnit::limb;
      std::string output = "tradeoff-humerus.h5", summary, figure = "tradeoff-humerus.png";
      std::optional<double> kb, km; // unset: the fit's or the configuration's
      bool quiet = false;
    };

    // (k_b, k_m) of a `jointcal fit-growth` result file.
    std::pair<double, double> rates_from(const std::string &file)
    {
      const auto kb = read_hdf5_attribute(file, "/estimates", "kb_per_s"),
                 km = read_hdf5_attribute(file, "/estimates", "km_per_kPa_s");
      if (!kb || !km)
        throw InputError(file + ": not a fit-growth result (no /estimates kb_per_s and km_per_kPa_s)");
      if (!(*kb >= 0) || !(*km >= 0) || !std::isfinite(*kb) || !std::isfinite(*km))
        throw InputError(file + ": /estimates kb_per_s and km_per_kPa_s are not non-negative rates");
      return {*kb, *km};
    }

    int run_humerus_tradeoff(HumerusTradeoffSettings s)
    {
      require_writable({{"--output", s.output}, {"--summary", s.summary}, {"--figure", s.figure}});
      s.scene.validate();
      s.model.validate();
      HumerusConfiguration c = read_humerus_configuration(s.config);
      c.solver.time_step = s.scene.time_step_s;
      s.scene.loading = c.loading;
      double kb = c.growth.biological_rate, km = c.growth.mechanical_rate;
      if (!s.fit.empty())
        std::tie(kb, km) = rates_from(s.fit);
      kb = s.kb.value_or(kb), km = s.km.value_or(km);
      std::vector<GrowthFidelity> levels; // read before the response cycles run
      std::stringstream list(s.levels);
      for (std::string l; std::getline(list, l, ',');)
        if (!from_word(growth_fidelities(), l, levels.emplace_back()))
          throw InputError("option --levels: unknown level '" + l + "' (known: " + known_words(growth_fidelities()) + ")");
      if (levels.empty())
        throw InputError("option --levels: give at least one level");
      const GrowthTargets targets = embedded_growth_targets(s.se_unit);
      const HumerusTradeoff t = humerus_tradeoff(s.scene, c, s.model, levels, targets, kb, km, !s.quiet);

      std::printf("\nhumerus growth levels at k_b = %.4g 1/s, k_m = %.4g 1/(kPa s), S = %g cycles (response cycles "
                  "of levels a and b: %.1f s)\n", kb, km, s.model.horizon_cycles, t.response_seconds);
      std::printf("%-13s %9s", "level", "time [s]");
      for (const char *g : {"control", "gsk101"})
        for (const auto &m : fitted_metrics)
          std::printf(" %10.10s", (std::string(g) + " " + m.substr(0, m.find('_')) + m.substr(m.rfind('_'))).c_str());
      std::printf(" %12s\n", "max |d|/SE");
      for (const auto &l : t.levels)
        {
          std::printf("%-13s %9.1f", l.level.c_str(), l.seconds);
          for (const MetricValues *v : {&l.control, &l.gsk101})
            for (const double x : *v)
              std::printf(" %10.4f", x);
          std::printf(" %12.3f\n", l.largest_difference_se);
        }
      std::printf("differences against %s (the last level), in units of the measured SE per %s\n",
                  t.levels.back().level.c_str(), word(sample_units(), s.se_unit).c_str());

      if (mpi_rank() != 0) // rank 0 alone writes
        return 0;
      std::vector<std::string> outputs = {s.output};
      {
        using namespace dealii;
        write_atomically(s.output, [&](const std::string &temporary) {
          HDF5::File h5(temporary, HDF5::File::FileAccessMode::create);
          write_run_record(h5, "tradeoff humerus");
          auto in = h5.create_group("inputs");
          in.set_attribute("mesh", s.scene.mesh.empty() ? std::string("(idealised humerus)") : s.scene.mesh);
          write_file_hash(in, "mesh", s.scene.mesh);
          in.set_attribute("fit", s.fit);
          write_file_hash(in, "fit", s.fit);
          in.set_attribute("configuration", s.config.empty() ? std::string("(embedded defaults)") : s.config);
          write_file_hash(in, "configuration", s.config);
          in.set_attribute("supports", word(humerus_supports(), s.scene.supports));
          in.set_attribute("drainage", word(humerus_drainages(), s.scene.drainage));
          in.set_attribute("kb_per_s", kb), in.set_attribute("km_per_kPa_s", km);
          in.set_attribute("horizon_cycles", s.model.horizon_cycles), in.set_attribute("epochs", s.model.epochs);
          in.set_attribute("response_seconds", t.response_seconds);
          in.set_attribute("units", std::string("areas R^2, volumes R^3, times s"));
          auto g = h5.create_group("levels");
          std::string metrics;
          for (const auto &m : fitted_metrics)
            metrics += (metrics.empty() ? "" : ",") + m;
          g.set_attribute("metrics", metrics);
          for (std::size_t k = 0; k < t.levels.size(); ++k)
            {
              const auto &l = t.levels[k];
              auto x = g.create_group(l.level);
              x.set_attribute("order", unsigned(k));
              x.set_attribute("seconds", l.seconds);
              x.set_attribute("largest_difference_se", l.largest_difference_se);
              x.write_dataset("control_metrics", std::vector<double>(l.control.begin(), l.control.end()));
              x.write_dataset("gsk101_metrics", std::vector<double>(l.gsk101.begin(), l.gsk101.end()));
            }
        });
      }
      draw_report_figure("tradeoff_humerus.py", s.output, s.figure, outputs);
      if (!s.summary.empty())
        {
          nlohmann::json j = {{"command", "tradeoff humerus"}, {"kb_per_s", kb}, {"km_per_kPa_s", km},
                              {"horizon_cycles", s.model.horizon_cycles}, {"response_seconds", t.response_seconds},
                              {"reference", t.levels.back().level}, {"status", "done"}};
          for (const auto &l : t.levels)
            j["levels"].push_back({{"name", l.level}, {"seconds", l.seconds}, {"control", l.control},
                                   {"gsk101", l.gsk101}, {"largest_difference_se", l.largest_difference_se}});
          j["metrics"] = fitted_metrics;
          write_json_summary(s.summary, j, outputs);
        }
      print_outputs(outputs);
      return 0;
    }
  } // namespace

  void add_humerus_tradeoff_command(CLI::App &tradeoff, int &status)
  {
    auto s = std::make_shared<HumerusTradeoffSettings>();
    auto *cmd = tradeoff.add_subcommand("humerus", "the shape metrics of one (k_b, k_m) at every humerus growth level: "
                                                   "cost and differences from the most faithful (minutes to hours)");
    cmd->add_option("--fit", s->fit, "take (k_b, k_m) from a fit-growth result file")->check(CLI::ExistingFile);
    cmd->add_option("--kb", s->kb, "k_b [1/s] (default: the fit's or the configuration's, 2e-5)")
      ->check(checks::nonnegative());
    cmd->add_option("--km", s->km, "k_m [1/(kPa s)] (default: the fit's or the configuration's, 1e-5)")
      ->check(checks::nonnegative());
    add_humerus_scene_options(*cmd, s->scene);
    cmd->add_option("--config", s->config, "parameter file (.prm): material, growth law, Newton")->check(CLI::ExistingFile);
    cmd->add_option("--horizon", s->model.horizon_cycles, "horizon S [cycles] (default 3600)")->check(checks::positive());
    cmd->add_option("--epochs", s->model.epochs, "epochs E of level c (default 4)");
    cmd->add_option("--levels", s->levels, "comma-separated, the most faithful last (default extrapolated,equilibrium,epochs)");
    add_choice(*cmd, "--se-unit", s->se_unit, sample_units(), "SE of the embedded targets used as the unit of differences: limb | animal");
    cmd->add_option("--output", s->output, "HDF5 result (default tradeoff-humerus.h5)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--figure", s->figure, "figure of the metrics and cost of every level (PNG; empty: none)");
    cmd->add_flag("--quiet", s->quiet, "no progress");
    cmd->callback([s, &status]() { status = run_humerus_tradeoff(*s); });
  }
} // namespace jointcal
