// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The humerus scene on the paper's coarse 17-dpa mesh: the Abaqus reader (and its message for the
// malformed published fine mesh), the boundary parts and supports of docs/model.md (M24), and, as an exact
// solution, unloaded biological growth: with statically determinate supports it is stress-free, a
// uniform dilation about the bottom face's centroid (averaged supports) or about the fixed bottom
// vertex plus the small rigid rotation the anti-rotation vertex allows (pinned supports). Under
// the cycle's load the averaged supports spread the patches' lateral reaction over the bottom face.
#include "forward/ParameterFile.h"
#include "forward/geometry/AbaqusMesh.h"
#include "forward/humerus/GrownEquilibrium.h"
#include "forward/humerus/HumerusCycle.h"
#include "tests/ExactDilation.h"

#include <gtest/gtest.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/tria.h>

using namespace jointcal;

namespace
{
  const std::string humerus = JOINTCAL_DATA "/humerus/";

  HumerusCycleParameters coarse_mesh()
  {
    HumerusCycleParameters p;
    p.mesh = humerus + "humerus_mesh_17dpa_coarse.inp";
    return p;
  }

} // namespace

TEST(Humerus, ReadsTheCoarseMeshAndFindsItsParts)
{
  dealii::Triangulation<3> tria;
  const HumerusCycleScene scene(coarse_mesh());
  scene.make_mesh(tria);
  EXPECT_EQ(tria.n_vertices(), 645u);
  EXPECT_EQ(tria.n_active_cells(), 512u);
  unsigned int faces[3] = {0, 0, 0};
  for (const auto &cell : tria.active_cell_iterators())
    for (const auto &face : cell->face_iterators())
      if (face->at_boundary())
        ++faces[face->boundary_id()];
  EXPECT_EQ(faces[humerus_boundary::bottom], 48u); // data/README.md
  EXPECT_EQ(faces[0] + faces[1] + faces[2], 224u); // 896 quads / 4 in the published surface
  EXPECT_GT(faces[humerus_boundary::head], 0u);
  const auto [centre, anti_rotation] = scene.support_vertices(tria);
  EXPECT_NEAR(centre.distance(dealii::Point<3>(0, 0, -1000)), 0.0, 1e-9); // (0, 0, −400) × 2.5
  EXPECT_GT(anti_rotation[1], 0.0);
  EXPECT_GE(std::hypot(anti_rotation[0], anti_rotation[1]), 50.0);
  EXPECT_NE(anti_rotation[0], 0.0); // docs/model.md (M24): no bottom vertex lies exactly on x = 0 off the axis
}

TEST(Humerus, MalformedPublishedFineMeshStopsAtItsLine)
{
  dealii::Triangulation<3> tria;
  const std::string file = humerus + "humerus_mesh_17dpa_fine_as_published.inp";
  try
    {
      read_abaqus_mesh(file, 2.5, tria);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), file + ":148: a node line must be 'id, x, y, z' (got '147                .0,"
                                              "               .0,            -400.')");
    }
  dealii::Triangulation<3> repaired;
  const AbaqusMeshInfo info = read_abaqus_mesh(humerus + "humerus_mesh_17dpa_fine_repaired.inp", 2.5, repaired);
  EXPECT_EQ(info.nodes, 4589u);
  EXPECT_EQ(info.elements, 4096u);
}

