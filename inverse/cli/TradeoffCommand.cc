// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/TradeoffCommand.h"

#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/EvaluationPool.h"
#include "inverse/Resources.h"
#include "inverse/RunOutputs.h"
#include "inverse/cli/HumerusTradeoffCommand.h"
#include "inverse/tradeoff/IndentationTradeoff.h"
#include "inverse/cli/OptionChecks.h"


#include <deal.II/base/mpi.h>
#include <deal.II/base/hdf5.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>

namespace jointcal
{
  namespace
  {
    struct IndentationTradeoffSettings
    {
      std::string config; // empty: the bundled configs/gel.prm, found when the command runs (Resources.h)
      std::string levels, output = "tradeoff-indentation.h5", summary, figure = "tradeoff-indentation.png";
      double radius = 25, depth = 5, ramp_rate = 0.1, hold = 180, tolerance = 0.005;
      bool quiet = false;
    };

    std::vector<IndentationLevel> chosen_levels(const std::string &list)
    {
      const std::vector<IndentationLevel> all = indentation_levels();
      if (list.empty())
        return all;
      std::vector<IndentationLevel> chosen;
      std::stringstream ss(list);
      for (std::string name; std::getline(ss, name, ',');)
        {
          auto found = std::find_if(all.begin(), all.end(), [&](const auto &l) { return l.name == name; });
          if (found == all.end())
            throw InputError("option --levels: unknown level '" + name +
                             "' (known: closed-form, fe-coarse, fe-default, fe-fine, fe-reference)");
          chosen.push_back(*found);
        }
      if (chosen.size() < 2 || !chosen.back().fe)
        throw InputError("option --levels: at least two levels, the last (the reference) an FE level");
      return chosen;
    }

    void write_result(const std::string &file, const IndentationTradeoff &t, const std::string &config)
    {
      using namespace dealii;
      write_atomically(file, [&](const std::string &temporary) {
        HDF5::File h5(temporary, HDF5::File::FileAccessMode::create);
        write_run_record(h5, "tradeoff indentation");
        auto in = h5.create_group("inputs");
        in.set_attribute("configuration", config);
        write_file_hash(in, "configuration", config);
        in.set_attribute("units", std::string("um, s, kPa, nN; errors as fractions of the reference peak force"));
        in.set_attribute("indenter_radius_um", t.history.indenter_radius_um);
        in.set_attribute("hold_depth_um", t.history.hold_depth_um);
        in.set_attribute("ramp_rate_um_per_s", t.history.ramp_rate_um_per_s);
        in.set_attribute("hold_s", t.hold_s);
        h5.write_dataset("time_s", t.time_s);
        auto levels = h5.create_group("levels");
        for (std::size_t k = 0; k < t.levels.size(); ++k)
          {
            const auto &l = t.levels[k];
            auto g = levels.create_group(l.level.name);
            g.set_attribute("order", unsigned(k));
            g.set_attribute("description", l.level.description);
            g.set_attribute("seconds", l.seconds);
            g.set_attribute("dofs", l.dofs);
            g.set_attribute("force_error", l.force_error);
            g.set_attribute("shape_error", l.shape_error);
            g.set_attribute("log10_K0_bias", l.log10_K0_bias);
            g.write_dataset("force_nN", l.force_nN);
          }
      });
    }

