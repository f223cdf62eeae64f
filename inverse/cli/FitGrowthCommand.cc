// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/FitGrowthCommand.h"

#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/EvaluationPool.h"
#include "inverse/RunOutputs.h"
#include "inverse/cli/HumerusSceneOptions.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/humerus/GrowthFitRun.h"
#include "inverse/humerus/LoadFitOutput.h"

#include <cmath>
#include <memory>

namespace jointcal
{
  namespace
  {
    void log10_range(const std::vector<double> &range, const char *option, double &lower, double &upper)
    {
      if (range.empty())
        return;
      if (range.size() != 2 || !(range[0] > 0) || !(range[1] > range[0]))
        throw InputError(std::string("option ") + option + ": give two positive rates, lower,upper");
      lower = std::log10(range[0]), upper = std::log10(range[1]);
    }

  } // namespace

  GrowthTargets growth_fit_targets(const FitGrowthSettings &s)
  {
    GrowthTargets targets = s.targets.empty() ? embedded_growth_targets(s.se_unit)
                                              : read_growth_targets(s.targets, s.se_unit);
    if (!s.mean_maps.empty())
      targets.maps = read_mean_maps(s.mean_maps);
    if (s.map_noise > 0 && targets.maps.empty())
      throw InputError("option --map-noise: the map term needs the measured maps (--mean-maps)");
    targets.map_noise = s.map_noise, targets.map_from_height = s.map_from;
    if (s.correlated && !targets.has_covariance)
      throw InputError("option --correlated: the covariance of the metrics needs a per-limb table (--targets), not "
                       "the group summary " + targets.source);
    targets.correlated = s.correlated;
    return targets;
  }

  std::string growth_fit_journal(const FitGrowthSettings &s)
  {
    return s.output + ".journal";
  }

  GrowthFitRequest growth_fit_request(FitGrowthSettings s, const std::string &journal)
  {
    log10_range(s.kb_range, "--kb-range", s.fit.log10_kb_min, s.fit.log10_kb_max);
    log10_range(s.km_range, "--km-range", s.fit.log10_km_min, s.fit.log10_km_max);
    if (!s.load_evaluations.empty())
      s.loads.global_evaluations = s.load_evaluations[0], s.loads.local_evaluations = s.load_evaluations[1];
    GrowthFitRequest request{s.scene, s.model, s.fit, s.loads, {}, s.permeability_from, s.free,
                             s.reference_kb, s.reference_km, journal, s.resume, s.quiet};
    if (!s.config.empty())
      request.configs = {s.config};
    return request;
  }

  int run_fit_growth(FitGrowthSettings s)
  {
    require_writable({{"--output", s.output}, {"--output (journal)", growth_fit_journal(s)},
                      {"--summary", s.summary}, {"--figure", s.figure}});
    const GrowthFitRequest request = growth_fit_request(s, growth_fit_journal(s));
    const GrowthTargets targets = growth_fit_targets(s);
    GrowthFitRun run = run_growth_fit(request, targets);
    run.in.command_line = invocation();
    if (mpi_rank() != 0) // rank 0 alone writes
      return 0;
    const LoadFitResult *loads = run.loads ? &*run.loads : nullptr;
    print_growth_fit(run.in, run.fit, run.maps, stdout);
    if (loads)
      print_load_fit(*loads, run.load_options, targets, stdout);

    std::vector<std::string> outputs = {s.output, request.journal};
    write_growth_fit_result(s.output, run.in, run.fit, run.maps, loads, &run.load_options);
    draw_report_figure("growth_fit.py", s.output, s.figure, outputs);
    if (!s.summary.empty())
      write_json_summary(s.summary, growth_fit_summary(run.in, run.fit, run.maps, loads, &run.load_options), outputs);
    print_outputs(outputs);
    return 0;
  }

