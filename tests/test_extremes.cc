// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The extremes matrix: every scene and level at and beyond the edges of its meaningful range.
// Each case either converges, its outputs finite and its accuracy checked against a reference
// where one exists (the closed form's drained and undrained limits, the exact dilation of uniform
// growth), or stops with a one-line message naming the cause. Never NaN, never a crash; ctest
// bounds each case's time (tests/CMakeLists.txt). The expected outcome of every case is pinned,
// so a change of outcome fails. Run the executable alone for the table (docs/testing.md).
#include "forward/ParameterFile.h"
#include "forward/humerus/GrownEquilibrium.h"
#include "forward/humerus/HumerusCycle.h"
#include "forward/indentation/IndentationModel.h"
#include "forward/indentation/SphericalIndentation.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/SurfaceMap.h"
#include "forward/verification/Verification.h"
#include "tests/ExactDilation.h"

#include <deal.II/base/timer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace jointcal;

namespace
{
  // What a case did: converged (with the accuracy it reached, when it has a reference) or stopped.
  struct Outcome
  {
    std::string accuracy = "no reference";
    unsigned int newton_iterations = 0;
  };

  struct ExtremeCase
  {
    std::string name;
    std::string stops_with; // empty: converges; else a part of the message that names the cause
    std::function<Outcome()> run;
  };

  // A value of a converged run: finite, or the case fails naming it.
  void require_finite(const std::vector<double> &values, const std::string &what)
  {
    for (std::size_t i = 0; i < values.size(); ++i)
      ASSERT_TRUE(std::isfinite(values[i])) << what << "[" << i << "] = " << values[i];
  }

  std::string relative_error(const char *what, double value, double reference, double bound)
  {
    std::ostringstream s;
    s.precision(2);
    s << what << " " << std::abs(value / reference - 1) << " (bound " << bound << ")";
    EXPECT_LT(std::abs(value / reference - 1), bound) << what << ": " << value << " against " << reference;
    return s.str();
  }

  // ---- indentation: the closed form and the axisymmetric FE model ----

  const double paper_viscosity = 0.89, water_viscosity = 8.9e-7; // kPa s

  MaterialParameters cartilage(double K0, double viscosity = paper_viscosity)
  {
    MaterialParameters m;
    m.initial_permeability = K0, m.fluid_viscosity = viscosity;
    return m;
  }
  MaterialParameters with_poisson(double nu) // λ/μ = 2ν/(1 − 2ν)
  {
    MaterialParameters m = cartilage(1e-3);
    m.lame_lambda = m.shear_modulus * 2 * nu / (1 - 2 * nu);
    return m;
  }

  // Hertz: F = (16/3) μ √R δ^{3/2} × 1 (undrained) or × 1/(2(1 − ν)) (drained).
  double hertz(const MaterialParameters &m, const RampHoldHistory &h, bool drained)
  {
    const double factor = drained ? 1 / (2 * (1 - m.poisson_ratio())) : 1.0;
    return 16.0 / 3.0 * m.shear_modulus * std::sqrt(h.indenter_radius_um) * std::pow(h.hold_depth_um, 1.5) * factor;
  }

  // 1 µm at 0.1 µm/s with R = 25 µm, held 20 s.
  const RampHoldHistory shallow{0.0, 0.1, 1.0, 25.0};

  // The closed-form force at the end of the ramp and of the hold, against Hertz where a limit applies.
  Outcome closed_form(const MaterialParameters &m, const RampHoldHistory &h, int limit /* -1 undrained, 1 drained */)
  {
    m.validate();
    const UnitInterval rule(48);
    const double peak = spherical_ramp_hold_force(h.ramp_end_s(), h, m.shear_modulus, m.poisson_ratio(),
                                                  m.consolidation_coefficient(), rule);
    const double end = spherical_ramp_hold_force(h.ramp_end_s() + 20, h, m.shear_modulus, m.poisson_ratio(),
                                                 m.consolidation_coefficient(), rule);
    require_finite({peak, end}, "force");
    Outcome o;
    if (limit != 0)
      o.accuracy = relative_error("peak force against Hertz", peak, hertz(m, h, limit > 0), 1e-3);
    else
      EXPECT_TRUE(hertz(m, h, true) * (1 - 1e-9) <= end && peak <= hertz(m, h, false) * (1 + 1e-9))
        << "between the drained and undrained Hertz forces";
    return o;
  }

