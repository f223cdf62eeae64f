// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/io/FieldOutput.h"

#include "forward/CellPoints.h"
#include "forward/io/AtomicFile.h"

#include <deal.II/numerics/data_component_interpretation.h>
#include <deal.II/numerics/data_out.h>

#include <fstream>

namespace jointcal
{
  using namespace dealii;

  template <int dim>
  void write_vtu(const BiphasicSolver<dim> &solver, const std::string &filename)
  {
    const unsigned int n_cells = solver.triangulation().n_active_cells(), n_q = solver.quadrature().size();
    Vector<double> theta(n_cells), Je(n_cells), stimulus(n_cells);
    std::vector<Vector<double>> seepage(3, Vector<double>(n_cells));

    CellPoints<dim> points(solver.fe(), solver.quadrature());
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      {
        points.reinit(cell, solver.solution());
        const unsigned int c = cell->active_cell_index();
        double volume = 0;
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const PointHistory &h = solver.history(c, q);
            const Kinematics k = points.kinematics(q, h.theta);
            const Tensor<1, 3> w =
              solver.material().seepage_velocity(k, points.spatial_pressure_gradient(q, transpose(invert(k.F))));
            const double dV = points.volume(q);
            volume += dV;
            theta(c) += h.theta * dV;
            Je(c) += k.Je * dV;
            stimulus(c) += h.stimulus_integral * dV;
            for (unsigned int d = 0; d < 3; ++d)
              seepage[d](c) += w[d] * dV;
          }
        for (auto *v : {&theta, &Je, &stimulus, &seepage[0], &seepage[1], &seepage[2]})
          (*v)(c) /= volume;
      }

    DataOut<dim> out;
    out.attach_dof_handler(solver.dof_handler());
    std::vector<std::string> names(dim, "displacement_um");
    names.push_back("pressure_kPa");
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    kinds.push_back(DataComponentInterpretation::component_is_scalar);
    out.add_data_vector(solver.solution(), names, DataOut<dim>::type_dof_data, kinds);
    out.add_data_vector(theta, "growth_stretch", DataOut<dim>::type_cell_data);
    out.add_data_vector(Je, "elastic_jacobian", DataOut<dim>::type_cell_data);
    out.add_data_vector(stimulus, "stimulus_integral", DataOut<dim>::type_cell_data);
    // Axisymmetric: the components are (r, z); the third (hoop) seepage is zero and not written.
    const char *axes = dim == 3 ? "xyz" : "rz";
    for (unsigned int d = 0; d < dim; ++d)
      out.add_data_vector(seepage[d], std::string("seepage_velocity_") + axes[d] + "_um_per_s", DataOut<dim>::type_cell_data);
    out.build_patches(solver.fe().degree);
    write_text_atomically(filename, [&](std::ostream &file) { out.write_vtu(file); });
  }

  template void write_vtu(const BiphasicSolver<2> &, const std::string &);
  template void write_vtu(const BiphasicSolver<3> &, const std::string &);
} // namespace jointcal
