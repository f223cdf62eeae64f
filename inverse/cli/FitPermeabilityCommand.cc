// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/FitPermeabilityCommand.h"

#include "forward/io/InputIdentity.h"
#include "forward/io/RunRecord.h"
#include "forward/ParameterFile.h"
#include "inverse/indentation/CurveColumns.h"
#include "inverse/indentation/CurveMetadataFile.h"
#include "inverse/indentation/EachCurveFit.h"
#include "inverse/EvaluationPool.h"
#include "inverse/ResultTree.h"
#include "inverse/Version.h"
#include "inverse/indentation/IndentationReader.h"
#include "inverse/RunOutputs.h"
#include "inverse/indentation/PermeabilityFitOutput.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/cli/SolidModelOption.h"
#include "forward/io/AtomicFile.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <thread>
#include <fstream>
#include <map>
#include <iostream>
#include <memory>
#include <sstream>

namespace jointcal
{
  namespace
  {
    std::vector<std::string> split_list(const std::string &list)
    {
      std::vector<std::string> items;
      std::stringstream ss(list);
      for (std::string item; std::getline(ss, item, ',');)
        if (!item.empty())
          items.push_back(item);
      return items;
    }

    // The material of the configuration file (embedded defaults without one), and the file's text.
    MaterialParameters material_from(const std::string &config, std::string &text)
    {
      if (config.empty())
        return MaterialParameters{};
      std::ifstream in(config);
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      return MaterialParameters::from_file(config);
    }

    // One set of options per solid model, each checked before any curve is read.
    std::vector<PermeabilityFitOptions> model_options(const FitPermeabilitySettings &s)
    {
      PermeabilityFitOptions o = s.options;
      o.free = split_list(s.free);
      const bool fe = o.model == IndentationModelKind::fe;
      if (fe && !s.scan_given)
        o.scan_points = 6;
      if (fe && !s.profile_given)
        o.profile_points = 11;
      o.progress = !s.quiet && !s.each;
      if (fe && !s.each)
        o.journal = s.output + ".journal";
      o.resume = s.resume;
      if (s.resume && !fe && !s.each)
        std::fprintf(stderr, "note: --resume applies to FE fits and --each only; a closed-form fit is not journaled\n");
      o.validate();
      o.fe.validate();
      std::vector<PermeabilityFitOptions> options;
      for (const SolidModel m : solid_models_of(s.models))
        {
          PermeabilityFitOptions om = o;
          om.solid = m;
          if (!drains(m) && !s.free_given) // a solid without fluid has no K0 to fit
            om.free.erase(std::remove(om.free.begin(), om.free.end(), "K0"), om.free.end());
          om.validate();
          options.push_back(om);
        }
      return options;
    }

    CurveSources curve_sources(const FitPermeabilitySettings &s)
    {
      CurveSources c;
      c.files = s.each ? curve_files_in(s.files) : s.files;
      c.defaults.indenter_radius_um = s.radius;
      c.defaults.sample_thickness_um = s.thickness.value_or(0); // 0: not stated
      c.metadata = s.metadata;
      c.columns = parse_column_choice(s.columns);
      c.corrections = s.corrections;
      c.min_hold = s.min_hold;
      return c;
    }

