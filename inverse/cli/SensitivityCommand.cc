// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/SensitivityCommand.h"

#include "forward/ParameterFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/EvaluationPool.h"
#include "inverse/ResultTree.h"
#include "inverse/RunOutputs.h"
#include "inverse/Version.h"
#include "forward/humerus/HumerusConfiguration.h"
#include "inverse/cli/HumerusSceneOptions.h"
#include "inverse/cli/ReportCommand.h"
#include "inverse/sensitivity/AnalyticScenes.h"
#include "inverse/sensitivity/HumerusSensitivity.h"
#include "inverse/sensitivity/IndentationSensitivity.h"
#include "inverse/sensitivity/SensitivityAnalysis.h"
#include "inverse/cli/OptionChecks.h"
#include "forward/io/AtomicFile.h"

#include <cmath>
#include <memory>

namespace jointcal
{
  namespace
  {
    enum class SceneKind
    {
      indentation,
      humerus,
      ishigami,
      sobol_g
    };
    const Words<SceneKind> &scene_kinds()
    {
      static const Words<SceneKind> words{{"indentation", SceneKind::indentation},
                                          {"humerus", SceneKind::humerus},
                                          {"ishigami", SceneKind::ishigami},
                                          {"sobol-g", SceneKind::sobol_g}};
      return words;
    }

    std::unique_ptr<SensitivityScene> indentation_scene(const SensitivitySettings &s)
    {
      IndentationModelKind level = IndentationModelKind::closed_form;
      if (!s.level.empty() && !from_word(indentation_models(), s.level, level))
        throw InputError("option --level: the indentation scene has levels closed-form and fe, not '" + s.level + "'");
      return std::make_unique<IndentationSensitivity>(level, s.hold_s, s.fe);
    }

    std::unique_ptr<SensitivityScene> humerus_scene(SensitivitySettings &s)
    {
      if (!s.level.empty() &&
          (!from_word(growth_fidelities(), s.level, s.model.fidelity) || s.model.fidelity == GrowthFidelity::epochs))
        throw InputError("option --level: the humerus scene has levels extrapolated (a) and equilibrium (b), not '" +
                         s.level + "'");
      HumerusConfiguration c = read_humerus_configuration(s.config);
      if (!c.growth.mechanical())
        throw InputError("Growth/law: the humerus scene needs a mechanical stimulus (pressure, seepage "
                         "divergence, stretch or tension), not '" + word(growth_laws(), c.growth.law) + "'");
      c.solver.time_step = s.humerus.time_step_s;
      s.humerus.loading = c.loading;
      for (const double rate : {s.reference_kb, s.reference_km})
        if (!(rate > 0) || !std::isfinite(rate))
          throw InputError("options --reference-kb/--reference-km: the response cycles need positive rates");
      return std::make_unique<HumerusSensitivity>(s.humerus, c, s.model, s.reference_kb, s.reference_km, !s.quiet);
    }

    std::unique_ptr<SensitivityScene> make_scene(SensitivitySettings &s)
    {
      SceneKind kind = SceneKind::indentation;
      if (!from_word(scene_kinds(), s.scene, kind))
        throw InputError("SCENE: '" + s.scene + "' is not one of " + known_words(scene_kinds()));
      if (kind == SceneKind::indentation)
        return indentation_scene(s);
      if (kind == SceneKind::humerus)
        return humerus_scene(s);
      if (!s.level.empty() && s.level != "analytic")
        throw InputError("option --level: the " + s.scene + " test function has the level analytic only");
      if (kind == SceneKind::ishigami)
        return std::make_unique<IshigamiScene>();
      return std::make_unique<SobolGScene>();
    }

  } // namespace

