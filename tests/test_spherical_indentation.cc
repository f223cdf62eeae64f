// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The closed-form ramp-hold indentation force: its quadrature, and its drained, undrained and
// step-loading limits (docs/model.md (M33)–(M35), Scene: indentation stress relaxation).
#include "forward/indentation/SphericalIndentation.h"

#include <array>
#include <utility>
#include <cmath>

#include <ceres/jet.h>
#include <gtest/gtest.h>

using namespace jointcal;

namespace
{
  const RampHoldHistory paper_ramp{0.0, 0.1, 5.0, 25.0}; // 100 nm/s to 5 µm, R = 25 µm
  const double mu = 2.0e3, nu = 0.25;

  double hertz(double h, double R, double modulus_factor) // (16/3) μ √R h^{3/2} × factor
  {
    return 16.0 / 3.0 * mu * std::sqrt(R) * std::pow(h, 1.5) * modulus_factor;
  }
} // namespace

TEST(SphericalIndentation, QuadratureIsConverged)
{
  const UnitInterval coarse(24), fine(400);
  for (const double t : {1.0, 25.0, 49.9, 50.0, 50.1, 60.0, 230.0})
    {
      const double a = spherical_ramp_hold_force(t, paper_ramp, mu, nu, 0.3, coarse);
      const double b = spherical_ramp_hold_force(t, paper_ramp, mu, nu, 0.3, fine);
      EXPECT_NEAR(a / b, 1.0, 1e-8) << "t = " << t;
    }
}

TEST(SphericalIndentation, DrainedAndUndrainedLimitsAreHertz)
{
  const UnitInterval rule(24);
  const double r_inf = 1.0 / (2.0 * (1.0 - nu));
  // Instant drainage: the drained Hertz force at every depth; no drainage: the undrained one.
  EXPECT_NEAR(spherical_ramp_hold_force(50.0, paper_ramp, mu, nu, 1e9, rule) / hertz(5.0, 25.0, r_inf), 1.0, 1e-4);
  EXPECT_NEAR(spherical_ramp_hold_force(30.0, paper_ramp, mu, nu, 1e9, rule) / hertz(3.0, 25.0, r_inf), 1.0, 1e-4);
  EXPECT_NEAR(spherical_ramp_hold_force(50.0, paper_ramp, mu, nu, 1e-12, rule) / hertz(5.0, 25.0, 1.0), 1.0, 1e-6);
}

TEST(SphericalIndentation, FastRampIsTheStepResponse)
{
  // A ramp of 1e-3 s against a²/D = 125 s: the hold follows the step response to within the ramp's share.
  const RampHoldHistory step{0.0, 5.0e3, 5.0, 25.0};
  const UnitInterval rule(24);
  const double D = 1.0, a2 = 125.0, r_inf = 1.0 / (2.0 * (1.0 - nu));
  for (const double t : {1.0, 10.0, 100.0, 500.0})
    {
      const double exact = hertz(5.0, 25.0, r_inf + (1 - r_inf) * poroelastic_relaxation(D * t / a2));
      EXPECT_NEAR(spherical_ramp_hold_force(t, step, mu, nu, D, rule) / exact, 1.0, 2e-4) << "t = " << t;
    }
}

TEST(SphericalIndentation, AnalyticGradientIsTheAutomaticOne)
{
  // The fit's analytic derivatives by ln K0, ln μ, ln λ against Ceres' automatic differentiation of
  // the templated force, over soft and stiff, fast- and slow-draining materials, in ramp and hold.
  using Jet = ceres::Jet<double, 3>;
  const UnitInterval rule(24);
  const double viscosity = 0.89; // [kPa s]
  for (const auto &[K0, mu_kPa, lambda_kPa] : {std::array<double, 3>{1e-3, 100, 100}, std::array<double, 3>{1e-8, 2e3, 1.0},
                                               std::array<double, 3>{1e2, 10, 1e5}, std::array<double, 3>{1e-1, 1e3, 0.0}})
    for (const double t : {0.5, 25.0, 50.0, 50.1, 60.0, 230.0})
      {
        const Jet lK0(std::log(K0), 0), lmu(std::log(mu_kPa), 1), llambda(std::log(lambda_kPa + 1e-300), 2);
        const Jet m = exp(lmu), l = exp(llambda), nu = l / (2.0 * (l + m)), D = (l + 2.0 * m) * exp(lK0) / viscosity;
        const Jet automatic = spherical_ramp_hold_force(t, paper_ramp, m, nu, D, rule);
        const double d = (lambda_kPa + 2 * mu_kPa) * K0 / viscosity;
        const RampHoldKernel::Derivatives analytic = RampHoldKernel(t, paper_ramp, rule).force_and_derivatives(mu_kPa, lambda_kPa, d);
        EXPECT_NEAR(analytic[0] / automatic.a, 1.0, 1e-14) << "K0 = " << K0 << ", t = " << t;
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(analytic[k + 1], automatic.v[k], 1e-12 * automatic.a) << "K0 = " << K0 << ", t = " << t << ", k = " << k;
      }
}

