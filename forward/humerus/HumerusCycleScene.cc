// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/humerus/HumerusCycleScene.h"

#include "forward/Constraints.h"
#include "forward/ParameterFile.h"
#include "forward/geometry/AbaqusMesh.h"
#include "forward/geometry/IdealisedHumerusMesh.h"

#include <cmath>
#include <limits>

namespace jointcal
{
  using namespace dealii;

  void HumerusCycleParameters::validate() const
  {
    require_positive("Humerus/Grid scale", grid_scale);
    if (cycles == 0)
      throw InputError("parameter 'Humerus/Cycles' = 0 must be at least 1");
    require_positive("Humerus/Load end [s]", load_end_s);
    require_positive("Humerus/Time step [s]", time_step_s);
    loading.validate();
  }

  HumerusCycleScene::HumerusCycleScene(const HumerusCycleParameters &p) : p_(p) { p_.validate(); }

  void HumerusCycleScene::make_mesh(Triangulation<3> &tria) const
  {
    if (p_.mesh.empty())
      {
        IdealisedHumerusGeometry g;
        g.medial_bump = 0.35;
        make_idealised_humerus(tria, g);
      }
    else
      {
        read_abaqus_mesh(p_.mesh, p_.grid_scale, tria);
        // Boundary parts by position: the flat proximal cut, the shaft (z < 0) and the head (z ≥ 0).
        double z_min = std::numeric_limits<double>::max();
        for (const auto &v : tria.get_vertices())
          z_min = std::min(z_min, v[2]);
        const double tolerance = 1e-3 * p_.grid_scale;
        for (const auto &cell : tria.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              {
                bool flat = true;
                for (const unsigned int v : face->vertex_indices())
                  flat = flat && std::abs(face->vertex(v)[2] - z_min) < tolerance;
                face->set_boundary_id(flat ? humerus_boundary::bottom
                                           : (face->center()[2] < 0 ? humerus_boundary::shaft : humerus_boundary::head));
              }
      }
    // A grown shape: the same mesh and parts, its vertices moved.
    if (p_.vertices.empty())
      return;
    if (p_.vertices.size() != tria.n_vertices())
      throw InputError("humerus: " + std::to_string(p_.vertices.size()) + " moved vertices for a mesh of " +
                       std::to_string(tria.n_vertices()));
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        cell->vertex(v) = p_.vertices[cell->vertex_index(v)];
  }

  std::pair<Point<3>, Point<3>> HumerusCycleScene::support_vertices(const Triangulation<3> &tria) const
  {
    const double offset = (p_.mesh.empty() ? 2.5 : p_.grid_scale) * p_.support_offset_um;
    Point<3> centre, anti_rotation;
    double nearest = std::numeric_limits<double>::max(), best_ratio = std::numeric_limits<double>::max();
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && face->boundary_id() == humerus_boundary::bottom)
          for (const unsigned int v : face->vertex_indices())
            {
              const Point<3> &x = face->vertex(v);
              const double r = std::hypot(x[0], x[1]);
              if (r < nearest)
                nearest = r, centre = x;
              if (r >= offset && x[1] > 0 && std::abs(x[0]) / x[1] < best_ratio)
                best_ratio = std::abs(x[0]) / x[1], anti_rotation = x;
            }
    if (best_ratio == std::numeric_limits<double>::max())
      throw InputError("humerus mesh: no bottom vertex with y > 0 at least " + std::to_string(offset) +
                       " um from the axis for the anti-rotation support");
    return {centre, anti_rotation};
  }

  void HumerusCycleScene::constrain(const DoFHandler<3> &dof, double, AffineConstraints<double> &c) const
  {
    constrain_component(dof, humerus_boundary::bottom, uz, 0.0, c);
    if (p_.supports == HumerusSupports::averaged)
      remove_mean_in_plane_motion(dof, humerus_boundary::bottom, c);
    else
      {
        const auto [centre, anti_rotation] = support_vertices(dof.get_triangulation());
        for (const unsigned int d : {ux, uy})
          c.add_line(vertex_dof(dof, centre, d));
        c.add_line(vertex_dof(dof, anti_rotation, ux));
      }
    if (p_.drainage != HumerusDrainage::bottom)
      {
        drain(dof, humerus_boundary::shaft, c);
        drain(dof, humerus_boundary::head, c);
      }
    if (p_.drainage != HumerusDrainage::shaft_and_head)
      drain(dof, humerus_boundary::bottom, c);
  }

