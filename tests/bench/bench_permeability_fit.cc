// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Benchmark (not a test): time per permeability fit and the fitted K0, per model and data set.
// First table: curves made with the closed-form model at 48 quadrature points (the fit uses 24),
// 10 Hz, 0.2 % force noise, R = 25 µm, 100 nm/s to 5 µm, 180 s hold.
// Second table (argument `fe`, about half an hour): the bundled FE-generated gel curve
// (data/indentation/gel.csv, truth K0 = 1e-3 µm²) fitted by every model, with the fit's defaults.
#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/IndentationReader.h"
#include "inverse/indentation/PermeabilityFit.h"
#include "inverse/indentation/SyntheticCurve.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

using namespace jointcal;

namespace
{
  IndentationCurve curve(const MaterialParameters &m, unsigned int seed)
  {
    Sampling s;
    s.seed = seed;
    const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 25.0};
    const UnitInterval rule(48);
    IndentationCurve c = synthetic_curve("A", s, 25.0, [&](double t) {
      return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(), m.consolidation_coefficient(), rule);
    });
    prepare_curve(c, {ContactPointMethod::depth, BaselineMethod::none}, 10);
    return c;
  }

  void run(const char *label, const MaterialParameters &truth, PermeabilityFitOptions o)
  {
    const IndentationCurve c = curve(truth, 5);
    MaterialParameters start = truth;
    start.initial_permeability = 1e-2;
    const auto t0 = std::chrono::steady_clock::now();
    o.profile_points = 0;
    o.scan_points = 0;
    const double lm = fit_permeability({c}, truth, o).seconds;
    o.scan_points = 21;
    o.profile_points = 101;
    const PermeabilityFitResult r = fit_permeability({c}, start, o);
    const double all = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - lm;
    const ParameterEstimate &k = r.estimates.front();
    // Coverage of the covariance interval over noise draws (local fits started at the truth).
    o.profile_points = 0;
    o.scan_points = 0;
    unsigned int inside = 0;
    const unsigned int draws = 100;
    for (unsigned int d = 0; d < draws; ++d)
      {
        const ParameterEstimate e = fit_permeability({curve(truth, 100 + d)}, truth, o).estimates.front();
        inside += e.lower <= truth.initial_permeability && truth.initial_permeability <= e.upper;
      }
    std::printf("| %s | %s | %zu | %.4g | [%.4g, %.4g] (%s) | %.3f s | %.2f s | %u/%u |\n", word(indentation_models(), o.model).c_str(), label,
                c.fitted_samples(), k.value, k.lower, k.upper, k.interval.c_str(), lm, all, inside, draws);
  }

  // One fit of the bundled gel curve, from K0 = 1e-2 µm², with the command's defaults for the model.
  void run_on_bundled_gel(const char *label, const MaterialParameters &gel, PermeabilityFitOptions o)
  {
    std::vector<IndentationCurve> curves = read_indentation_curves(JOINTCAL_SOURCE_DIR "/data/indentation/gel.csv", {});
    for (auto &c : curves)
      prepare_curve(c, {ContactPointMethod::depth, BaselineMethod::none}, 10);
    MaterialParameters start = gel;
    start.initial_permeability = 1e-2;
    if (o.model == IndentationModelKind::fe)
      o.scan_points = 6, o.profile_points = 11;
    const PermeabilityFitResult r = fit_permeability(curves, start, o);
    const ParameterEstimate &k = r.estimates.front();
    std::printf("| %s | %.4g | [%.4g, %.4g] | [%.4g, %.4g] | %.3f %% | %u | %.1f s |\n", label, k.value, k.lower, k.upper,
                k.lower_with_model, k.upper_with_model, 100 * r.rms_residual, r.evaluations, r.seconds);
    std::fflush(stdout);
  }
} // namespace

int main(int argc, char **argv)
{
  const MaterialParameters gel = MaterialParameters::from_file(JOINTCAL_SOURCE_DIR "/configs/gel.prm");
  std::printf("| model | data (truth K0 = 1e-3 um^2) | samples | K0 [um^2] | 95 %% interval | local fit from the truth | "
              "scan + fit + profile | coverage of the interval |\n|---|---|---|---|---|---|---|---|\n");
  run("gel-like (configs/gel.prm)", gel, {});
  run("paper (Table C.1)", MaterialParameters{}, {});

  if (argc < 2 || std::strcmp(argv[1], "fe") != 0)
    return 0;
  std::printf("\n| model on data/indentation/gel.csv (truth 1e-3 um^2) | K0 [um^2] | 95 %% interval | with model accuracy | "
              "RMS residual | evaluations (FE: solves) | time |\n|---|---|---|---|---|---|---|\n");
  run_on_bundled_gel("closed form", gel, {});
  PermeabilityFitOptions fe;
  fe.model = IndentationModelKind::fe;
  fe.fe.geometry.contact_element_um = 4;
  run_on_bundled_gel("FE, fe-coarse level (4 um elements)", gel, fe);
  fe.fe.geometry.contact_element_um = 2;
  run_on_bundled_gel("FE, fe-default level (2 um elements)", gel, fe);
}
