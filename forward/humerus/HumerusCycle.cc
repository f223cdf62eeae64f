// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/humerus/HumerusCycle.h"

#include "forward/Constraints.h"
#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"

#include <deal.II/base/quadrature.h>
#include <deal.II/base/timer.h>
#include <deal.II/fe/fe_values.h>

#include <array>
#include <cmath>
#include <limits>
#include <fstream>

namespace jointcal
{
  using namespace dealii;

  SurfaceSample sample_surface(const BiphasicSolver<3> &solver)
  {
    std::vector<Point<2>> lattice;
    for (unsigned int j = 0; j < 3; ++j)
      for (unsigned int i = 0; i < 3; ++i)
        lattice.emplace_back(0.5 * i, 0.5 * j);
    const Quadrature<2> nodes(lattice);
    FEFaceValues<3> fv(solver.fe(), nodes, update_values | update_quadrature_points);
    const FEValuesExtractors::Vector u(0);
    std::vector<Tensor<1, 3>> values(nodes.size());
    SurfaceSample s;
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            fv.reinit(cell, f);
            fv[u].get_function_values(solver.solution(), values);
            for (unsigned int q = 0; q < nodes.size(); ++q)
              {
                s.points.push_back(fv.quadrature_point(q));
                s.displacement.push_back(values[q]);
                s.part.push_back(cell->face(f)->boundary_id());
              }
          }
    return s;
  }

  std::vector<Quadrilateral> surface_quads(const SurfaceSample &s)
  {
    std::vector<Quadrilateral> quads;
    for (unsigned int f = 0; f < s.points.size() / 9; ++f)
      for (const unsigned int corner : {0u, 1u, 3u, 4u})
        {
          const unsigned int a = 9 * f + corner;
          quads.push_back({{a, a + 1, a + 4, a + 3}});
        }
    return quads;
  }

  void write_surface_vtk(const SurfaceSample &s, const std::string &file)
  {
    const std::size_t n = s.points.size();
    const std::vector<Quadrilateral> quads = surface_quads(s);
    write_text_atomically(file, [&](std::ostream &out) {
      out << "# vtk DataFile Version 4.2\njointcal humerus surface (reference positions, um)\nASCII\n"
             "DATASET UNSTRUCTURED_GRID\nPOINTS " << n << " float\n";
      out.precision(9);
      for (const auto &p : s.points)
        out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
      out << "CELLS " << quads.size() << ' ' << 5 * quads.size() << '\n';
      for (const auto &q : quads)
        out << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
      out << "CELL_TYPES " << quads.size() << '\n';
      for (std::size_t k = 0; k < quads.size(); ++k)
        out << "9\n";
      out << "POINT_DATA " << n << "\nFIELD FieldData 1\ndisplacement 3 " << n << " float\n";
      for (const auto &u : s.displacement)
        out << u[0] << ' ' << u[1] << ' ' << u[2] << '\n';
    });
  }

  StimulusPeak stimulus_peak(const HumerusCycleResult &r, const unsigned int n)
  {
    StimulusPeak peak;
    for (std::size_t cell = 0; cell * n < r.stimulus_integral.size(); ++cell)
      {
        double mean = 0;
        Point<3> centre;
        for (std::size_t k = cell * n; k < (cell + 1) * n; ++k)
          {
            mean += r.stimulus_integral[k] / n;
            centre += r.quadrature_points[k] / n;
            if (r.stimulus_integral[k] > peak.point_value)
              peak.point_value = r.stimulus_integral[k], peak.point = r.quadrature_points[k];
          }
        if (mean > peak.cell_mean)
          peak.cell_mean = mean, peak.cell_centre = centre;
      }
    return peak;
  }

  HumerusCycleResult run_humerus_cycle(const HumerusCycleParameters &p, const MaterialParameters &m,
                                       const GrowthParameters &g, const SolverParameters &sp,
                                       const std::function<void(const BiphasicSolver<3> &)> &at_end)
  {
    Timer timer;
    const HumerusCycleScene scene(p);
    BiphasicSolver<3> solver(scene, m, g, sp);
    HumerusCycleResult r;
    r.dofs = unsigned(solver.dof_handler().n_dofs());
    r.cells = solver.triangulation().n_active_cells();

    // Tracked points: the vertices nearest the cap centre (the origin) and the distal tip, and for
    // each patch the surface vertex nearest its start.
    double nearest_origin = std::numeric_limits<double>::max();
    Point<3> centre;
    for (const auto &v : solver.triangulation().get_vertices())
      if (v.norm() < nearest_origin)
        nearest_origin = v.norm(), centre = v;
    r.tracked_points.push_back(centre);
    Point<3> tip;
    for (const auto &v : solver.triangulation().get_vertices())
      if (v[2] > tip[2])
        tip = v;
    r.tracked_points.push_back(tip);
    for (const ContactPatch *patch : {&p.loading.radius_patch, &p.loading.ulna_patch})
      {
        const Tensor<1, 3> c = scene.patch_centre(*patch, 0.0);
        double best = -2;
        Point<3> nearest;
        for (const auto &cell : solver.triangulation().active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() && face->boundary_id() != humerus_boundary::bottom)
              for (const unsigned int v : face->vertex_indices())
                {
                  const Point<3> &x = face->vertex(v);
                  const double cosine = c * x / x.norm();
                  if (cosine > best)
                    best = cosine, nearest = x;
                }
        r.tracked_points.push_back(nearest);
      }
    std::vector<types::global_dof_index> pressure_dofs;
    std::vector<std::array<types::global_dof_index, 3>> displacement_dofs;
    for (const auto &x : r.tracked_points)
      {
        pressure_dofs.push_back(vertex_dof(solver.dof_handler(), x, pressure_component));
        displacement_dofs.push_back({{vertex_dof(solver.dof_handler(), x, ux), vertex_dof(solver.dof_handler(), x, uy),
                                      vertex_dof(solver.dof_handler(), x, uz)}});
      }
    r.tracked_pressure.resize(r.tracked_points.size());
    r.tracked_displacement.resize(r.tracked_points.size());

    solver.run([&](const BiphasicSolver<3> &s) {
      r.times.push_back(s.time());
      for (std::size_t k = 0; k < pressure_dofs.size(); ++k)
        {
          r.tracked_pressure[k].push_back(s.solution()[pressure_dofs[k]]);
          const auto &d = displacement_dofs[k];
          r.tracked_displacement[k].push_back(
            std::sqrt(std::pow(s.solution()[d[0]], 2) + std::pow(s.solution()[d[1]], 2) + std::pow(s.solution()[d[2]], 2)));
        }
      if (s.time() <= p.load_end_s * (1 + 1e-12))
        for (types::global_dof_index i = 0; i < s.n_displacement_dofs(); ++i)
          r.max_load_displacement_um = std::max(r.max_load_displacement_um, std::abs(s.solution()[i]));
    });

    r.surface = sample_surface(solver);
    r.solution.assign(solver.solution().begin(), solver.solution().end());
    r.vertices = solver.triangulation().get_vertices();
    r.vertex_displacement.assign(r.vertices.size(), Tensor<1, 3>());
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        for (unsigned int d = 0; d < 3; ++d) // a vertex's dofs in component order: u_x, u_y, u_z, p
          r.vertex_displacement[cell->vertex_index(v)][d] = solver.solution()[cell->vertex_dof_index(v, d)];
    for (const auto &u : r.surface.displacement)
      r.max_displacement_um = std::max(r.max_displacement_um, u.norm());
    for (const auto &h : solver.history())
      {
        r.theta.push_back(h.theta);
        r.stimulus_integral.push_back(h.stimulus_integral);
      }
    FEValues<3> fv(solver.fe(), solver.quadrature(), update_quadrature_points);
    r.quadrature_points.resize(r.theta.size());
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      {
        fv.reinit(cell);
        for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
          r.quadrature_points[cell->active_cell_index() * fv.n_quadrature_points + q] = fv.quadrature_point(q);
      }
    if (at_end)
      at_end(solver);
    r.statistics = solver.statistics();
    r.seconds = timer.wall_time();
    return r;
  }
} // namespace jointcal
