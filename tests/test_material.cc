// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Constitutive laws and growth laws at single material points.
#include "forward/BiphasicMaterial.h"
#include "forward/BiphasicSolver.h"
#include "forward/GrowthLaw.h"
#include "forward/verification/UniformGrowthScene.h"

#include <gtest/gtest.h>

using namespace jointcal;
using dealii::Tensor;

namespace
{
  const BiphasicMaterial paper_material{MaterialParameters{}, GrowthParameters{}};
}

TEST(Material, VolumetricStressVanishesAtTheReferenceAndHasSlopeLambda)
{
  EXPECT_EQ(paper_material.volumetric_stress(1.0, 0.0), 0.0);
  EXPECT_NEAR(paper_material.volumetric_stress_derivative(1.0), 1.0e5, 1e-9);
  // f(Je) = λ(1 − n0)² [Je/(1 − n0) − Je/(Je − n0)] evaluated directly at Je = 0.9
  const double n0 = 0.17, Je = 0.9, direct = 1e5 * (1 - n0) * (1 - n0) * (Je / (1 - n0) - Je / (Je - n0));
  EXPECT_NEAR(paper_material.volumetric_stress(Je, Je - 1.0), direct, 1e-9 * std::abs(direct));
}

TEST(Material, SmallStrainLimitIsLinearElasticity)
{
  Tensor<2, 3> H;
  H[0][0] = 1e-7;
  H[0][1] = 2e-7;
  H[1][0] = -0.5e-7;
  H[2][2] = -3e-7;
  const StressState s = paper_material.stress(Kinematics(H, 1.0), 0.0);
  const Tensor<2, 3> eps = 0.5 * (H + dealii::transpose(H));
  const Tensor<2, 3> linear = 2 * 2e3 * eps + 1e5 * dealii::trace(eps) * Tensor<2, 3>(dealii::unit_symmetric_tensor<3>());
  EXPECT_LT((s.tau - linear).norm(), 1e-5 * linear.norm()); // second-order terms ~ strain
}

TEST(Material, PermeabilityFollowsElasticJacobian)
{
  const MaterialParameters m;
  EXPECT_DOUBLE_EQ(paper_material.permeability(1.0), m.initial_permeability / m.fluid_viscosity);
  EXPECT_NEAR(paper_material.permeability(0.17 + 0.5 * 0.83), 0.5 * m.hydraulic_permeability(), 1e-15);
  EXPECT_FALSE(paper_material.admissible(0.17));
  EXPECT_TRUE(paper_material.admissible(0.1701));
}

TEST(Material, GrowthWeightDependsOnConvention)
{
  GrowthParameters paper;
  paper.consistent_volume = false;
  EXPECT_NEAR(paper_material.growth_weight(1.1), 1.331, 1e-12);
  EXPECT_EQ(BiphasicMaterial(MaterialParameters{}, paper).growth_weight(1.1), 1.0);
}

TEST(GrowthLaw, OnlyCompressionGrowsTissue)
{
  GrowthParameters g;
  g.law = GrowthLawKind::pressure;
  g.biological_rate = 2e-5;
  g.mechanical_rate = 1e-5;
  const GrowthLaw law = make_growth_law(g);
  EXPECT_DOUBLE_EQ(law.rate({10.0, 0, 0, 0.01, 1, {}}), 2e-5 + 1e-4);
  EXPECT_DOUBLE_EQ(law.rate({-10.0, 0, 0, 0.01, 1, {}}), 2e-5);
  g.law = GrowthLawKind::constant;
  EXPECT_DOUBLE_EQ(make_growth_law(g).rate({10.0, 0, 0, 0.01, 1, {}}), 2e-5);
  g.law = GrowthLawKind::none;
  EXPECT_FALSE(make_growth_law(g).grows());
}