    int run_indentation_tradeoff(const IndentationTradeoffSettings &s)
    {
      require_writable({{"--output", s.output}, {"--summary", s.summary}, {"--figure", s.figure}});
      require_positive("option --radius [um]", s.radius);
      require_positive("option --depth [um]", s.depth);
      require_positive("option --ramp-rate [um/s]", s.ramp_rate);
      require_positive("option --hold [s]", s.hold);
      require_positive("option --tolerance", s.tolerance);
      const std::vector<IndentationLevel> levels = chosen_levels(s.levels);
      const std::string config = s.config.empty() ? resource("configs/gel.prm") : s.config;
      const MaterialParameters m = MaterialParameters::from_file(config);
      if (!s.quiet)
        std::fprintf(stderr, "indentation tradeoff: %zu levels, reference %s\n", levels.size(),
                     levels.back().name.c_str());
      const IndentationTradeoff t =
        indentation_tradeoff(m, {0.0, s.ramp_rate, s.depth, s.radius}, s.hold, levels, !s.quiet);

      std::printf("indentation: R = %g um, %g um at %g um/s, held %g s; material %s (K0 = %g um^2, D = %.3g um^2/s)\n",
                  s.radius, s.depth, s.ramp_rate, s.hold, config.c_str(), m.initial_permeability,
                  m.consolidation_coefficient());
      std::printf("%-13s %9s %7s %13s %13s %15s  %s\n", "level", "time [s]", "dofs", "force error", "shape error",
                  "log10 K0 bias", "what");
      for (const auto &l : t.levels)
        {
          if (&l == &t.levels.back())
            std::printf("%-13s %9.2f %7u %13s %13s %15s  %s\n", l.level.name.c_str(), l.seconds, l.dofs, "reference",
                        "reference", "reference", l.level.description.c_str());
          else
            std::printf("%-13s %9.2f %7u %12.3f%% %12.3f%% %+15.4f  %s\n", l.level.name.c_str(), l.seconds, l.dofs,
                        100 * l.force_error, 100 * l.shape_error, l.log10_K0_bias, l.level.description.c_str());
        }
      std::printf("errors: largest over the curve, in %% of the reference peak force (shape: peak-normalised "
                  "and scaled by the least-squares peak factor, as a fit sees it); "
                  "bias: of a peak-normalised fit of the level to the reference curve (one Gauss-Newton step)\n");
      const auto &cheapest = t.cheapest_within(s.tolerance);
      std::printf("cheapest level within a shape error of %g %%: %s\n", 100 * s.tolerance, cheapest.level.name.c_str());

      if (mpi_rank() != 0) // rank 0 alone writes
        return 0;
      write_result(s.output, t, config);
      std::vector<std::string> outputs = {s.output};
      draw_report_figure("tradeoff_indentation.py", s.output, s.figure, outputs);
      if (!s.summary.empty())
        {
          nlohmann::json j;
          j["command"] = "tradeoff indentation";
          j["units"] = "errors: fraction of the reference peak force; time: s; bias: log10 K0 [log10 um^2]";
          j["reference"] = t.levels.back().level.name;
          for (const auto &l : t.levels)
            j["levels"].push_back({{"name", l.level.name}, {"description", l.level.description},
                                   {"seconds", l.seconds}, {"dofs", l.dofs}, {"force_error", l.force_error},
                                   {"shape_error", l.shape_error}, {"log10_K0_bias", l.log10_K0_bias}});
          j["tolerance"] = s.tolerance;
          j["cheapest_within_tolerance"] = cheapest.level.name;
          j["status"] = "done";
          write_json_summary(s.summary, j, outputs);
        }
      print_outputs(outputs);
      return 0;
    }
  } // namespace

  void add_tradeoff_command(CLI::App &app, int &status)
  {
    auto *tradeoff = app.add_subcommand("tradeoff", "speed/accuracy study of a scene's fidelity levels");
    tradeoff->require_subcommand(1);
    auto s = std::make_shared<IndentationTradeoffSettings>();
    auto *cmd = tradeoff->add_subcommand("indentation", "one ramp-hold curve at every indentation level: cost, force "
                                                        "error against the finest FE level, K0 bias (minutes)");
    cmd->add_option("--config", s->config, "parameter file (.prm) of the material (default configs/gel.prm)")
      ->check(CLI::ExistingFile);
    cmd->add_option("--levels", s->levels, "comma-separated subset of closed-form, fe-coarse, fe-default, fe-fine, "
                                           "fe-reference; the last is the reference (default all)");
    cmd->add_option("--radius", s->radius, "indenter radius [um] (default 25)")
      ->check(checks::positive());
    cmd->add_option("--depth", s->depth, "hold depth [um] (default 5)")
      ->check(checks::positive());
    cmd->add_option("--ramp-rate", s->ramp_rate, "ramp rate [um/s] (default 0.1)")
      ->check(checks::positive());
    cmd->add_option("--hold", s->hold, "hold duration [s] (default 180)")
      ->check(checks::positive());
    cmd->add_option("--tolerance", s->tolerance, "shape error a level may have [fraction of the peak] (default 0.005)")
      ->check(checks::positive());
    cmd->add_option("--output", s->output, "HDF5 result (default tradeoff-indentation.h5)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--figure", s->figure, "figure of the curves and errors (PNG; empty: none)");
    cmd->add_flag("--quiet", s->quiet, "no progress");
    cmd->callback([s, &status]() { status = run_indentation_tradeoff(*s); });
    add_humerus_tradeoff_command(*tradeoff, status);
  }
} // namespace jointcal