TEST(SphericalIndentation, ViscousSolidsMeetTheHereditaryIntegral)
{
  // (M48)–(M50) against adaptive quadrature of the same integrals (tests/reference/
  // viscoelastic_indentation.py: scipy quad to 1e-13): R = 25 µm, 100 nm/s to 5 µm, μ = λ = 100 kPa,
  // D = 5 µm²/s, one Prony term w = 0.5, τ = 10 s; in the ramp (20 s), at its end and in the hold.
  // The 24-point rule's error is below 1e-8 of the force (QuadratureIsConverged).
  const UnitInterval rule(24);
  const PronySeries prony{{0.5}, {10.0}};
  const double times[3] = {20.0, 50.0, 120.0};
  const std::pair<SolidModel, std::array<double, 3>> cases[3] = {
    {SolidModel::poroelastic, {6.100137568718e+03, 2.411291094689e+04, 2.077487542087e+04}},
    {SolidModel::viscoelastic, {6.310546428397e+03, 2.251261784438e+04, 1.987856393854e+04}},
    {SolidModel::poroviscoelastic, {7.719133215605e+03, 2.758928840245e+04, 2.077740180657e+04}}};
  for (const auto &[solid, exact] : cases)
    for (unsigned int i = 0; i < 3; ++i)
      EXPECT_NEAR(RampHoldKernel(times[i], paper_ramp, rule).force_and_derivatives(100, 100, 5, solid, prony)[0] / exact[i],
                  1.0, 1e-8)
        << word(solid_models(), solid) << ", t = " << times[i];
}

TEST(SphericalIndentation, ViscousSolidLimits)
{
  // A Prony weight of zero is the elastic solid; a poroviscoelastic solid that drains at once
  // (D → ∞) is the viscoelastic one; an undrained one (D → 0) is the viscoelastic solid of ν = ½.
  const UnitInterval rule(24);
  const PronySeries none{{0.0}, {10.0}}, one{{0.8}, {3.0}};
  for (const double t : {10.0, 50.0, 90.0})
    {
      const RampHoldKernel k(t, paper_ramp, rule);
      EXPECT_EQ(k.force_and_derivatives(100, 300, 5, SolidModel::poroviscoelastic, none)[0],
                k.force_and_derivatives(100, 300, 5)[0]);
      const double drained = k.force_and_derivatives(100, 300, 1e12, SolidModel::poroviscoelastic, one)[0];
      EXPECT_NEAR(drained / k.force_and_derivatives(100, 300, 5, SolidModel::viscoelastic, one)[0], 1.0, 1e-6);
      const double undrained = k.force_and_derivatives(100, 300, 1e-14, SolidModel::poroviscoelastic, one)[0];
      EXPECT_NEAR(undrained / k.force_and_derivatives(100, 1e12, 5, SolidModel::viscoelastic, one)[0], 1.0, 1e-6);
    }
}

TEST(SphericalIndentation, ADelayedContactIsTheShiftedHistory)
{
  // A contact δ later (the hold V δ shallower, the ramp's end unchanged), applied to a kernel's nodes,
  // equals the kernel built on that history to rounding (1e-12 of F), in ramp and hold; and ∂F/∂δ is
  // the central difference (step 1e-5 s, truncation ~1e-10 of F).
  const UnitInterval rule(24);
  const PronySeries prony{{0.7}, {2.0}};
  for (const SolidModel solid : {SolidModel::poroelastic, SolidModel::viscoelastic, SolidModel::poroviscoelastic})
    for (const double t : {5.0, 50.0, 51.0, 200.0})
      for (const double delay : {-0.3, 0.0, 0.8})
        {
          const RampHoldKernel k(t, paper_ramp, rule);
          const RampHoldHistory later{paper_ramp.contact_time_s + delay, paper_ramp.ramp_rate_um_per_s,
                                      paper_ramp.hold_depth_um - paper_ramp.ramp_rate_um_per_s * delay,
                                      paper_ramp.indenter_radius_um};
          const auto f = k.force_and_derivatives(100, 300, 5, solid, prony, delay);
          const auto g = RampHoldKernel(t, later, rule).force_and_derivatives(100, 300, 5, solid, prony);
          for (unsigned int j = 0; j < RampHoldKernel::delay_derivative; ++j)
            EXPECT_NEAR(f[j], g[j], 1e-12 * std::abs(g[0])) << word(solid_models(), solid) << ", t = " << t << ", " << j;
          const double h = 1e-5;
          const double difference = (k.force_and_derivatives(100, 300, 5, solid, prony, delay + h)[0] -
                                     k.force_and_derivatives(100, 300, 5, solid, prony, delay - h)[0]) / (2 * h);
          EXPECT_NEAR(f[RampHoldKernel::delay_derivative], difference, 1e-8 * f[0])
            << word(solid_models(), solid) << ", t = " << t << ", delay " << delay;
        }
}

TEST(SphericalIndentation, PronyDerivativesAreTheDifferenceQuotients)
{
  // ∂F/∂w_i and ∂F/∂ln τ_i of the analytic gradient against central differences (step 1e-5,
  // truncation error ~1e-10 of F), for two terms, in ramp and hold, with and without the fluid.
  const UnitInterval rule(24);
  const PronySeries prony{{0.7, 0.2}, {2.0, 40.0}};
  for (const SolidModel solid : {SolidModel::viscoelastic, SolidModel::poroviscoelastic})
    for (const double t : {5.0, 50.0, 51.0, 200.0})
      {
        const RampHoldKernel k(t, paper_ramp, rule);
        const auto f = k.force_and_derivatives(100, 300, 5, solid, prony);
        for (unsigned int i = 0; i < 2; ++i)
          for (const bool time : {false, true})
            {
              auto moved = [&](double step) {
                PronySeries p = prony;
                (time ? p.tau_s[i] : p.weight[i]) = time ? prony.tau_s[i] * std::exp(step) : prony.weight[i] + step;
                return k.force_and_derivatives(100, 300, 5, solid, p)[0];
              };
              const double h = 1e-5, difference = (moved(h) - moved(-h)) / (2 * h);
              EXPECT_NEAR(f[4 + (time ? max_prony_terms : 0) + i], difference, 1e-8 * f[0])
                << word(solid_models(), solid) << ", t = " << t << ", term " << i << (time ? " tau" : " w");
            }
      }
}