TEST(Humerus, UnloadedBiologicalGrowthIsAStressFreeDilation)
{
  for (const HumerusSupports supports : {HumerusSupports::averaged, HumerusSupports::pinned})
    {
      HumerusCycleParameters p = coarse_mesh();
      p.supports = supports;
      p.loading.q_max_kPa = p.loading.q_min_kPa = 0;
      p.load_end_s = 0.05; // 5 steps, 4 of them growing, then one no-load step
      MaterialParameters m;
      GrowthParameters g;
      g.law = GrowthLawKind::constant;
      g.biological_rate = 1e-2; // ϑ − 1 = 4 × 0.01 s × 1e-2 /s = 4e-4
      SolverParameters s;
      s.adaptive_time_step = false;
      s.reuse_factorisation = true;
      s.residual_tolerance = 1e-13; // the exactness checked here is that of Newton's stopping rule
      const HumerusCycleResult r = run_humerus_cycle(p, m, g, s);
      const double growth = 4e-4;
      for (const double theta : r.theta)
        EXPECT_NEAR(theta - 1, growth, 1e-15);
      const auto [worst, largest] = exact::distance_from_dilation(p, r.surface, growth);
      std::printf("%s: distance from the dilation %.2g of the largest displacement\n", word(humerus_supports(), supports).c_str(),
                  worst / largest);
      // Newton stops at 1e-13 of the residual scale (the λ-sized terms), which meets this bound with
      // room (the distance is printed above); the default 1e-10 would not.
      EXPECT_LT(worst, 1e-11 * largest) << word(humerus_supports(), supports) << ": largest displacement " << largest << " um";
      // Stress-free: no pore pressure (a support that constrained the dilation would give p of order
      // λ(ϑ − 1) = 40 kPa).
      for (const auto &history : r.tracked_pressure)
        EXPECT_LT(std::abs(history.back()), 1e-6 * m.lame_lambda * growth) << word(humerus_supports(), supports);
    }
}

namespace
{
  // Biological growth at k_b = 1e-2 1/s with the paper's code's chondrocyte-density profile b(χ)
  // (0.14, −0.87, 4.40, −2.66).
  GrowthParameters profiled_growth()
  {
    GrowthParameters g;
    g.law = GrowthLawKind::constant;
    g.biological_rate = 1e-2;
    g.biological_profile = {{0.14, -0.87, 4.40, -2.66}};
    return g;
  }

  // The coarse humerus unloaded, 4 growing steps of 0.01 s.
  HumerusCycleResult unloaded_growth(const GrowthParameters &g)
  {
    HumerusCycleParameters p = coarse_mesh();
    p.loading.q_max_kPa = p.loading.q_min_kPa = 0;
    p.load_end_s = 0.05;
    SolverParameters s;
    s.adaptive_time_step = false;
    s.reuse_factorisation = true;
    return run_humerus_cycle(p, MaterialParameters{}, g, s);
  }
} // namespace

TEST(Humerus, BiologicalProfileGrowsEachPointByItsShare)
{
  // Every quadrature point grows ϑ − 1 = 4 × 0.01 s × k_b × b(χ(z)) at its reference height z, to round-off.
  const GrowthParameters g = profiled_growth();
  const HumerusCycleResult r = unloaded_growth(g);
  ASSERT_EQ(r.theta.size(), r.quadrature_points.size());
  double lowest = 1, highest = 0;
  for (std::size_t q = 0; q < r.theta.size(); ++q)
    {
      const double b = g.biological_profile_at(r.quadrature_points[q][2]);
      EXPECT_NEAR(r.theta[q] - 1, 4 * 0.01 * 1e-2 * b, 1e-15) << "point " << q;
      lowest = std::min(lowest, b), highest = std::max(highest, b);
    }
  // The mesh spans the joint: b from near its least (0.094 at χ = 0.11) to near the apex's 1.01.
  EXPECT_LT(lowest, 0.2);
  EXPECT_GT(highest, 0.9);
}