  IndentationFeOptions coarse_fe()
  {
    IndentationFeOptions o;
    o.geometry.contact_element_um = 1.0;
    o.geometry.sample_radius_um = o.geometry.sample_thickness_um = 80;
    o.time_step = 0.25;
    o.ramp_outputs = o.hold_outputs = 10;
    return o;
  }

  // The FE curve; at a limit, its peak against Hertz (finite strain and a 80 µm sample of 1 µm
  // elements: within 5 %).
  Outcome fe(const MaterialParameters &m, const RampHoldHistory &h, const IndentationFeOptions &options, int limit)
  {
    const IndentationForceCurve c = fe_indentation_curve(m, h, 20.0, options);
    require_finite(c.force_nN, "force");
    Outcome o;
    o.newton_iterations = c.statistics.newton_iterations;
    if (limit != 0)
      o.accuracy = relative_error("peak force against Hertz", c.force_at(h.ramp_end_s()), hertz(m, h, limit > 0), 0.05);
    return o;
  }

  // ---- verification scenes at extreme time steps ----

  Outcome verification(const std::string &scene, double dt_factor)
  {
    VerificationOptions o;
    o.time_step_factor = dt_factor;
    const VerificationReport r = verify(scene, o);
    Outcome out;
    out.newton_iterations = r.statistics.newton_iterations;
    double worst = 0;
    for (const auto &c : r.checks)
      {
        EXPECT_TRUE(std::isfinite(c.error)) << c.quantity;
        worst = std::max(worst, c.error / c.tolerance);
      }
    std::ostringstream s;
    s.precision(2);
    s << "largest error/tolerance " << worst << (r.passed() ? "" : " (the default step's tolerances)");
    out.accuracy = s.str();
    return out;
  }

  // ---- the humerus cycle ----

  HumerusCycleParameters idealised(unsigned int steps = 5)
  {
    HumerusCycleParameters p;
    p.time_step_s = p.load_end_s / steps;
    return p;
  }
  HumerusCycleParameters real_coarse(unsigned int steps = 5)
  {
    HumerusCycleParameters p = idealised(steps);
    p.mesh = JOINTCAL_DATA "/humerus/humerus_mesh_17dpa_coarse.inp";
    return p;
  }
  GrowthParameters pressure_growth(double km = 1e-5)
  {
    GrowthParameters g;
    g.law = GrowthLawKind::pressure, g.mechanical_rate = km;
    return g;
  }
  SolverParameters cycle_solver(const HumerusCycleParameters &p)
  {
    SolverParameters s;
    s.time_step = p.time_step_s;
    s.adaptive_time_step = false;
    s.reuse_factorisation = true;
    return s;
  }

  Outcome cycle(const HumerusCycleParameters &p, const MaterialParameters &m, const GrowthParameters &g = pressure_growth())
  {
    const HumerusCycleResult r = run_humerus_cycle(p, m, g, cycle_solver(p));
    require_finite(r.theta, "theta");
    require_finite(r.stimulus_integral, "stimulus integral");
    require_finite(r.solution, "solution");
    Outcome o;
    o.newton_iterations = r.statistics.newton_iterations;
    return o;
  }

  // The cycle's load × factor.
  Outcome overload(double factor)
  {
    HumerusCycleParameters p = real_coarse();
    p.loading.q_max_kPa *= factor, p.loading.q_min_kPa *= factor;
    SolverParameters s = cycle_solver(p);
    s.max_cutbacks = 4;
    run_humerus_cycle(p, MaterialParameters{}, pressure_growth(), s);
    return {};
  }

  // Unloaded growth to ϑ = theta in one cycle of 20 steps: the exact stress-free dilation.
  Outcome uniform_growth_to(double theta)
  {
    HumerusCycleParameters p = real_coarse(20);
    p.loading.q_max_kPa = p.loading.q_min_kPa = 0;
    GrowthParameters g;
    g.law = GrowthLawKind::constant;
    g.biological_rate = (theta - 1) / (19 * p.time_step_s); // 19 growing steps
    SolverParameters s = cycle_solver(p);
    s.residual_tolerance = 1e-12;
    const HumerusCycleResult r = run_humerus_cycle(p, MaterialParameters{}, g, s);
    require_finite(r.solution, "solution");
    const auto [worst, largest] = exact::distance_from_dilation(p, r.surface, theta - 1);
    std::ostringstream a;
    a.precision(2);
    a << "distance from the exact dilation " << worst / largest << " of " << largest << " um (bound 1e-8)";
    EXPECT_LT(worst, 1e-8 * largest);
    Outcome o;
    o.accuracy = a.str();
    o.newton_iterations = r.statistics.newton_iterations;
    return o;
  }

