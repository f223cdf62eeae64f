// The humerus scene on the paper's coarse 17-dpa mesh: the Abaqus reader (and its message for the
// malformed published fine mesh), the boundary parts and supports of MODEL.md, and, as an exact
// solution, unloaded biological growth: with statically determinate supports it is stress-free,
// a uniform dilation about the fixed bottom vertex plus the small rigid rotation the anti-rotation
// support allows.
#include "forward/ParameterFile.h"
#include "forward/geometry/AbaqusMesh.h"
#include "forward/humerus/GrownEquilibrium.h"
#include "forward/humerus/HumerusCycle.h"

#include <gtest/gtest.h>

#include <deal.II/grid/tria.h>

using namespace jointcal;

namespace
{
  const std::string humerus = JOINTCAL_SHARED_DATA "/humerus/";

  HumerusCycleParameters coarse_mesh()
  {
    HumerusCycleParameters p;
    p.mesh = humerus + "humerus_mesh_17dpa_coarse.inp";
    return p;
  }

  // Largest distance of a surface's displacement from the stress-free growth x = X0 + ϑ R_z(ω)(X − X0)
  // (the angle ω from u_x = 0 at the anti-rotation vertex), and the largest exact displacement.
  std::pair<double, double> distance_from_dilation(const HumerusCycleParameters &p, const SurfaceSample &surface,
                                                   const double growth)
  {
    dealii::Triangulation<3> tria;
    const HumerusCycleScene scene(p);
    scene.make_mesh(tria);
    const auto [X0, A] = scene.support_vertices(tria);
    const double ax = A[0] - X0[0], ay = A[1] - X0[1], alpha = std::atan2(ay, ax);
    const double omega = std::acos(ax / ((1 + growth) * std::hypot(ax, ay))) - alpha;
    const double c = (1 + growth) * std::cos(omega), sn = (1 + growth) * std::sin(omega);
    double worst = 0, largest = 0;
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      {
        const dealii::Tensor<1, 3> d = surface.points[i] - X0;
        const dealii::Tensor<1, 3> exact({c * d[0] - sn * d[1] - d[0], sn * d[0] + c * d[1] - d[1], growth * d[2]});
        worst = std::max(worst, (surface.displacement[i] - exact).norm());
        largest = std::max(largest, exact.norm());
      }
    return {worst, largest};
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
  EXPECT_NE(anti_rotation[0], 0.0); // MODEL.md: no bottom vertex lies exactly on x = 0 off the axis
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
  HumerusCycleParameters p = coarse_mesh();
  p.q_max_kPa = p.q_min_kPa = 0;
  p.load_end_s = 0.05; // 5 steps, 4 of them growing, then one no-load step
  MaterialParameters m;
  GrowthParameters g;
  g.law = "constant";
  g.biological_rate = 1e-2; // ϑ − 1 = 4 × 0.01 s × 1e-2 /s = 4e-4
  SolverParameters s;
  s.adaptive_time_step = false;
  s.reuse_factorisation = true;
  const HumerusCycleResult r = run_humerus_cycle(p, m, g, s);
  const double growth = 4e-4;
  for (const double theta : r.theta)
    EXPECT_NEAR(theta - 1, growth, 1e-15);
  const auto [worst, largest] = distance_from_dilation(p, r.surface, growth);
  // Newton stops at 1e-10 of the residual scale: measured 1.0e-9 of the largest displacement.
  EXPECT_LT(worst, 1e-8 * largest) << "largest displacement " << largest << " um";
  // Stress-free: no pore pressure (a support that constrained the dilation would give p of order
  // λ(ϑ − 1) = 40 kPa).
  for (const auto &history : r.tracked_pressure)
    EXPECT_LT(std::abs(history.back()), 1e-6 * m.lame_lambda * growth);
}

// Fidelity level (b) with a uniform growth increment: the grown equilibrium is the same stress-free
// dilation, here at finite strain (ϑ = 1.1), reached in one step of the imposed ϑ.
TEST(Humerus, GrownEquilibriumOfUniformGrowthIsTheExactFiniteDilation)
{
  const HumerusCycleParameters p = coarse_mesh();
  GrowthParameters g;
  SolverParameters s;
  s.reuse_factorisation = true;
  const std::vector<double> increment(512 * 27, 1e-4); // Δϑ per cycle at each of 27 points of 512 cells
  const GrownEquilibriumResult r = grown_equilibrium(p, MaterialParameters{}, g, s, increment, 1000);
  EXPECT_NEAR(r.max_theta, 1.1, 1e-12);
  EXPECT_EQ(r.halvings, 0u);
  const auto [worst, largest] = distance_from_dilation(p, r.surface, 0.1);
  EXPECT_GT(largest, 100.0); // um: ϑ − 1 = 0.1 over ≈ 1270 um
  EXPECT_LT(worst, 1e-8 * largest) << "largest displacement " << largest << " um";
}