TEST(Humerus, BiologicalFieldSampledFromTheProfileGrowsAsTheProfile)
{
  // The same profile given as a field: b(χ(z)) sampled on a grid of spacing h = 50 µm over the
  // mesh. Every point grows as under the profile within the field's bound √3 h max|db/dz| per unit
  // of 4 × 0.01 s × k_b (max|b'(χ)|/L = 1.556/1250 µm at χ = 0.551: b within 0.108); a field that
  // swapped its axes or weighed the wrong samples would miss it by up to b's range, 0.9.
  const GrowthParameters g = profiled_growth();
  const HumerusCycleResult profile = unloaded_growth(g);
  dealii::Point<3> low = profile.quadrature_points.front(), high = low;
  for (const auto &X : profile.quadrature_points)
    for (unsigned int d = 0; d < 3; ++d)
      low[d] = std::min(low[d], X[d]), high[d] = std::max(high[d], X[d]);
  const double h = 50;
  std::vector<dealii::Point<3>> samples;
  std::vector<double> b;
  for (double x = low[0] - h; x <= high[0] + 2 * h; x += h)
    for (double y = low[1] - h; y <= high[1] + 2 * h; y += h)
      for (double z = low[2] - h; z <= high[2] + 2 * h; z += h)
        samples.emplace_back(x, y, z), b.push_back(std::max(g.biological_profile_at(z), 0.0));
  GrowthParameters sampled = g;
  sampled.biological_profile = {{1, 0, 0, 0}};
  sampled.field = std::make_shared<const BiologicalField>(samples, b, "the profile on a grid");
  const HumerusCycleResult field = unloaded_growth(sampled);
  ASSERT_EQ(field.theta.size(), profile.theta.size());
  const double bound = std::sqrt(3.0) * h * 1.556 / 1250, unit = 4 * 0.01 * 1e-2;
  double worst = 0;
  for (std::size_t q = 0; q < field.theta.size(); ++q)
    worst = std::max(worst, std::abs(field.theta[q] - profile.theta[q]) / unit);
  std::printf("largest difference in b: %.3g (bound %.3g)\n", worst, bound);
  EXPECT_LT(worst, bound);
}

// The cycle's load on both supports, at a coarse time step (Δt = 0.05 s, 21 steps). Pinned, the
// patches' net lateral load goes through the bottom vertex on the axis: the stimulus ∫⟨p⟩dt at the
// quadrature points of the cells around it is singular, several times the largest cell mean of
// the mesh (docs/model.md (M24): 29 against 5.4 kPa·s at Δt = 0.01 s). Averaged, the reaction is a uniform
// traction on the bottom face, and no bottom-cell point exceeds that largest cell mean by much.
// Measured: 1.37 (averaged; 4.76 against 3.47 kPa·s) and 5.4 (pinned; 28.0 against 5.21 kPa·s);
// the bounds 1.5 and 3 lie between the two with a margin of a tenth and of a half.
TEST(Humerus, AveragedSupportsSpreadTheLateralReaction)
{
  double ratio[2] = {0, 0};
  for (const HumerusSupports supports : {HumerusSupports::averaged, HumerusSupports::pinned})
    {
      HumerusCycleParameters p = coarse_mesh();
      p.supports = supports;
      p.time_step_s = 0.05;
      GrowthParameters g;
      g.law = GrowthLawKind::pressure;
      SolverParameters s;
      s.adaptive_time_step = false;
      s.reuse_factorisation = true;
      s.time_step = p.time_step_s;
      const HumerusCycleResult r = run_humerus_cycle(p, MaterialParameters{}, g, s);
      dealii::Triangulation<3> tria;
      HumerusCycleScene(p).make_mesh(tria);
      const unsigned int n = unsigned(r.stimulus_integral.size() / tria.n_active_cells());
      double bottom_largest = 0;
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && face->boundary_id() == humerus_boundary::bottom)
            for (unsigned int q = 0; q < n; ++q)
              bottom_largest = std::max(bottom_largest, r.stimulus_integral[cell->active_cell_index() * n + q]);
      const StimulusPeak peak = stimulus_peak(r, n);
      ratio[supports == HumerusSupports::pinned] = bottom_largest / peak.cell_mean;
      std::printf("%s: largest integral of <p> dt %.3g kPa s at (%.0f, %.0f, %.0f) um, in the bottom cells %.3g, largest "
                  "cell mean %.3g kPa s\n",
                  word(humerus_supports(), supports).c_str(), peak.point_value, peak.point[0], peak.point[1], peak.point[2],
                  bottom_largest, peak.cell_mean);
    }
  EXPECT_LT(ratio[0], 1.5);
  EXPECT_GT(ratio[1], 3.0);
}