    // What changes a fit besides the curve: the journal identity of --each and the result's record.
    nlohmann::json resolved_inputs(const FitPermeabilitySettings &s, const std::vector<PermeabilityFitOptions> &options,
                                   const MaterialParameters &start)
    {
      const PermeabilityFitOptions &o = options.front();
      nlohmann::json r = {{"material", identity(start)}, {"model", word(indentation_models(), o.model)},
                          {"solid", s.models}};
      if (o.model == IndentationModelKind::fe)
        r["fe"] = identity(o.fe);
      if (std::any_of(options.begin(), options.end(), [](const auto &m) { return relaxes(m.solid); }))
        r["prony_terms"] = o.prony_terms;
      if (s.each)
        r["each"] = {{"free", o.free}, {"absolute", o.absolute_force}, {"loss", word(robust_losses(), o.loss)},
                     {"loss_scale", o.loss_scale}, {"fit_contact", o.fit_contact}, {"radius_um", s.radius},
                     {"thickness_um", s.thickness.value_or(0)}, {"metadata", s.metadata.empty() ? "" : file_hash(s.metadata)},
                     {"columns", s.columns}, {"compression", int(s.corrections.compression)},
                     {"contact_point", int(s.corrections.contact_point)}, {"baseline", int(s.corrections.baseline)},
                     {"min_hold", s.min_hold}, {"scan_points", o.scan_points}, {"profile_points", o.profile_points},
                     {"max_iterations", o.max_iterations}, {"fd_step_log10", o.fd_step_log10},
                     {"quadrature_points", o.quadrature_points}};
      return r;
    }

    // --each: every curve on its own, the table and the group statistics.
    int run_each(const FitPermeabilitySettings &s, std::vector<PermeabilityFitOptions> options,
                 const MaterialParameters &start, const nlohmann::json &resolved)
    {
      EachCurveSettings e;
      e.sources = curve_sources(s);
      e.start = start;
      const unsigned int cores = std::max(1u, std::thread::hardware_concurrency());
      e.threads = s.threads > 0 ? s.threads
                  : options.front().model == IndentationModelKind::fe || mpi_ranks() > 1 ? 1u
                                                                                            : cores;
      for (PermeabilityFitOptions &o : options)
        o.threads = e.threads > 1 ? 1 : o.threads;
      e.models = options;
      e.journal = s.output + ".journal";
      e.identity = resolved;
      e.resume = s.resume;
      e.progress = !s.quiet;
      nlohmann::json tree = fit_each_curve(e);
      if (mpi_rank() != 0)
        return 0;
      tree["command_line"] = invocation(), tree["version"] = version_string(), tree["date"] = run_date_utc();
      tree["inputs"] = {{"resolved_parameters", resolved.dump()}, {"files", e.sources.files},
                        {"threads", e.threads}, {"ranks", mpi_ranks()}};
      write_result_tree(s.output, tree);
      std::vector<std::string> outputs = {s.output};
      const std::string table = s.table.empty() ? std::filesystem::path(s.output).replace_extension(".csv").string() : s.table;
      write_each_curve_table(table, tree);
      outputs.push_back(table);
      print_each_curve_fits(tree, stdout);
      draw_report_figure("permeability_each.py", s.output, s.figure, outputs);
      if (!s.summary.empty())
        {
          nlohmann::json summary = tree; // without the curves drawn in the figure
          for (auto &[name, row] : summary["rows"].items())
            row.erase("figure");
          write_json_summary(s.summary, summary, outputs);
        }
      print_outputs(outputs);
      const nlohmann::json &n = tree["counts"];
      return n["failed"].get<unsigned>() + n["not_converged"].get<unsigned>() == 0 ? 0 : 1;
    }
  } // namespace