  double HumerusCycleScene::intensity(const double t) const
  {
    const double phase = 2 * M_PI * p_.cycles * t / p_.load_end_s;
    return p_.loading.q_min_kPa + (p_.loading.q_max_kPa - p_.loading.q_min_kPa) * (1 + std::cos(phase)) / 2;
  }

  Tensor<1, 3> HumerusCycleScene::patch_centre(const ContactPatch &patch, const double t) const
  {
    auto direction = [](double polar_deg, double azimuth_deg) {
      const double f = polar_deg * M_PI / 180, q = azimuth_deg * M_PI / 180;
      return Tensor<1, 3>({std::sin(f) * std::cos(q), std::sin(f) * std::sin(q), std::cos(f)});
    };
    const Tensor<1, 3> a = direction(patch.polar_start_deg, patch.azimuth_start_deg),
                       b = direction(patch.polar_end_deg, patch.azimuth_end_deg);
    const double s_max = std::acos(std::max(-1.0, std::min(1.0, a * b)));
    if (s_max < 1e-12)
      return a;
    // Arc position s(t) = s_max (1 − sin(π(2Nt/T + ½)))/2: start → end → start once per cycle.
    const double s = s_max * (1 - std::sin(M_PI * (2.0 * p_.cycles * t / p_.load_end_s + 0.5))) / 2;
    return (std::sin(s_max - s) * a + std::sin(s) * b) / std::sin(s_max); // along the great circle
  }

  Tensor<1, 3> HumerusCycleScene::traction(const Point<3> &X, const Tensor<1, 3> &N, types::boundary_id,
                                           const double t) const
  {
    if (t > p_.load_end_s * (1 + 1e-12))
      return {};
    const double norm = X.norm();
    if (norm == 0)
      return {};
    // The patch profiles cos(π d/(2ρ)), d the great-circle distance to the centre.
    const auto profile = [&](const ContactPatch &patch) {
      const double d = std::acos(std::max(-1.0, std::min(1.0, patch_centre(patch, t) * X / norm)));
      return d <= patch.angular_radius ? std::cos(M_PI * d / (2 * patch.angular_radius)) : 0.0;
    };
    const double g = profile(p_.loading.radius_patch) + p_.loading.ulna_intensity_ratio * profile(p_.loading.ulna_patch);
    Tensor<1, 3> T = intensity(t) * g * N; // T* = q (g_r + ρ_u g_u) N, compressive for q < 0
    T[2] += tendon_traction(t) * tendon_profile(X);
    return T;
  }

  double HumerusCycleScene::tendon_traction(const double t) const
  {
    return p_.loading.tendon.peak_kPa * (1 - std::cos(2 * M_PI * p_.cycles * t / p_.load_end_s)) / 2;
  }

  double HumerusCycleScene::tendon_profile(const Point<3> &X) const
  {
    const TractionPatch &patch = p_.loading.tendon;
    if (patch.peak_kPa == 0)
      return 0;
    const double azimuth = std::atan2(X[1], X[0]), centre = patch.azimuth_deg * M_PI / 180;
    const double turn = std::remainder(azimuth - centre, 2 * M_PI); // in [−π, π]
    const double d = std::hypot(turn / patch.angular_radius, (X[2] - patch.height_um) / patch.half_height_um);
    return d < 1 ? std::cos(M_PI * d / 2) : 0.0;
  }

  double HumerusCycleScene::end_time() const { return p_.load_end_s + p_.unload_steps * p_.time_step_s; }

  std::vector<double> HumerusCycleScene::output_times() const
  {
    std::vector<double> t; // every step: the tracked pressures are histories
    const unsigned int loading = unsigned(std::lround(p_.load_end_s / p_.time_step_s));
    for (unsigned int k = 1; k <= loading + p_.unload_steps; ++k)
      t.push_back(k <= loading ? p_.load_end_s * k / loading : p_.load_end_s + (k - loading) * p_.time_step_s);
    return t;
  }

  bool HumerusCycleScene::growth_active(const double t_begin, const double t_end) const
  {
    return t_begin > 0.5 * p_.time_step_s && t_end <= p_.load_end_s * (1 + 1e-12);
  }
} // namespace jointcal