TEST(GrowthLaw, SeepageDivergenceIsTheRateOfSolidCompression)
{
  GrowthParameters g;
  g.law = GrowthLawKind::seepage_divergence;
  g.biological_rate = 0;
  g.mechanical_rate = 2.0;
  const GrowthLaw law = make_growth_law(g);
  // Je falls from 1 to 0.99 in 0.1 s: div w = −ln(0.99)/0.1 = 0.1005 1/s.
  EXPECT_NEAR(law.stimulus({0, -0.01, 0.0, 0.1, 1, {}}), -std::log(0.99) / 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(law.rate({0, 0.01, 0.0, 0.1, 1, {}}), 0.0); // expansion does not grow
}

TEST(GrowthLaw, MechanicalExponentActsOnTheStimulusOverItsReference)
{
  // ϑ̇ = k_b + k_m Ξ_ref ⟨Ξ/Ξ_ref⟩^γ: with Ξ_ref = 10 kPa, p = 20 kPa gives 10 × 2² = 40 kPa at
  // γ = 2 and 10 × √2 at γ = ½; γ = 1 is k_m⟨p⟩ whatever Ξ_ref; tension grows nothing.
  GrowthParameters g;
  g.law = GrowthLawKind::pressure;
  g.biological_rate = 2e-5;
  g.mechanical_rate = 1e-5;
  g.stimulus_reference = 10;
  g.mechanical_exponent = 2;
  EXPECT_DOUBLE_EQ(make_growth_law(g).stimulus({20.0, 0, 0, 0.01, 1, {}}), 40.0);
  EXPECT_DOUBLE_EQ(make_growth_law(g).rate({20.0, 0, 0, 0.01, 1, {}}), 2e-5 + 1e-5 * 40.0);
  EXPECT_EQ(make_growth_law(g).stimulus({-20.0, 0, 0, 0.01, 1, {}}), 0.0);
  g.mechanical_exponent = 0.5;
  EXPECT_DOUBLE_EQ(make_growth_law(g).stimulus({20.0, 0, 0, 0.01, 1, {}}), 10 * std::sqrt(2.0));
  g.mechanical_exponent = 1;
  EXPECT_EQ(make_growth_law(g).stimulus({20.0, 0, 0, 0.01, 1, {}}), 20.0);
}

TEST(GrowthLaw, BiologicalProfileIsACubicAlongTheProximoDistalAxis)
{
  // b(χ) = c0 + c1 χ + c2 χ² + c3 χ³ with χ = (z + L − R)/L, L = 1250 µm and R = 250 µm: χ = 0 at the
  // proximal cut z = −1000 µm, ½ at z = −375 µm, 1 at the apex z = 250 µm. With the coefficients of
  // the paper's code (0.14, −0.87, 4.40, −2.66): b = 0.14, 0.4725 and 1.01 there.
  GrowthParameters g;
  g.law = GrowthLawKind::constant;
  g.biological_rate = 2e-5;
  g.biological_profile = {{0.14, -0.87, 4.40, -2.66}};
  EXPECT_NEAR(g.biological_profile_at(-1000), 0.14, 1e-15);
  EXPECT_NEAR(g.biological_profile_at(-375), 0.14 - 0.435 + 1.1 - 0.3325, 1e-15);
  EXPECT_NEAR(g.biological_profile_at(250), 1.01, 1e-14);
  const GrowthLaw law = make_growth_law(g);
  EXPECT_NEAR(law.biological_factor({30, -40, -375}), 0.4725, 1e-15); // of z alone
  EXPECT_NEAR(law.rate({0, 0, 0, 0.01, law.biological_factor({0, 0, -375}), {}}), 2e-5 * 0.4725, 1e-20);
  g.biological_profile = {{1, 0, 0, 0}}; // the paper's flat density
  EXPECT_EQ(make_growth_law(g).biological_factor({0, 0, -375}), 1.0);
}

TEST(GrowthLaw, BiologicalFieldIsExactAtItsSamplesAndAWeightedMeanBetween)
{
  // Samples on a grid of spacing h = 100 µm. A constant field is that constant everywhere; at a
  // sample the field is the sample's value; between samples a linear density b = 1 + z/1000 µm is
  // met within √3 h |∇b| (the 8 nearest samples lie within the enclosing cube's diagonal).
  const double h = 100;
  std::vector<dealii::Point<3>> grid;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        grid.emplace_back(h * i, h * j, h * k);
  const std::vector<double> two(grid.size(), 2.0);
  std::vector<double> linear;
  for (const auto &X : grid)
    linear.push_back(1 + X[2] / 1000);
  const BiologicalField constant(grid, two, "constant"), sloped(grid, linear, "linear");
  const std::vector<dealii::Point<3>> between = {{150, 150, 150}, {37, 212, 81}, {299, 3, 250}, {120, 180, 299}};
  for (const auto &X : between)
    {
      EXPECT_NEAR(constant.at(X), 2.0, 1e-15);
      EXPECT_NEAR(sloped.at(X), 1 + X[2] / 1000, std::sqrt(3.0) * h / 1000);
      EXPECT_GE(sloped.at(X), 1.0); // a weighted mean: within the samples' range
      EXPECT_LE(sloped.at(X), 1.3);
    }
  EXPECT_EQ(sloped.at(grid[7]), linear[7]);
  // At the centre of a cell its 8 corners are the nearest, at equal distance: their plain mean.
  EXPECT_NEAR(sloped.at({150, 150, 150}), 1.15, 1e-15);
  // b(X) of the growth law: the field's in place of the profile.
  GrowthParameters g;
  g.law = GrowthLawKind::constant;
  g.field = std::make_shared<const BiologicalField>(sloped);
  EXPECT_EQ(make_growth_law(g).biological_factor(grid[7]), linear[7]);
}

TEST(GrowthLaw, ConfinedGrowthPastTheCompactionPointStopsWithAClearMessage)
{
  // Confined growth has a solution only while ϑ < n0S^(−1/3) = 1.805; ask for ϑ = 2.
  GrowthParameters g;
  g.law = GrowthLawKind::constant;
  g.biological_rate = 0.1;
  const UniformGrowthScene scene(true, 1, 1.0, 10);
  SolverParameters s;
  s.adaptive_time_step = false;
  s.max_cutbacks = 3;
  BiphasicSolver<3> solver(scene, MaterialParameters{}, g, s);
  try
    {
      solver.run();
      FAIL() << "growth past the compaction point must not converge";
    }
  catch (const SolverFailure &e)
    {
      EXPECT_EQ(std::string(e.what()).rfind("Newton failed at t = 9.", 0), 0u) << e.what();
    }
  // Every committed state stayed admissible.
  for (const auto &h : solver.history())
    EXPECT_GT(h.Je, 0.17);
}

TEST(GrowthLaw, StretchAndTensionAreHandComputedPointValues)
{
  // b_e − I of F_e = diag(0.9, 1, 1), and of R diag(1.1, 1, 0.95) with R a turn of 30° about z.
  dealii::Tensor<2, 3> squeezed, pulled, R, D;
  squeezed[0][0] = 0.81 - 1;
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  R[0][0] = c, R[0][1] = -s, R[1][0] = s, R[1][1] = c, R[2][2] = 1;
  D[0][0] = 1.1, D[1][1] = 1, D[2][2] = 0.95;
  const dealii::Tensor<2, 3> F = R * D;
  pulled = F * dealii::transpose(F) - dealii::Tensor<2, 3>(dealii::unit_symmetric_tensor<3>());
  const GrowthPointState a{0, 0, 0, 0.01, 1, squeezed}, b{0, 0, 0, 0.01, 1, pulled};
  GrowthParameters g;
  g.biological_rate = 2e-5, g.mechanical_rate = 1e-3; // [1/s]
  // Stretch (paper eq. 11, compression positive): 1 − √((0.81 + 1 + 1)/3) and 1 − √((1.21 + 1 + 0.9025)/3).
  g.law = GrowthLawKind::stretch;
  EXPECT_NEAR(stretch_compression(a), 0.032184590602801655, 1e-15); // python: 1 - math.sqrt(2.81 / 3)
  EXPECT_NEAR(stretch_compression(b), -0.018577439373168136, 1e-14);
  EXPECT_NEAR(make_growth_law(g).rate(a), 2e-5 + 1e-3 * 0.032184590602801655, 1e-18);
  EXPECT_EQ(make_growth_law(g).rate(b), 2e-5); // expansion grows nothing
  // Tension: the largest principal Green–Lagrange strain, ½(1.21 − 1) = 0.105 whatever the turn;
  // a uniaxial squeeze has none.
  g.law = GrowthLawKind::tension;
  EXPECT_NEAR(tension(b), 0.105, 1e-14);
  EXPECT_NEAR(make_growth_law(g).rate(b), 2e-5 + 1e-3 * 0.105, 1e-17);
  EXPECT_EQ(make_growth_law(g).stimulus(a), 0.0);
  GrowthParameters tensile;
  tensile.law = GrowthLawKind::tension;
  EXPECT_TRUE(tensile.mechanical());
}