  int run_fit_permeability(const FitPermeabilitySettings &s)
  {
    require_writable({{"--output", s.output}, {"--summary", s.summary}, {"--figure", s.figure}, {"--table", s.table}});
    const std::vector<PermeabilityFitOptions> options = model_options(s);
    if (!s.each)
      for (const std::string &f : s.files)
        if (std::filesystem::is_directory(f))
          throw InputError(f + ": a directory; give --each to fit every curve in it on its own");
    FitInputs inputs{s.files, "", invocation(), s.config, {}};
    const MaterialParameters start = material_from(s.config, inputs.configuration);
    inputs.resolved = resolved_inputs(s, options, start);
    if (s.each)
      return run_each(s, options, start, inputs.resolved);

    const CurveSources sources = curve_sources(s);
    std::vector<IndentationCurve> curves;
    for (const auto &f : sources.files)
      {
        auto c = read_indentation_curves(f, sources.defaults, sources.columns);
        curves.insert(curves.end(), c.begin(), c.end());
      }
    if (!s.metadata.empty())
      read_curve_metadata(s.metadata, curves);
    for (auto &c : curves)
      {
        prepare_curve(c, s.corrections, s.min_hold);
        print_curve_preparation(c, stdout);
      }
    if (!s.quiet)
      {
        std::string names;
        for (const PermeabilityFitOptions &om : options)
          names += (names.empty() ? "" : ", ") + solid_model_name(om);
        std::fprintf(stderr, "fitting %zu curve(s) with the %s %s model%s\n", curves.size(),
                     word(indentation_models(), options.front().model).c_str(), names.c_str(),
                     options.size() > 1 ? "s" : "");
      }
    ComparedFits fits = fit_and_compare(curves, start, options, [&](std::size_t i, const PermeabilityFitResult &r) {
      if (options.size() > 1)
        std::printf("model %s:\n", solid_model_name(options[i]).c_str());
      print_permeability_fit(r, options[i], stdout);
    });
    const PermeabilityFitResult &r = fits.preferred();
    const PermeabilityFitOptions &o = options[fits.chosen];
    if (options.size() > 1)
      print_model_comparison(fits.evidence, stdout);
    if (r.resumed_solves > 0)
      std::printf("resumed %u of the %zu FE solves from %s\n", r.resumed_solves, r.fe_solves.size(), o.journal.c_str());

    std::vector<std::string> outputs = {s.output};
    write_permeability_fit_result(s.output, inputs, o, r);
    draw_report_figure("permeability_fit.py", s.output, s.figure, outputs);
    if (!s.summary.empty())
      write_json_summary(s.summary, permeability_fit_summary(r), outputs);
    print_outputs(outputs);
    return r.converged ? 0 : 1;
  }

