// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/GrowthFitRun.h"

#include "forward/ParameterFile.h"
#include "forward/io/Hdf5Probe.h"
#include "forward/io/InputIdentity.h"
#include "inverse/EvaluationPool.h"
#include "inverse/humerus/ResponseCycles.h"

#include <deal.II/base/multithread_info.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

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

    // The configuration files as one text (the result keeps what it was run with).
    std::string configuration_text(const std::vector<std::string> &configs)
    {
      std::string text;
      for (const auto &config : configs)
        {
          std::ifstream in(config);
          if (configs.size() > 1)
            text += "# " + config + "\n";
          text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
      return text;
    }
  } // namespace

  GrowthFitRun run_growth_fit(GrowthFitRequest s, const GrowthTargets &targets)
  {
    s.scene.validate();
    s.model.validate();
    if (s.model.fidelity == GrowthFidelity::epochs)
      throw InputError("option --fidelity: 'epochs' (level c) takes 2E cycles per shape; it checks an optimum "
                       "(jointcal tradeoff humerus --fit RESULT.h5) and is not used inside the search");
    const auto alpha = std::find(s.free.begin(), s.free.end(), "alpha");
    s.fit.free_alpha = alpha != s.free.end();
    if (s.fit.free_alpha && std::find(alpha + 1, s.free.end(), "alpha") != s.free.end())
      throw InputError("option --free: 'alpha' is named twice");
    s.fit.progress = !s.quiet;
    s.fit.validate();

    GrowthFitRun run;
    HumerusConfiguration &c = run.configuration = read_humerus_configuration(s.configs);
    s.scene.loading = c.loading;
    s.loads.free = free_load_parameters(s.free, c.loading); // before any cycle
    s.loads.progress = !s.quiet;
    if (!s.loads.free.empty())
      {
        s.loads.validate();
        if (std::isfinite(s.fit.max_seconds))
          throw InputError("option --max-time: not with free load parameters (each loading's rate search would stop "
                           "at a clock time, not at the same point on every rank)");
      }
    if (!c.growth.mechanical())
      throw InputError("Growth/law: the fit needs a mechanical stimulus (pressure, seepage divergence, stretch or tension), not '" +
                       word(growth_laws(), c.growth.law) + "'");
    GrowthFitInputs &in = run.in;
    if (!s.permeability_from.empty())
      {
        c.material.initial_permeability = permeability_from(s.permeability_from);
        in.permeability_source = s.permeability_from;
      }
    else
      {
        std::string files;
        for (const auto &config : s.configs)
          files += (files.empty() ? "" : " + ") + config;
        in.permeability_source = files.empty() ? "embedded default" : files;
      }
    c.material.validate();
    const double reference_kb = s.reference_kb.value_or(c.growth.biological_rate);
    const double reference_km = s.reference_km.value_or(c.growth.mechanical_rate);
    if (!(reference_kb > 0) || !(reference_km > 0))
      throw InputError("Growth/biological rate, mechanical rate: the response cycles need positive rates (or give "
                       "--reference-kb and --reference-km)");
    c.solver.time_step = s.scene.time_step_s;
    c.growth.validate();

    nlohmann::json inputs = identity(s.model, s.scene, c, reference_kb, reference_km);
    inputs["fit"] = "growth";
    if (!targets.maps.empty()) // the journal holds each evaluation's map misfit; the noise only weighs it
      inputs["mean_maps"] = {{"file", hash_or_none(targets.maps.file)}, {"from_height_R", targets.map_from_height}};
    if (!s.loads.free.empty())
      inputs["free"] = s.free;
    EvaluationJournal journal(s.journal, inputs, s.resume);
    if (!s.quiet)
      std::printf("growth fit on %s: K0 = %.4g um^2 (%s); %zu journaled records%s\n",
                  s.scene.mesh.empty() ? "the idealised humerus" : s.scene.mesh.c_str(), c.material.initial_permeability,
                  in.permeability_source.c_str(), journal.resumed().size(), s.resume ? " resumed" : "");
    GrowthResponse response = response_cycles(s.scene, c.material, c.growth, c.solver, reference_kb, reference_km,
                                              &journal, !s.quiet, in.cycles, true);
    if (s.loads.free.empty())
      {
        run.model = std::make_shared<const GrowthModel>(std::move(response), s.model, s.scene, c.material, c.growth,
                                                        c.solver);
        run.fit = fit_growth(*run.model, targets, s.fit, &journal);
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
        run.loads = fit_loading(s.scene.loading, model_at, targets, s.fit, s.loads,
                                together ? std::max(no_growth, mechanical) : no_growth + mechanical, &journal);
        run.fit = run.loads->fitted_fit;
        // the load parameters are fitted too
        run.fit.degrees_of_freedom = run.loads->degrees_of_freedom, run.fit.p_value = run.loads->p_value;
      }

    in.mesh = s.scene.mesh, in.mean_maps = targets.maps.file;
    in.resolved = inputs; // every input of the cycles and shapes, as resolved from defaults, files and options
    in.supports = word(humerus_supports(), s.scene.supports), in.drainage = word(humerus_drainages(), s.scene.drainage);
    in.targets = targets, in.model = s.model, in.options = s.fit;
    in.reference_kb = reference_kb, in.reference_km = reference_km;
    in.permeability_um2 = c.material.initial_permeability;
    in.configuration = configuration_text(s.configs);
    run.load_options = s.loads;
    run.maps = map_difference(targets.maps, run.fit.best_prediction);
    return run;
  }
} // namespace jointcal