// Fidelity level (b) with a uniform growth increment: the grown equilibrium is the same stress-free
// dilation, here at finite strain (ϑ = 1.1), reached in one step of the imposed ϑ.
TEST(Humerus, GrownEquilibriumOfUniformGrowthIsTheExactFiniteDilation)
{
  const HumerusCycleParameters p = coarse_mesh();
  GrowthParameters g;
  SolverParameters s;
  s.reuse_factorisation = true;
  s.residual_tolerance = 1e-13;
  const std::vector<double> increment(512 * 27, 1e-4); // Δϑ per cycle at each of 27 points of 512 cells
  const GrownEquilibriumResult r = grown_equilibrium(p, MaterialParameters{}, g, s, increment, 1000);
  EXPECT_NEAR(r.max_theta, 1.1, 1e-12);
  EXPECT_EQ(r.halvings, 0u);
  const auto [worst, largest] = exact::distance_from_dilation(p, r.surface, 0.1);
  std::printf("distance from the finite dilation %.2g of the largest displacement\n", worst / largest);
  EXPECT_GT(largest, 100.0); // um: ϑ − 1 = 0.1 over ≈ 1270 um
  EXPECT_LT(worst, 1e-9 * largest) << "largest displacement " << largest << " um";
}

// The hypotheses' loads, at hand-computed points: a tendon pulling the distal shaft towards the
// forearm, T = τ_peak (1 − cos 2πt/T)/2 cos(π d/2) e_z, and the ulna patch pressing with ρ_u q(t).
TEST(Humerus, TendonPullsDistallyAndTheUlnaPatchPressesWithItsShare)
{
  HumerusCycleParameters p; // the idealised humerus, one cycle of T = 1 s
  p.loading.q_max_kPa = p.loading.q_min_kPa = 0;
  p.loading.tendon = {10, 270, -100, 0.5, 100};
  const HumerusCycleScene pulled(p);
  const auto at = [](double azimuth_deg, double z) {
    const double a = azimuth_deg * M_PI / 180;
    return dealii::Point<3>(250 * std::cos(a), 250 * std::sin(a), z);
  };
  const dealii::Tensor<1, 3> N({0, -1, 0});
  const dealii::Tensor<1, 3> centre = pulled.traction(at(270, -100), N, humerus_boundary::shaft, 0.5);
  EXPECT_NEAR(centre[2], 10, 1e-12); // peak flexion, at the centre
  EXPECT_NEAR(centre[0], 0, 1e-15);
  EXPECT_NEAR(centre[1], 0, 1e-15);
  // d = ½ (Δθ = ρ/2): cos(π/4); at a quarter cycle τ = τ_peak/2; beyond the patch and at t = 0: none.
  EXPECT_NEAR(pulled.traction(at(270 + 0.25 * 180 / M_PI, -100), N, humerus_boundary::shaft, 0.5)[2],
              10 * std::cos(M_PI / 4), 1e-12);
  EXPECT_NEAR(pulled.traction(at(270, -50), N, humerus_boundary::shaft, 0.25)[2], 5 * std::cos(M_PI / 4), 1e-12);
  EXPECT_EQ(pulled.traction(at(90, -100), N, humerus_boundary::shaft, 0.5)[2], 0.0);
  EXPECT_NEAR(pulled.traction(at(270, -100), N, humerus_boundary::shaft, 0.0)[2], 0.0, 1e-15);

  HumerusCycleParameters q; // a constant q = −10 kPa; the ulna patch at its start at t = 0
  q.loading.q_max_kPa = q.loading.q_min_kPa = -10;
  q.loading.ulna_intensity_ratio = 2;
  const HumerusCycleScene shared(q);
  const dealii::Tensor<1, 3> u = shared.patch_centre(q.loading.ulna_patch, 0);
  const dealii::Point<3> X(250 * u[0], 250 * u[1], 250 * u[2]);
  const dealii::Tensor<1, 3> normal = u;
  EXPECT_NEAR(shared.traction(X, normal, humerus_boundary::head, 0) * normal, -20, 1e-9);
}