  void add_fit_permeability_command(CLI::App &app, int &status)
  {
    auto s = std::make_shared<FitPermeabilitySettings>();
    auto *cmd = app.add_subcommand("fit-permeability", "Ceres fit of the permeability K0 (and on request mu, lambda) "
                                                       "to indentation force-relaxation curves");
    cmd->add_option("CURVES", s->files, "curve files, fitted jointly (with --each: on their own, and directories "
                                        "stand for their files): CSV (time_s, depth_um, force_uN[, curve]), any "
                                        "delimited text naming its columns' units, or a TriboScan text export "
                                        "(data/README.md)")
      ->required()->check(CLI::ExistingPath);
    cmd->add_flag("--each", s->each, "fit every curve on its own (over threads and MPI ranks): a table of the "
                                     "estimates, their group statistics and a report page; --resume skips finished "
                                     "curves");
    cmd->add_option("--threads", s->threads, "--each: curves fitted at once on each rank (default: the cores, 1 under "
                                             "mpirun or with --fidelity fe)");
    cmd->add_option("--table", s->table, "--each: the CSV table (default: OUTPUT with .csv)");
    cmd->add_option("--config", s->config, "parameter file (.prm): start values and the fluid viscosity")->check(CLI::ExistingFile);
    cmd->add_option("--model", s->models, "the solid, or several to compare, comma-separated: poroelastic (default) | "
                                          "viscoelastic | poroviscoelastic (closed form: separable)");
    add_choice(*cmd, "--fidelity", s->options.model, indentation_models(),
               "closed-form (master curve, default) | fe (axisymmetric finite-strain FE, poroelastic)");
    cmd->add_option("--prony", s->options.prony_terms, "Prony terms of a viscous solid (1 to 3, default 1)");
    cmd->add_flag("--fit-contact", s->options.fit_contact,
                  "closed form: fit each curve's contact point with the parameters, from the detected or given one "
                  "(its uncertainty then enters every interval)");
    cmd->add_option("--free", s->free, "parameters to fit, comma-separated: K0, mu, lambda (default K0)");
    cmd->add_flag("--absolute", s->options.absolute_force, "fit absolute forces instead of peak-normalised curves");
    add_choice(*cmd, "--loss", s->options.loss, robust_losses(), "none | huber | cauchy (robust loss)");
    cmd->add_option("--loss-scale", s->options.loss_scale, "robust-loss scale [fraction of the peak force]")
      ->check(checks::positive());
    cmd->add_option("--metadata", s->metadata, "JSON sidecar with per-curve radius, thickness, contact point, baseline")
      ->check(CLI::ExistingFile);
    cmd->add_option("--radius", s->radius, "indenter radius [um] (default 25)")->check(checks::positive());
    cmd->add_option("--thickness", s->thickness, "sample thickness [um] (default: not stated, half-space)")
      ->check(checks::positive());
    const std::map<std::string, ContactPointMethod> contact = {{"detect", ContactPointMethod::detect},
                                                               {"depth", ContactPointMethod::depth}};
    cmd->add_option("--contact-point", s->corrections.contact_point,
                    "detect (default: from the force's departure from the approach baseline and the Hertzian onset) | "
                    "depth (the recorded depth's zero); a contact_point_um in --metadata overrides both")
      ->transform(CLI::CheckedTransformer(contact));
    const std::map<std::string, BaselineMethod> baseline = {{"approach", BaselineMethod::approach},
                                                            {"none", BaselineMethod::none}};
    cmd->add_option("--baseline", s->corrections.baseline,
                    "approach (default: subtract the approach's force baseline at contact) | none; a "
                    "baseline_force_uN in --metadata overrides both")
      ->transform(CLI::CheckedTransformer(baseline));
    cmd->add_option("--columns", s->columns,
                    "the columns to read by name, e.g. time='Elapsed Time',force='Load 2' (default: the columns the "
                    "header names; where several name one quantity, the plain name before a synonym, then the "
                    "only one the data single out)");
    const std::map<std::string, CompressionSign> compression = {{"detect", CompressionSign::detect},
                                                                {"positive", CompressionSign::positive},
                                                                {"negative", CompressionSign::negative}};
    cmd->add_option("--compression", s->corrections.compression,
                    "detect (default: from the depth and force at the largest force) | positive | negative (depth and "
                    "force of compression recorded negative, as many testing machines do)")
      ->transform(CLI::CheckedTransformer(compression));
    cmd->add_option("--min-hold", s->min_hold, "fewest hold samples a curve must have (default 10)");
    cmd->add_option("--profile-points", s->options.profile_points,
                    "points of the profile over log10 K0 (0: none; default 101, fe 11)");
    cmd->add_option("--scan-points", s->options.scan_points, "start scan over log10 K0 (0: none; default 21, fe 6)");
    cmd->add_option("--element", s->options.fe.geometry.contact_element_um, "fe: element size over the contact [um] (default 2)")
      ->check(checks::positive());
    cmd->add_option("--penalty", s->options.fe.contact_penalty, "fe: contact penalty, x (lambda + 2 mu)/element (default 30)")
      ->check(checks::positive());
    cmd->add_option("--sample-radius", s->options.fe.geometry.sample_radius_um, "fe: sample radius [um] (default 800)")
      ->check(checks::positive());
    cmd->add_option("--max-iterations", s->options.max_iterations, "Ceres iterations at most (default 100)")
      ->check(checks::positive());
    cmd->add_option("--fd-step", s->options.fd_step_log10, "fe: forward-difference step in log10 units (default 0.02)")
      ->check(checks::positive());
    cmd->add_option("--output", s->output, "HDF5 result file (default permeability-fit.h5)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--figure", s->figure, "figure of the fit and the profile (PNG; empty: none)");
    cmd->add_flag("--resume", s->resume, "fe or --each: continue an interrupted fit from OUTPUT.journal without "
                                         "repeating its finished FE solves or curves");
    cmd->add_flag("--quiet", s->quiet, "no per-iteration progress");
    cmd->callback([s, &status, cmd]() {
      s->scan_given = cmd->count("--scan-points") > 0;
      s->profile_given = cmd->count("--profile-points") > 0;
      s->free_given = cmd->count("--free") > 0;
      status = run_fit_permeability(*s);
    });
  }
} // namespace jointcal
