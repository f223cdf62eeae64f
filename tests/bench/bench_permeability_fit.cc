// Benchmark (not a test): time per permeability fit and the fitted K0, per model and data set.
// Curves: 10 Hz, 0.2 % force noise, R = 25 µm, 100 nm/s to 5 µm, 180 s hold, made with the
// closed-form model at 48 quadrature points (the fit uses 24).
#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/PermeabilityFit.h"
#include "inverse/indentation/SyntheticCurve.h"

#include <chrono>
#include <cmath>
#include <cstdio>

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
    find_ramp_and_hold(c, {}, 10);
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
    std::printf("| %s | %s | %zu | %.4g | [%.4g, %.4g] (%s) | %.3f s | %.2f s | %u/%u |\n", o.model.c_str(), label,
                c.fitted_samples(), k.value, k.lower, k.upper, k.interval.c_str(), lm, all, inside, draws);
  }
} // namespace

int main()
{
  const MaterialParameters gel = MaterialParameters::from_file(JOINTCAL_SOURCE_DIR "/configs/gel.prm");
  std::printf("| model | data (truth K0 = 1e-3 um^2) | samples | K0 [um^2] | 95 %% interval | local fit from the truth | "
              "scan + fit + profile | coverage of the interval |\n|---|---|---|---|---|---|---|---|\n");
  run("gel-like (configs/gel.prm)", gel, {});
  run("paper (Table C.1)", MaterialParameters{}, {});
}
