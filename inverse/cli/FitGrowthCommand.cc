#include "inverse/cli/FitGrowthCommand.h"

#include "forward/io/RunRecord.h"
#include "forward/ParameterFile.h"
#include "inverse/EvaluationPool.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/RunOutputs.h"
#include "inverse/humerus/GrowthFitOutput.h"
#include "forward/humerus/HumerusConfiguration.h"
#include "inverse/cli/HumerusSceneOptions.h"
#include "inverse/humerus/ResponseCycles.h"
#include "inverse/indentation/PermeabilityFitOutput.h"
#include "inverse/humerus/LoadFitOutput.h"
#include "forward/io/InputIdentity.h"

#include "forward/io/Hdf5Probe.h"
#include "forward/io/AtomicFile.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

namespace jointcal
{
  namespace
  {
    // K0 [µm²] of a `jointcal fit-permeability` result file.
    double permeability_from(const std::string &file)
    {
      std::ifstream probe(file);
      if (!probe)
        throw InputError("option --permeability-from: cannot open " + file);
      const std::optional<double> K0 = read_hdf5_attribute(file, "/estimates/K0", "value");
      if (!K0)
        throw InputError(file + ": not a permeability-fit result (no /estimates/K0 value)");
      if (!(*K0 > 0) || !std::isfinite(*K0))
        throw InputError(file + ": /estimates/K0 is not a positive permeability");
      return *K0;
    }

    void log10_range(const std::vector<double> &range, const char *option, double &lower, double &upper)
    {
      if (range.empty())
        return;
      if (range.size() != 2 || !(range[0] > 0) || !(range[1] > range[0]))
        throw InputError(std::string("option ") + option + ": give two positive rates, lower,upper");
      lower = std::log10(range[0]), upper = std::log10(range[1]);
    }

  } // namespace

  int run_fit_growth(FitGrowthSettings s)
  {
    require_writable({{"--output", s.output}, {"--output (journal)", s.output + ".journal"},
                      {"--summary", s.summary}, {"--figure", s.figure}});
    s.scene.validate();
    s.model.validate();
    if (s.model.fidelity == GrowthFidelity::epochs)
      throw InputError("option --fidelity: 'epochs' (level c) takes 2E cycles per shape; it checks an optimum "
                       "(jointcal tradeoff humerus --fit RESULT.h5) and is not used inside the search");
    log10_range(s.kb_range, "--kb-range", s.fit.log10_kb_min, s.fit.log10_kb_max);
    log10_range(s.km_range, "--km-range", s.fit.log10_km_min, s.fit.log10_km_max);
    s.fit.progress = !s.quiet;
    s.fit.validate();
    GrowthTargets targets = s.targets.empty() ? embedded_growth_targets(s.se_unit)
                                              : read_growth_targets(s.targets, s.se_unit);
    if (!s.mean_maps.empty())
      targets.maps = read_mean_maps(s.mean_maps);
    if (s.map_noise > 0 && targets.maps.empty())
      throw InputError("option --map-noise: the map term needs the measured maps (--mean-maps)");
    targets.map_noise = s.map_noise, targets.map_from_height = s.map_from;

    HumerusConfiguration c = read_humerus_configuration(s.config);
    s.scene.loading = c.loading;
    s.loads.free = free_load_parameters(s.free, c.loading); // before any cycle
    if (!s.load_evaluations.empty())
      s.loads.global_evaluations = s.load_evaluations[0], s.loads.local_evaluations = s.load_evaluations[1];
    s.loads.progress = !s.quiet;
    if (!s.loads.free.empty())
      {
        s.loads.validate();
        if (std::isfinite(s.fit.max_seconds))
          throw InputError("option --max-time: not with free load parameters (each loading's rate search would stop "
                           "at a clock time, not at the same point on every rank)");
      }
    if (!c.growth.mechanical())
      throw InputError("Growth/law: the fit needs a mechanical stimulus ('pressure' or 'seepage divergence'), not '" +
                       word(growth_laws(), c.growth.law) + "'");
    GrowthFitInputs in;
    if (!s.permeability_from.empty())
      {
        c.material.initial_permeability = permeability_from(s.permeability_from);
        in.permeability_source = s.permeability_from;
      }
    else
      in.permeability_source = s.config.empty() ? "embedded default" : s.config;
    c.material.validate();
    const double reference_kb = s.reference_kb.value_or(c.growth.biological_rate);
    const double reference_km = s.reference_km.value_or(c.growth.mechanical_rate);
    if (!(reference_kb > 0) || !(reference_km > 0))
      throw InputError("Growth/biological rate, mechanical rate: the response cycles need positive rates (or give "
                       "--reference-kb and --reference-km)");
    c.solver.time_step = s.scene.time_step_s;
    c.growth.validate();

    const std::string journal_file = s.output + ".journal";
    nlohmann::json inputs = identity(s.model, s.scene, c, reference_kb, reference_km);
    inputs["fit"] = "growth";
    if (!s.mean_maps.empty()) // the journal holds each evaluation's map misfit; the noise only weighs it
      inputs["mean_maps"] = {{"file", hash_or_none(s.mean_maps)}, {"from_height_R", s.map_from}};
    if (!s.loads.free.empty())
      inputs["free"] = s.free;
    EvaluationJournal journal(journal_file, inputs, s.resume);
    if (!s.quiet)
      std::printf("growth fit on %s: K0 = %.4g um^2 (%s); %zu journaled records%s\n",
                  s.scene.mesh.empty() ? "the idealised humerus" : s.scene.mesh.c_str(), c.material.initial_permeability,
                  in.permeability_source.c_str(), journal.resumed().size(), s.resume ? " resumed" : "");
    GrowthResponse response = response_cycles(s.scene, c.material, c.growth, c.solver, reference_kb, reference_km,
                                              &journal, !s.quiet, in.cycles, true);
    std::optional<LoadFitResult> loads;
    GrowthFitResult r;
    if (s.loads.free.empty())
      {
        const GrowthModel model(std::move(response), s.model, s.scene, c.material, c.growth, c.solver);
        r = fit_growth(model, targets, s.fit, &journal);
      }
    else
      {
        // A loading's model: the configured one from the three cycles above, any other from its own
        // no-growth and mechanical cycles with their biological response.
        const ModelAtLoading model_at = [&](const HumerusLoading &loading, unsigned int &cycles_run) {
          HumerusCycleParameters scene = s.scene;
          scene.loading = loading;
          if (loading_values(loading) == loading_values(s.scene.loading))
            return GrowthModel(response, s.model, scene, c.material, c.growth, c.solver);
          std::vector<CycleSummary> cycles;
          GrowthResponse at = response_at_loading(response, scene, c.material, c.growth, c.solver, reference_km,
                                                  &journal, false, cycles, true);
          cycles_run = unsigned(std::count_if(cycles.begin(), cycles.end(), [](auto &x) { return !x.resumed; }));
          return GrowthModel(std::move(at), s.model, scene, c.material, c.growth, c.solver);
        };
        // The two cycles of a loading run at once when there are two cores (or ranks) for them.
        const double no_growth = in.cycles[0].seconds, mechanical = in.cycles[2].seconds;
        const bool together = mpi_ranks() > 1 || dealii::MultithreadInfo::n_cores() > 1;
        loads = fit_loading(s.scene.loading, model_at, targets, s.fit, s.loads,
                            together ? std::max(no_growth, mechanical) : no_growth + mechanical, &journal);
        r = loads->fitted_fit;
        r.degrees_of_freedom = loads->degrees_of_freedom, r.p_value = loads->p_value; // the load parameters are fitted too
      }

    in.command_line = invocation(), in.mesh = s.scene.mesh, in.mean_maps = s.mean_maps;
    in.resolved = inputs; // every input of the cycles and shapes, as resolved from defaults, file and options
    in.supports = word(humerus_supports(), s.scene.supports), in.drainage = word(humerus_drainages(), s.scene.drainage);
    in.targets = targets, in.model = s.model, in.options = s.fit;
    in.reference_kb = reference_kb, in.reference_km = reference_km;
    in.permeability_um2 = c.material.initial_permeability;
    if (!s.config.empty())
      {
        std::ifstream config(s.config);
        in.configuration.assign(std::istreambuf_iterator<char>(config), std::istreambuf_iterator<char>());
      }
    const MapDifference d = map_difference(targets.maps, r.best_prediction);
    if (mpi_rank() != 0) // rank 0 alone writes
      return 0;
    print_growth_fit(in, r, d, stdout);
    if (loads)
      print_load_fit(*loads, s.loads, targets, stdout);

    std::vector<std::string> outputs = {s.output, journal_file};
    write_growth_fit_result(s.output, in, r, d, loads ? &*loads : nullptr, &s.loads);
    draw_report_figure("growth_fit.py", s.output, s.figure, outputs);
    if (!s.summary.empty())
      write_json_summary(s.summary, growth_fit_summary(in, r, d, loads ? &*loads : nullptr, &s.loads), outputs);
    print_outputs(outputs);
    return 0;
  }