  void add_growth_fit_options(CLI::App &command, FitGrowthSettings &settings)
  {
    CLI::App *cmd = &command;
    FitGrowthSettings *s = &settings;
    cmd->add_option("--targets", s->targets, "per-limb morphometrics CSV (e.g. data/morphometrics/"
                                             "humeri_morphometrics.csv) or a group summary CSV (default: the embedded "
                                             "configs/growth-targets.csv)")->check(CLI::ExistingFile);
    add_choice(*cmd, "--se-unit", s->se_unit, sample_units(), "sampling unit of the standard errors: limb (default) | animal");
    add_choice(*cmd, "--objective", s->fit.objective, growth_objectives(), "absolute (default) | treatment-effect");
    add_humerus_scene_options(*cmd, s->scene);
    cmd->add_option("--config", s->config, "parameter file (.prm): material, growth law, Newton")->check(CLI::ExistingFile);
    cmd->add_option("--permeability-from", s->permeability_from, "K0 from a fit-permeability result file (HDF5)");
    add_choice(*cmd, "--fidelity", s->model.fidelity, growth_fidelities(), "extrapolated (level a, default) | equilibrium (level b); "
                                                     "level c (epochs) checks an optimum in `tradeoff humerus`");
    cmd->add_option("--horizon", s->model.horizon_cycles, "horizon S [cycles] of the grown shape (default 3600)")
      ->check(checks::positive());
    cmd->add_option("--reference-kb", s->reference_kb, "k_b of the biological response cycle [1/s] (default: the "
                                                       "configuration's, 2e-5)")->check(checks::positive());
    cmd->add_option("--reference-km", s->reference_km, "k_m of the mechanical response cycle [1/(kPa s)] (default: "
                                                       "the configuration's, 1e-5)")->check(checks::positive());
    cmd->add_option("--kb-range", s->kb_range, "bounds of k_b [1/s] (default 1e-7,1e-3)")
      ->delimiter(',')->expected(2)->check(checks::positive());
    cmd->add_option("--km-range", s->km_range, "bounds of k_m [1/(kPa s)] (default 1e-8,1e-4)")
      ->delimiter(',')->expected(2)->check(checks::positive());
    cmd->add_option("--global-evaluations", s->fit.global_evaluations, "DIRECT-L evaluations (default 60)");
    cmd->add_option("--local-evaluations", s->fit.local_evaluations, "BOBYQA evaluations (default 60)");
    cmd->add_option("--tolerance", s->fit.tolerance_decades, "stop when steps are below this [decades] (default 1e-3)")
      ->check(checks::positive());
    cmd->add_option("--max-time", s->fit.max_seconds, "time limit of the search [s] (default: none)")
      ->check(checks::positive());
    cmd->add_option("--map-points", s->fit.map_points, "chi2 map points per axis (0: none; default 15)");
    cmd->add_option("--profile-points", s->fit.profile_points, "profile points per parameter (0: none; default 15)");
    cmd->add_option("--mean-maps", s->mean_maps, "measured mean maps (heatmap_means.h5) to compare the predicted maps "
                                                 "with")->check(CLI::ExistingFile);
    cmd->add_flag("--correlated", s->correlated, "chi2 with each group's covariance of the four metrics (needs a "
                                                 "per-limb --targets table)");
    cmd->add_option("--load-evaluations", s->load_evaluations, "loadings of the load search: DIRECT-L,local "
                                                               "(default 12,8)")->delimiter(',')->expected(2)->check(checks::nonnegative());
    cmd->add_option("--load-profile-points", s->loads.profile_points, "profile points per free load parameter "
                                                                      "(0: none; default 5)");
    cmd->add_option("--map-noise", s->map_noise, "noise [R] of a mean map's RMS misfit: adds (RMS/noise)^2 per map "
                                                 "to chi2 (needs --mean-maps; default 0: no map term)")
      ->check(checks::positive());
    cmd->add_option("--map-from", s->map_from, "the map term counts bins at heights Y >= this [R] (3: the cap; "
                                               "default 0: all)")->check(checks::closed_interval(0, 4.5));
    cmd->add_flag("--resume", s->resume, "continue an interrupted run from its journals without repeating their "
                                         "finished cycles and evaluations");
    cmd->add_flag("--quiet", s->quiet, "no progress");
  }

  void add_fit_growth_command(CLI::App &app, int &status)
  {
    auto s = std::make_shared<FitGrowthSettings>();
    auto *cmd = app.add_subcommand("fit-growth", "NLopt fit of the growth rates (k_b, k_m) to the control and GSK101 "
                                                 "group means of the epicondyle metrics");
    add_growth_fit_options(*cmd, *s);
    cmd->add_option("--free", s->free, "free parameters: k_b,k_m (the default), then alpha (k_m(GSK101)/k_m in "
                                       "[0, 1]) and any load parameters, e.g. k_b,k_m,alpha,radius_azimuth "
                                       "(docs/guide.md: Parameter files, Loading)")->delimiter(',');
    cmd->add_option("--output", s->output, "HDF5 result (default growth-fit.h5; the journal is OUTPUT.journal)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--figure", s->figure, "figure: chi2 map, profiles, metrics, maps (PNG; empty: none)");
    cmd->callback([s, &status]() { status = run_fit_growth(*s); });
  }
} // namespace jointcal
