// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/FitPermeabilityCommand.h"

#include "forward/io/InputIdentity.h"
#include "forward/io/RunRecord.h"
#include "forward/ParameterFile.h"
#include "inverse/indentation/CurveMetadataFile.h"
#include "inverse/indentation/IndentationReader.h"
#include "inverse/RunOutputs.h"
#include "inverse/indentation/PermeabilityFitOutput.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/cli/SolidModelOption.h"
#include "forward/io/AtomicFile.h"

#include <algorithm>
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

    std::string model_name(SolidModel m, unsigned int terms)
    {
      return word(solid_models(), m) +
             (relaxes(m) ? " (" + std::to_string(terms) + " Prony term" + (terms == 1 ? ")" : "s)") : std::string());
    }
  } // namespace

  int run_fit_permeability(const FitPermeabilitySettings &s)
  {
    require_writable({{"--output", s.output}, {"--summary", s.summary}, {"--figure", s.figure}});
    PermeabilityFitOptions o = s.options;
    o.free = split_list(s.free);
    if (o.model == IndentationModelKind::fe && !s.scan_given)
      o.scan_points = 6;
    if (o.model == IndentationModelKind::fe && !s.profile_given)
      o.profile_points = 11;
    o.progress = !s.quiet;
    if (o.model == IndentationModelKind::fe)
      o.journal = s.output + ".journal";
    o.resume = s.resume;
    if (s.resume && o.model != IndentationModelKind::fe)
      std::fprintf(stderr, "note: --resume applies to FE fits only; a closed-form fit is not journaled\n");
    o.validate();
    o.fe.validate();
    // One set of options per solid model, each checked before any curve is read.
    const std::vector<SolidModel> models = solid_models_of(s.models);
    std::vector<PermeabilityFitOptions> options;
    for (const SolidModel m : models)
      {
        PermeabilityFitOptions om = o;
        om.solid = m;
        if (!drains(m) && !s.free_given) // a solid without fluid has no K0 to fit
          om.free.erase(std::remove(om.free.begin(), om.free.end(), "K0"), om.free.end());
        om.validate();
        options.push_back(om);
      }

    std::vector<IndentationCurve> curves;
    CurveMetadata defaults;
    defaults.indenter_radius_um = s.radius;
    defaults.sample_thickness_um = s.thickness.value_or(0); // 0: not stated
    for (const auto &f : s.files)
      {
        auto c = read_indentation_curves(f, defaults);
        curves.insert(curves.end(), c.begin(), c.end());
      }
    if (!s.metadata.empty())
      read_curve_metadata(s.metadata, curves);
    for (auto &c : curves)
      {
        prepare_curve(c, s.corrections, s.min_hold);
        print_curve_preparation(c, stdout);
      }

    FitInputs inputs{s.files, "", invocation(), s.config, {}};
    const MaterialParameters start = material_from(s.config, inputs.configuration);
    inputs.resolved = {{"material", identity(start)}, {"model", word(indentation_models(), o.model)}};
    if (o.model == IndentationModelKind::fe)
      inputs.resolved["fe"] = identity(o.fe);
    inputs.resolved["solid"] = s.models;
    if (std::any_of(models.begin(), models.end(), relaxes))
      inputs.resolved["prony_terms"] = o.prony_terms;
    std::vector<PermeabilityFitResult> fits;
    std::vector<ModelEvidence> evidence;
    for (const PermeabilityFitOptions &om : options)
      {
        const std::string name = model_name(om.solid, om.prony_terms);
        if (!s.quiet)
          std::fprintf(stderr, "fitting %zu curve(s) with the %s %s model\n", curves.size(),
                       word(indentation_models(), o.model).c_str(), name.c_str());
        fits.push_back(fit_permeability(curves, start, om));
        evidence.push_back(model_evidence(fits.back(), name));
        if (models.size() > 1)
          std::printf("model %s:\n", name.c_str());
        print_permeability_fit(fits.back(), om, stdout);
      }
    const std::size_t chosen = models.size() > 1 ? choose_model(evidence) : 0;
    PermeabilityFitResult &r = fits[chosen];
    o = options[chosen];
    if (models.size() > 1)
      {
        r.comparison = evidence;
        print_model_comparison(evidence, stdout);
      }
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
    cmd->add_option("CURVES", s->files, "curve files, fitted jointly: CSV (time_s, depth_um, force_uN[, curve]), any "
                                        "delimited text naming its columns' units, or a TriboScan text export "
                                        "(data/README.md)")
      ->required()->check(CLI::ExistingFile);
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
    cmd->add_flag("--resume", s->resume, "fe: continue an interrupted fit from OUTPUT.journal without repeating "
                                         "its finished FE solves");
    cmd->add_flag("--quiet", s->quiet, "no per-iteration progress");
    cmd->callback([s, &status, cmd]() {
      s->scan_given = cmd->count("--scan-points") > 0;
      s->profile_given = cmd->count("--profile-points") > 0;
      s->free_given = cmd->count("--free") > 0;
      status = run_fit_permeability(*s);
    });
  }
} // namespace jointcal