  void add_fit_growth_command(CLI::App &app, int &status)
  {
    auto s = std::make_shared<FitGrowthSettings>();
    auto *cmd = app.add_subcommand("fit-growth", "NLopt fit of the growth rates (k_b, k_m) to the control and GSK101 "
                                                 "group means of the epicondyle metrics");
    cmd->add_option("--targets", s->targets, "per-limb morphometrics CSV (e.g. ../shared/data/morphometrics/"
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
    cmd->add_option("--free", s->free, "free parameters: k_b,k_m (the default), then any load parameters, e.g. "
                                       "k_b,k_m,radius_azimuth (README: section Loading)")->delimiter(',');
    cmd->add_option("--load-evaluations", s->load_evaluations, "loadings of the load search: DIRECT-L,local "
                                                               "(default 12,8)")->delimiter(',')->expected(2)->check(checks::nonnegative());
    cmd->add_option("--load-profile-points", s->loads.profile_points, "profile points per free load parameter "
                                                                      "(0: none; default 5)");
    cmd->add_option("--map-noise", s->map_noise, "noise [R] of a mean map's RMS misfit: adds (RMS/noise)^2 per map "
                                                 "to chi2 (needs --mean-maps; default 0: no map term)")
      ->check(checks::positive());
    cmd->add_option("--map-from", s->map_from, "the map term counts bins at heights Y >= this [R] (3: the cap; "
                                               "default 0: all)")->check(checks::closed_interval(0, 4.5));
    cmd->add_option("--output", s->output, "HDF5 result (default growth-fit.h5; the journal is OUTPUT.journal)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--figure", s->figure, "figure: chi2 map, profiles, metrics, maps (PNG; empty: none)");
    cmd->add_flag("--resume", s->resume, "continue an interrupted fit from OUTPUT.journal without repeating its "
                                         "finished cycles and evaluations");
    cmd->add_flag("--quiet", s->quiet, "no progress");
    cmd->callback([s, &status]() { status = run_fit_growth(*s); });
  }
} // namespace jointcal
