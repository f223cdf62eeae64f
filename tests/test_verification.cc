// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Every verification scene against its exact solution, at the tolerance its discretisation meets.
#include "forward/verification/Verification.h"

#include <deal.II/base/hdf5.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace jointcal;

namespace
{
  void expect_all_checks_pass(const VerificationReport &r)
  {
    for (const auto &c : r.checks)
      EXPECT_LE(c.error, c.tolerance) << r.scene << ": " << c.quantity;
    EXPECT_EQ(r.statistics.cutbacks, 0u) << r.scene;
  }
} // namespace

TEST(Verification, Terzaghi) { expect_all_checks_pass(verify("terzaghi")); }
TEST(Verification, RampHoldConfinedCompression) { expect_all_checks_pass(verify("mow")); }
TEST(Verification, FreeUniformGrowthIsStressFree) { expect_all_checks_pass(verify("free-growth")); }
TEST(Verification, ConfinedUniformGrowthIsHydrostatic) { expect_all_checks_pass(verify("confined-growth")); }

TEST(Verification, AxisymmetricUnconfinedCompression) { expect_all_checks_pass(verify("unconfined")); }

TEST(Verification, MandelShowsThePressureOvershoot)
{
  const VerificationReport r = verify("mandel");
  expect_all_checks_pass(r);
  // The exact peak at ν = 0.2 is 1.099 p0 (at c t/a² ≈ 0.05).
  EXPECT_NEAR(1.0 - r.check("overshoot present: 1 - peak/p0 (must be < 0)").error, 1.099, 0.012);
}

// Observed orders on coarse levels (docs/model.md, Exact solutions and convergence orders: Q1 pressure
// O(h²) in L², backward Euler O(Δt)): the error of two levels, one halving apart, with the other
// discretisation fine enough not to mask it.
namespace
{
  double observed_order(const std::string &scene, const std::string &quantity, VerificationOptions coarse,
                        VerificationOptions fine)
  {
    return std::log2(verify(scene, coarse).check(quantity).error / verify(scene, fine).check(quantity).error);
  }
} // namespace

// Measured: 2.13 in space (8 → 16 elements at Δt/2; coarse levels, so pre-asymptotic) and 1.09 in
// time (Δt × 4 → × 2 on 16 elements).
TEST(Verification, ConvergenceOrdersOfTerzaghi)
{
  const std::string pressure = "pressure L2 error / (sigma0 sqrt(V))";
  EXPECT_NEAR(observed_order("terzaghi", pressure, {1, 0.5, ""}, {2, 0.5, ""}), 2.0, 0.4) << "in space";
  EXPECT_NEAR(observed_order("terzaghi", pressure, {2, 4, ""}, {2, 2, ""}), 1.0, 0.2) << "in time";
}

TEST(Verification, UnknownSceneIsReportedByName)
{
  try
    {
      verify("cryer");
      FAIL();
    }
  catch (const std::exception &e)
    {
      EXPECT_STREQ(e.what(), "unknown verification scene 'cryer' (known: terzaghi, mow, mandel, free-growth, confined-growth, unconfined)");
    }
}

TEST(Verification, ResultFileHoldsEveryOutputTime)
{
  VerificationOptions o;
  o.output_directory = testing::TempDir();
  verify("free-growth", o);
  dealii::HDF5::File file(o.output_directory + "/free-growth.h5", dealii::HDF5::File::FileAccessMode::open);
  // 10 growth steps after the set-up step, then 8 relaxation steps: 19 output times.
  const auto last = file.open_group("steps").open_group("000018");
  EXPECT_DOUBLE_EQ(last.get_attribute<double>("time_s"), 19.0);
  for (const double theta : last.open_dataset("growth_stretch").read<std::vector<double>>())
    EXPECT_NEAR(theta, 1.1, 1e-14);
  EXPECT_EQ(std::ifstream(o.output_directory + "/free-growth-0018.vtu").good(), true);
}
