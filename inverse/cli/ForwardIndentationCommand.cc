// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/ForwardIndentationCommand.h"

#include "forward/MaterialParameters.h"
#include "forward/ParameterFile.h"
#include "forward/indentation/SphericalIndentation.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/indentation/SyntheticCurve.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/cli/SolidModelOption.h"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace jointcal
{
  namespace
  {
    void write_result(const std::string &file, const ForwardIndentationSettings &s, const std::string &command_line,
                      const std::string &settings, const IndentationCurve &c)
    {
      using namespace dealii;
      write_atomically(file, [&](const std::string &temporary) {
        HDF5::File h5(temporary, HDF5::File::FileAccessMode::create);
        write_run_record(h5, "forward indentation");
        auto in = h5.create_group("inputs");
        in.set_attribute("command_line", command_line);
        in.set_attribute("model", word(indentation_models(), s.model));
        in.set_attribute("solid", s.solid);
        in.set_attribute("settings", settings);
        in.set_attribute("curve_file", s.csv);
        in.set_attribute("curve_format", word(curve_formats(), s.format));
        write_file_hash(in, "curve_file", s.csv);
        in.set_attribute("units", std::string("um, s, kPa; force uN"));
        auto g = h5.create_group("curve");
        g.set_attribute("name", c.name);
        g.write_dataset("time_s", c.time_s);
        g.write_dataset("depth_um", c.depth_um);
        std::vector<double> force(c.force_nN);
        for (double &v : force)
          v *= 1e-3;
        g.write_dataset("force_uN", force);
      });
    }
  } // namespace

  int run_forward_indentation(ForwardIndentationSettings s)
  {
    const std::string command_line = invocation(); // with the resolved generator settings beside it
    require_writable({{"--output", s.csv}, {"--result", s.result}});
    s.sampling.baseline_nN = 1e3 * s.baseline_uN;
    s.sampling.drift_nN_per_s = 1e3 * s.drift_uN_per_s;
    s.material.validate();
    require_positive("option --radius", s.radius);
    s.sampling.validate();
    const std::vector<SolidModel> solids = solid_models_of(s.solid);
    if (solids.size() != 1)
      throw InputError("option --model: one solid for a forward run, not '" + s.solid + "'");
    const SolidModel solid = solids.front();
    s.prony.validate();
    if (relaxes(solid) && s.prony.terms() == 0)
      throw InputError("option --model: a " + s.solid + " solid needs its Prony terms (--prony-weights, --prony-times)");
    if (!relaxes(solid) && s.prony.terms() > 0)
      throw InputError("option --prony-weights: a poroelastic solid does not relax; give --model poroviscoelastic");
    if (relaxes(solid) && s.model == IndentationModelKind::fe)
      throw InputError("option --model: the FE level has a poroelastic solid only; give --fidelity closed-form");
    const MaterialParameters &m = s.material;
    const RampHoldHistory h{s.sampling.approach_s, s.sampling.ramp_rate_um_per_s, s.sampling.hold_depth_um, s.radius};
    const UnitInterval rule(48);
    IndentationForceCurve fe;
    if (s.model == IndentationModelKind::fe)
      {
        fe = fe_indentation_curve(m, h, s.sampling.hold_s, s.fe);
        std::printf("FE model: %u dofs, %u steps, %u Newton iterations, %u cut-backs, %.1f s\n", fe.dofs,
                    fe.statistics.steps, fe.statistics.newton_iterations, fe.statistics.cutbacks, fe.seconds);
      }
    const IndentationCurve c = synthetic_curve(s.name, s.sampling, s.radius, [&](double t) {
      if (s.model == IndentationModelKind::fe)
        return fe.force_at(t - h.contact_time_s);
      return RampHoldKernel(t, h, rule).force_and_derivatives(m.shear_modulus, m.lame_lambda, m.consolidation_coefficient(),
                                                              solid, s.prony)[0];
    });
    char fe_settings[256] = "";
    if (s.model == IndentationModelKind::fe)
      std::snprintf(fe_settings, sizeof fe_settings,
                    "; FE sample radius %g um, thickness %g um, contact element %g um, grading %g, first step %g s, "
                    "%u + %u force samples",
                    s.fe.geometry.sample_radius_um, s.fe.geometry.sample_thickness_um, s.fe.geometry.contact_element_um,
                    s.fe.geometry.grading, s.fe.time_step, s.fe.ramp_outputs, s.fe.hold_outputs);
    std::string fe_text = fe_settings;
    for (unsigned int i = 0; i < s.prony.terms(); ++i)
      {
        char term[96];
        std::snprintf(term, sizeof term, "; Prony term %u: w = %g, tau = %g s", i + 1, s.prony.weight[i], s.prony.tau_s[i]);
        fe_text += term;
      }
    const Sampling &sa = s.sampling;
    char settings[1024];
    std::snprintf(settings, sizeof settings,
                  "model %s %s; K0 = %g um^2, mu = %g kPa, lambda = %g kPa, mu_f = %g kPa s (nu = %.4f, D = %.4g um^2/s); "
                  "R = %g um, approach %g s from %g um, ramp %g um/s to %g um, hold %g s, unloading %g s, %g Hz, force "
                  "noise SD %g of the peak, depth noise SD %g um, baseline %g uN drifting %g uN/s, recorded depth = true "
                  "depth + %g um, preload depth %g um, %u preconditioning cycles of %g um, seed %u%s",
                  word(indentation_models(), s.model).c_str(), s.solid.c_str(), m.initial_permeability, m.shear_modulus, m.lame_lambda, m.fluid_viscosity,
                  m.poisson_ratio(), m.consolidation_coefficient(), s.radius, sa.approach_s, sa.approach_start_depth_um,
                  sa.ramp_rate_um_per_s, sa.hold_depth_um, sa.hold_s, sa.unload_s, sa.rate_hz, sa.noise,
                  sa.depth_noise_um, 1e-3 * sa.baseline_nN, 1e-3 * sa.drift_nN_per_s, sa.depth_offset_um,
                  sa.preload_depth_um, sa.precondition_cycles, sa.precondition_depth_um, sa.seed,
                  fe_text.c_str());
    if (s.format == CurveFormat::csv)
      write_indentation_csv(s.csv, {c}, {"generated by: " + command_line, settings});
    else
      {
        if (s.format == CurveFormat::triboscan)
          write_triboscan_export(s.csv, c);
        else
          write_testing_machine_table(s.csv, c);
        std::printf("generator settings (the export has no place for them): %s\n", settings);
      }
    std::printf("wrote %s (%zu samples; peak force %.4g uN)\n", s.csv.c_str(), c.time_s.size(),
                1e-3 * *std::max_element(c.force_nN.begin(), c.force_nN.end()));
    if (!s.result.empty())
      {
        write_result(s.result, s, command_line, settings, c);
        std::printf("wrote %s\n", s.result.c_str());
      }
    return 0;
  }

  void add_forward_indentation_command(CLI::App &forward, int &status)
  {
    auto s = std::make_shared<ForwardIndentationSettings>();
    auto *cmd = forward.add_subcommand("indentation", "a ramp-hold spherical indentation curve, sampled with noise, as CSV");
    cmd->add_option("--model", s->solid, "the solid: poroelastic (default) | viscoelastic | poroviscoelastic");
    add_choice(*cmd, "--fidelity", s->model, indentation_models(),
               "closed-form (master curve, default) | fe (axisymmetric finite-strain FE, poroelastic)");
    cmd->add_option("--prony-weights", s->prony.weight, "a viscous solid's Prony weights w_i = G_i/G_inf, comma-separated")
      ->delimiter(',')->check(checks::nonnegative());
    cmd->add_option("--prony-times", s->prony.tau_s, "their relaxation times tau_i [s], comma-separated")
      ->delimiter(',')->check(checks::positive());
    cmd->add_option("--output,--csv", s->csv, "output file (the project CSV, or the --format's layout)")
      ->required();
    cmd->add_option("--result", s->result, "HDF5 result: the run record, the settings and the curve");
    add_choice(*cmd, "--format", s->format, curve_formats(),
               "csv (the project CSV, default) | triboscan (a TriboScan text export) | testing-machine (names and "
               "units rows, Sec/mm/N, compression negative)");
    cmd->add_option("--name", s->name, "curve name (the `curve` column)");
    cmd->add_option("--K0", s->material.initial_permeability, "permeability K0 [um^2]")
      ->check(checks::positive());
    cmd->add_option("--mu", s->material.shear_modulus, "shear modulus [kPa]")
      ->check(checks::positive());
    cmd->add_option("--lambda", s->material.lame_lambda, "Lame lambda [kPa]")
      ->check(checks::nonnegative());
    cmd->add_option("--viscosity", s->material.fluid_viscosity, "fluid viscosity mu_f [kPa s]")
      ->check(checks::positive());
    cmd->add_option("--radius", s->radius, "indenter radius [um]")
      ->check(checks::positive());
    cmd->add_option("--depth", s->sampling.hold_depth_um, "hold depth [um]")
      ->check(checks::positive());
    cmd->add_option("--ramp-rate", s->sampling.ramp_rate_um_per_s, "ramp rate [um/s]")
      ->check(checks::positive());
    cmd->add_option("--hold", s->sampling.hold_s, "hold duration [s]")
      ->check(checks::positive());
    cmd->add_option("--rate-hz", s->sampling.rate_hz, "sampling rate [Hz]")
      ->check(checks::positive());
    cmd->add_option("--approach", s->sampling.approach_s, "samples before contact [s] (default 5)")
      ->check(checks::nonnegative());
    cmd->add_option("--approach-from", s->sampling.approach_start_depth_um,
                    "true depth at the first sample [um] (< 0: the tip approaches the surface; default 0)")
      ->check(checks::finite());
    cmd->add_option("--unload", s->sampling.unload_s, "unloading at the ramp rate after the hold [s] (default 0)")
      ->check(checks::nonnegative());
    cmd->add_option("--depth-noise", s->sampling.depth_noise_um, "depth noise SD [um] (default 0)")
      ->check(checks::nonnegative());
    cmd->add_option("--baseline", s->baseline_uN, "force reading at zero load [uN] (default 0)")
      ->check(checks::finite());
    cmd->add_option("--drift", s->drift_uN_per_s, "drift of the force baseline [uN/s] (default 0)")
      ->check(checks::finite());
    cmd->add_option("--depth-offset", s->sampling.depth_offset_um,
                    "recorded depth minus true depth [um] (the instrument's zero off contact; default 0)")
      ->check(checks::finite());
    cmd->add_option("--preload-depth", s->sampling.preload_depth_um,
                    "the record starts in contact at this true depth of the ramp [um] (no approach; default 0: none)")
      ->check(checks::nonnegative());
    cmd->add_option("--precondition-cycles", s->sampling.precondition_cycles,
                    "triangular preconditioning cycles before the record, at the ramp rate (default 0)");
    cmd->add_option("--precondition-depth", s->sampling.precondition_depth_um,
                    "their amplitude above the record's first depth [um]")
      ->check(checks::nonnegative());
    cmd->add_option("--noise", s->sampling.noise, "force noise SD [fraction of the peak force]")
      ->check(checks::nonnegative());
    cmd->add_option("--seed", s->sampling.seed, "noise seed");
    cmd->add_option("--sample-radius", s->fe.geometry.sample_radius_um, "FE: sample radius [um]")
      ->check(checks::positive());
    cmd->add_option("--thickness", s->fe.geometry.sample_thickness_um, "FE: sample thickness [um]")
      ->check(checks::positive());
    cmd->add_option("--element", s->fe.geometry.contact_element_um, "FE: element size over the contact [um]")
      ->check(checks::positive());
    cmd->add_option("--first-step", s->fe.time_step, "FE: first time step [s]")
      ->check(checks::positive());
    cmd->add_option("--penalty", s->fe.contact_penalty, "FE: contact penalty, in units of (lambda + 2 mu)/(element size)")
      ->check(checks::positive());
    cmd->add_flag("--verbose", s->fe.verbose, "FE: print every Newton iteration");
    cmd->callback([s, &status]() {
      status = run_forward_indentation(*s);
    });
  }
} // namespace jointcal