  int run_sensitivity_command(SensitivitySettings s)
    {
      require_writable({{"--output", s.output}, {"--output (journal)", s.output + ".journal"},
                        {"--summary", s.summary}, {"--report", s.report}});
      s.options.progress = !s.quiet;
      s.options.validate();
      const std::unique_ptr<SensitivityScene> scene = make_scene(s);
      const std::vector<ParameterRange> ranges =
        s.parameters.empty() ? parse_parameter_ranges(scene->default_ranges(), scene->default_ranges_source(),
                                                      scene->parameters())
                             : read_parameter_ranges(s.parameters, scene->parameters());
      const std::string journal_file = s.output + ".journal";
      EvaluationPool pool(journal_file, {{"sensitivity", scene->inputs()}}, s.resume);
      nlohmann::json evaluations;
      nlohmann::json tree = run_sensitivity(*scene, ranges, s.options, pool, evaluations);
      if (!pool.root())
        return tree["complete"].get<bool>() ? 0 : 3;

      tree["command_line"] = invocation();
      tree["version"] = version_string();
      tree["date"] = run_date_utc();
      tree["inputs"]["parameters_file"] = s.parameters.empty() ? scene->default_ranges_source() : s.parameters;
      tree["inputs"]["parameters_fnv1a64"] = s.parameters.empty() ? std::string() : file_hash(s.parameters);
      if (!s.config.empty())
        tree["inputs"]["configuration"] = s.config, tree["inputs"]["configuration_fnv1a64"] = file_hash(s.config);
      print_sensitivity(tree, stdout);

      std::vector<std::string> outputs = {s.output, journal_file};
      nlohmann::json result = tree;
      result["evaluations"] = evaluations;
      write_result_tree(s.output, result);
      if (!s.summary.empty())
        write_json_summary(s.summary, tree, outputs);
      if (!s.report.empty() && write_report(s.output, s.report) == 0)
        outputs.push_back(s.report);
      print_outputs(outputs);
      return tree["complete"].get<bool>() ? 0 : 3;
    }

  void add_sensitivity_command(CLI::App &app, int &status)
  {
    auto s = std::make_shared<SensitivitySettings>();
    auto *cmd = app.add_subcommand("sensitivity", "which parameters drive each observable and which the data can "
                                                  "determine: local elasticities with the Fisher information, "
                                                  "one-at-a-time sweeps, Morris screening, Sobol' indices");
    cmd->add_option("SCENE", s->scene, "indentation | humerus | ishigami | sobol-g (analytic checks)")->required();
    add_choice(*cmd, "--method", s->options.method, sensitivity_methods(), "local | oat | morris | sobol (default)");
    cmd->add_option("--parameters", s->parameters, "parameter ranges CSV: parameter,unit,nominal,lower,upper,scale,"
                                                   "reason (default: configs/sensitivity-SCENE.csv, embedded)")
      ->check(CLI::ExistingFile);
    cmd->add_option("--samples", s->options.samples, "sobol: base samples N, N (p + 2) evaluations (default 1024); "
                                                     "oat: points per parameter (default 9)");
    cmd->add_option("--trajectories", s->options.trajectories, "morris: trajectories R, R (p + 1) evaluations (default 20)");
    cmd->add_option("--levels", s->options.levels, "morris: grid levels (even; default 4)");
    cmd->add_option("--seed", s->options.seed, "seed of the Morris trajectories and the bootstrap (default 1)");
    cmd->add_option("--bootstrap", s->options.bootstrap, "bootstrap resamples of the 95 % intervals (default 1000)");
    cmd->add_option("--step", s->options.step, "local: relative step h in ln(parameter), checked against h/2 (default 0.02)")
      ->check(checks::positive());
    cmd->add_option("--noise", s->options.noise, "local: relative noise of each observation for the Fisher "
                                                 "information (default 0.01)")
      ->check(checks::positive());
    cmd->add_option("--level", s->level, "indentation: closed-form (default) | fe; humerus: extrapolated (level a, "
                                         "default) | equilibrium (level b)");
    cmd->add_option("--hold", s->hold_s, "indentation: hold time [s] (default 60)")
      ->check(checks::positive());
    cmd->add_option("--element", s->fe.geometry.contact_element_um, "indentation fe: element size under the contact [um] (default 2)")
      ->check(checks::positive());
    add_humerus_scene_options(*cmd, s->humerus);
    cmd->add_option("--config", s->config, "humerus: parameter file (.prm) of material, growth law and Newton")
      ->check(CLI::ExistingFile);
    cmd->add_option("--reference-kb", s->reference_kb, "humerus: k_b of the biological response cycle [1/s] (default 2e-5)")
      ->check(checks::positive());
    cmd->add_option("--reference-km", s->reference_km, "humerus: k_m of the mechanical response cycle [1/(kPa s)] (default 1e-5)")
      ->check(checks::positive());
    cmd->add_option("--output", s->output, "HDF5 result (default sensitivity.h5; the journal is OUTPUT.journal)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--report", s->report, "HTML report of the result (as `jointcal report OUTPUT -o F.html`)");
    cmd->add_option("--max-time", s->options.max_seconds, "stop starting evaluations after this many seconds; the "
                                                         "journal keeps the finished ones (exit status 3)")
      ->check(checks::positive());
    cmd->add_flag("--resume", s->resume, "continue from OUTPUT.journal without repeating its finished evaluations "
                                         "(with any number of MPI ranks)");
    cmd->add_flag("--quiet", s->quiet, "no progress");
    cmd->callback([s, &status]() { status = run_sensitivity_command(*s); });
  }
} // namespace jointcal