  // The grown equilibrium of uniform growth to ϑ = theta in one imposed increment.
  Outcome grown_uniformly_to(double theta)
  {
    const HumerusCycleParameters p = real_coarse();
    SolverParameters s = cycle_solver(p);
    s.residual_tolerance = 1e-12;
    const std::vector<double> increment(512 * 27, (theta - 1) / 1000);
    const GrownEquilibriumResult r = grown_equilibrium(p, MaterialParameters{}, GrowthParameters{}, s, increment, 1000);
    const auto [worst, largest] = exact::distance_from_dilation(p, r.surface, theta - 1);
    std::ostringstream a;
    a.precision(2);
    a << "distance from the exact dilation " << worst / largest << " (bound 1e-8), " << r.halvings << " halvings";
    EXPECT_LT(worst, 1e-8 * largest);
    Outcome o;
    o.accuracy = a.str();
    o.newton_iterations = r.statistics.newton_iterations;
    return o;
  }

  // ---- morphometrics on degenerate surfaces ----

  // Points of a cylinder of radius R over z in [0, 3.5 R], with a cap (hemisphere, flat disc, or
  // none) and optionally two holes in the shaft, every `step` rad and R·step in z.
  std::vector<dealii::Point<3>> shaft_and_cap(double R, const std::string &cap, bool holes, double step = 0.02)
  {
    std::vector<dealii::Point<3>> p;
    for (double a = -M_PI; a < M_PI; a += step)
      {
        for (double z = 0; z <= 3.5 * R; z += R * step)
          if (!holes || std::abs(z - 1.5 * R) > 0.3 * R || std::abs(std::remainder(a - 1.0, 2 * M_PI)) > 0.4)
            p.emplace_back(R * std::cos(a), R * std::sin(a), z);
        if (cap == "hemisphere")
          for (double e = step; e < M_PI / 2; e += step)
            p.emplace_back(R * std::cos(e) * std::cos(a), R * std::cos(e) * std::sin(a), 3.5 * R + R * std::sin(e));
        else if (cap == "flat")
          for (double r = 0; r < R; r += R * step)
            p.emplace_back(r * std::cos(a), r * std::sin(a), 3.5 * R);
      }
    return p;
  }

  Outcome morphometrics(const std::vector<dealii::Point<3>> &points)
  {
    const SurfaceMap map = surface_map(points, SurfaceMapOptions{});
    const EpicondyleMetrics m = epicondyle_metrics(map);
    for (const auto &f : m.features)
      if (f.found)
        require_finite({f.region.area, f.region.volume, f.region.centroid_azimuth_deg}, f.name);
    Outcome o;
    o.accuracy = std::to_string(m.regions.size()) + " regions";
    return o;
  }

