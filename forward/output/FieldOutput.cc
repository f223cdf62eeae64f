#include "forward/output/FieldOutput.h"

#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_component_interpretation.h>
#include <deal.II/numerics/data_out.h>

#include <fstream>

namespace jointcal
{
  using namespace dealii;

  void write_vtu(const BiphasicSolver &solver, const std::string &filename)
  {
    const unsigned int n_cells = solver.triangulation().n_active_cells(), n_q = solver.quadrature().size();
    Vector<double> theta(n_cells), Je(n_cells), stimulus(n_cells);
    std::vector<Vector<double>> seepage(3, Vector<double>(n_cells));

    FEValues<3> fv(solver.fe(), solver.quadrature(), update_gradients | update_JxW_values);
    const FEValuesExtractors::Vector u(0);
    const FEValuesExtractors::Scalar pe(pressure_component);
    std::vector<Tensor<2, 3>> grad_u(n_q);
    std::vector<Tensor<1, 3>> grad_p(n_q);
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      {
        fv.reinit(cell);
        fv[u].get_function_gradients(solver.solution(), grad_u);
        fv[pe].get_function_gradients(solver.solution(), grad_p);
        const unsigned int c = cell->active_cell_index();
        double volume = 0;
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const PointHistory &h = solver.history(c, q);
            const Kinematics k(grad_u[q], h.theta);
            const Tensor<1, 3> w = -solver.material().permeability(k.Je) * (transpose(invert(k.F)) * grad_p[q]);
            const double dV = fv.JxW(q);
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

    DataOut<3> out;
    out.attach_dof_handler(solver.dof_handler());
    std::vector<std::string> names = {"displacement_um", "displacement_um", "displacement_um", "pressure_kPa"};
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      3, DataComponentInterpretation::component_is_part_of_vector);
    kinds.push_back(DataComponentInterpretation::component_is_scalar);
    out.add_data_vector(solver.solution(), names, DataOut<3>::type_dof_data, kinds);
    out.add_data_vector(theta, "growth_stretch", DataOut<3>::type_cell_data);
    out.add_data_vector(Je, "elastic_jacobian", DataOut<3>::type_cell_data);
    out.add_data_vector(stimulus, "stimulus_integral", DataOut<3>::type_cell_data);
    out.add_data_vector(seepage[0], "seepage_velocity_x_um_per_s", DataOut<3>::type_cell_data);
    out.add_data_vector(seepage[1], "seepage_velocity_y_um_per_s", DataOut<3>::type_cell_data);
    out.add_data_vector(seepage[2], "seepage_velocity_z_um_per_s", DataOut<3>::type_cell_data);
    out.build_patches(solver.fe().degree);
    std::ofstream file(filename);
    if (!file)
      throw std::runtime_error(filename + ": cannot write VTU output");
    out.write_vtu(file);
  }
} // namespace jointcal