  std::vector<ExtremeCase> extreme_cases()
  {
    const RampHoldHistory deep{0.0, 0.5, 12.5, 25.0}; // 0.5 R
    std::vector<ExtremeCase> c = {
      // Closed form: the drained and undrained limits at the permeability extremes, with the
      // paper's fluid viscosity and with water's (k = K0/μ_f: 1e6 × more permeable).
      {"closed form, K0 = 1e-8 um^2 (undrained)", "", [] { return closed_form(cartilage(1e-8), shallow, -1); }},
      {"closed form, K0 = 1e2 um^2 (drained)", "", [] { return closed_form(cartilage(1e2), shallow, 1); }},
      {"closed form, K0 = 1e-8 um^2, water", "", [] { return closed_form(cartilage(1e-8, water_viscosity), shallow, 0); }},
      {"closed form, K0 = 1e2 um^2, water (drained)", "", [] { return closed_form(cartilage(1e2, water_viscosity), shallow, 1); }},
      {"closed form, nu = 0", "", [] { return closed_form(with_poisson(0), shallow, 0); }},
      {"closed form, nu = 0.4999 (lambda/mu = 5e3)", "", [] { return closed_form(with_poisson(0.4999), shallow, 0); }},
      {"closed form, depth 0.5 R", "", [deep] { return closed_form(cartilage(1e-3), deep, 0); }},
      // FE indentation.
      {"FE indentation, K0 = 1e-8 um^2 (undrained)", "", [] { return fe(cartilage(1e-8), shallow, coarse_fe(), -1); }},
      {"FE indentation, K0 = 1e2 um^2 (drained)", "", [] { return fe(cartilage(1e2), shallow, coarse_fe(), 1); }},
      {"FE indentation, K0 = 1e2 um^2, water", "", [] { return fe(cartilage(1e2, water_viscosity), shallow, coarse_fe(), 1); }},
      {"FE indentation, nu = 0", "", [] { return fe(with_poisson(0), shallow, coarse_fe(), 0); }},
      {"FE indentation, nu = 0.4999", "", [] { return fe(with_poisson(0.4999), shallow, coarse_fe(), 0); }},
      {"FE indentation, n0S = 0.95", "", [] {
         MaterialParameters m = cartilage(1e-3);
         m.initial_solid_fraction = 0.95;
         return fe(m, shallow, coarse_fe(), 0);
       }},
      {"FE indentation, kappa = 10", "", [] {
         MaterialParameters m = cartilage(1e-3);
         m.permeability_exponent = 10;
         return fe(m, shallow, coarse_fe(), 0);
       }},
      {"FE indentation, first step 1e-5 s", "", [] {
         IndentationFeOptions o = coarse_fe();
         o.time_step = 1e-5;
         return fe(cartilage(1e-3), shallow, o, 0);
       }},
      {"FE indentation, steps of 10 s", "", [] {
         IndentationFeOptions o = coarse_fe();
         o.time_step = o.max_time_step = 10;
         return fe(cartilage(1e-3), shallow, o, 0);
       }},
      {"FE indentation, depth 0.5 R, thickness 2 a", "", [deep] {
         IndentationFeOptions o = coarse_fe();
         o.geometry.contact_element_um = 2;
         o.geometry.sample_thickness_um = 2 * std::sqrt(deep.indenter_radius_um * deep.hold_depth_um);
         o.geometry.sample_radius_um = 80;
         return fe(cartilage(1e-3), deep, o, 0);
       }},
      // Verification scenes at steps 10 × smaller and larger than their defaults.
      {"Terzaghi, time step x 0.1", "", [] { return verification("terzaghi", 0.1); }},
      {"Terzaghi, time step x 10", "", [] { return verification("terzaghi", 10); }},
      {"confined growth, time step x 10", "", [] { return verification("confined-growth", 10); }},
      // The humerus cycle: five steps on the real coarse mesh unless said otherwise.
      {"humerus, idealised mesh, 5 steps", "", [] { return cycle(idealised(), MaterialParameters{}); }},
      {"humerus, 5 steps", "", [] { return cycle(real_coarse(), MaterialParameters{}); }},
      {"humerus, K0 = 1e-8 um^2", "", [] { return cycle(real_coarse(), cartilage(1e-8)); }},
      {"humerus, K0 = 1e2 um^2, water", "", [] { return cycle(real_coarse(), cartilage(1e2, water_viscosity)); }},
      {"humerus, nu = 0.4999", "", [] { return cycle(real_coarse(), with_poisson(0.4999)); }},
      {"humerus, nu = 0", "", [] { return cycle(real_coarse(), with_poisson(0)); }},
      {"humerus, n0S = 0.01", "", [] {
         MaterialParameters m;
         m.initial_solid_fraction = 0.01;
         return cycle(real_coarse(), m);
       }},
      {"humerus, n0S = 0.95", "", [] {
         MaterialParameters m;
         m.initial_solid_fraction = 0.95;
         return cycle(real_coarse(), m);
       }},
      {"humerus, kappa = 0", "", [] {
         MaterialParameters m;
         m.permeability_exponent = 0;
         return cycle(real_coarse(), m);
       }},
      {"humerus, kappa = 10", "", [] {
         MaterialParameters m;
         m.permeability_exponent = 10;
         return cycle(real_coarse(), m);
       }},
      {"humerus, one step of 10 s", "", [] {
         HumerusCycleParameters p = real_coarse();
         p.time_step_s = 10;
         return cycle(p, MaterialParameters{});
       }},
      {"humerus, 1 ms cycle in steps of 1e-5 s", "", [] {
         HumerusCycleParameters p = real_coarse();
         p.load_end_s = 1e-3, p.time_step_s = 1e-5;
         return cycle(p, MaterialParameters{});
       }},
      // (On the real coarse mesh this case takes over 2 minutes of cut-backs to stop.)
      {"humerus, idealised mesh, k_m = 1e-2 1/(kPa s)", "compaction point", [] {
         return cycle(idealised(), MaterialParameters{}, pressure_growth(1e-2));
       }},
      // Loads far past what the tissue bears: a step load that shorter steps cannot soften, so
      // these two allow 4 cut-backs instead of 12 (each costs a few refactorisations).
      {"humerus, load x 100 (q_min = -2 MPa), 4 cut-backs", "an element inverts", [] { return overload(100); }},
      {"humerus, load x 1e4, 4 cut-backs", "an element inverts", [] { return overload(1e4); }},
      {"humerus, unloaded uniform growth to theta = 1.5 in 19 steps", "", [] { return uniform_growth_to(1.5); }},
      {"grown equilibrium, uniform growth to theta = 3", "", [] { return grown_uniformly_to(3.0); }},
      // Morphometrics on degenerate and rescaled surfaces.
      {"morphometrics, a cylinder without a cap", "", [] { return morphometrics(shaft_and_cap(100, "none", false)); }},
      {"morphometrics, a flat cap", "", [] { return morphometrics(shaft_and_cap(100, "flat", false)); }},
      {"morphometrics, a surface with holes", "", [] { return morphometrics(shaft_and_cap(100, "hemisphere", true)); }},
      // The first ten points lie on one vertical line (one azimuth): no cylinder about them.
      {"morphometrics, ten points", "the cylinder fit gave no positive radius", [] {
         auto p = shaft_and_cap(100, "hemisphere", false);
         p.resize(10);
         return morphometrics(p);
       }},
      {"morphometrics, a surface scaled by 1e6", "", [] { return morphometrics(shaft_and_cap(1e8, "hemisphere", false)); }},
    };
    return c;
  }

  const std::vector<ExtremeCase> &cases()
  {
    static const std::vector<ExtremeCase> all = extreme_cases();
    return all;
  }

  // The table row of every case run in this process, printed at its end.
  std::vector<std::string> &table()
  {
    static std::vector<std::string> rows;
    return rows;
  }

  class Extremes : public testing::TestWithParam<std::size_t>
  {};

  TEST_P(Extremes, ConvergesOrStopsNamingTheCause)
  {
    const ExtremeCase &c = cases()[GetParam()];
    dealii::Timer timer;
    std::string outcome, detail;
    unsigned int iterations = 0;
    try
      {
        const Outcome o = c.run();
        outcome = "converges", detail = o.accuracy, iterations = o.newton_iterations;
        EXPECT_TRUE(c.stops_with.empty()) << c.name << ": converged, expected to stop naming '" << c.stops_with << "'";
      }
    catch (const std::exception &e) // SolverFailure, InputError: the run's own message
      {
        const std::string message = e.what();
        outcome = "stops", detail = message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << "a one-line message: " << message;
        if (c.stops_with.empty())
          ADD_FAILURE() << c.name << ": expected to converge, stopped: " << message;
        else
          EXPECT_NE(message.find(c.stops_with), std::string::npos) << message << " does not name " << c.stops_with;
      }
    char row[1024];
    std::snprintf(row, sizeof(row), "| %s | %s | %s | %u | %.1f |", c.name.c_str(), outcome.c_str(), detail.c_str(),
                  iterations, timer.wall_time());
    std::printf("%s\n", row); // under ctest, one row per case in the test log
    table().push_back(row);
  }

  std::string case_name(const testing::TestParamInfo<std::size_t> &info)
  {
    std::string n;
    for (const char ch : cases()[info.param].name)
      n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    return std::to_string(info.param) + "_" + n;
  }

  INSTANTIATE_TEST_SUITE_P(Matrix, Extremes, testing::Range<std::size_t>(0, cases().size()), case_name);

  struct PrintTable : testing::Environment
  {
    void TearDown() override
    {
      if (table().size() < 2)
        return;
      std::printf("\n| case | outcome | accuracy or message | Newton iterations | time [s] |\n|---|---|---|---|---|\n");
      for (const auto &row : table())
        std::printf("%s\n", row.c_str());
    }
  };
  testing::Environment *const print_table = testing::AddGlobalTestEnvironment(new PrintTable);
} // namespace
