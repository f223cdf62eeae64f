#include "forward/Constraints.h"

#include "forward/Scene.h"

#include <deal.II/base/function.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/numerics/vector_tools.h>

#include <limits>

namespace jointcal
{
  using namespace dealii;

  template <int dim>
  void constrain_component(const DoFHandler<dim> &dof, const types::boundary_id boundary, const unsigned int component,
                           const double value, AffineConstraints<double> &c)
  {
    const unsigned int n = dof.get_fe().n_components();
    ComponentMask mask(n, false);
    mask.set(component, true);
    VectorTools::interpolate_boundary_values(dof, boundary, Functions::ConstantFunction<dim>(value, n), c, mask);
  }

  template <int dim>
  void drain(const DoFHandler<dim> &dof, const types::boundary_id boundary, AffineConstraints<double> &c)
  {
    constrain_component(dof, boundary, dof.get_fe().n_components() - 1, 0.0, c);
  }

  template <int dim>
  types::global_dof_index vertex_dof(const DoFHandler<dim> &dof, const Point<dim> &near, const unsigned int component)
  {
    double best = std::numeric_limits<double>::max();
    types::global_dof_index found = numbers::invalid_dof_index;
    for (const auto &cell : dof.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        {
          const double d = cell->vertex(v).distance(near);
          if (d < best)
            {
              best = d;
              found = cell->vertex_dof_index(v, component);
            }
        }
    return found;
  }
#define JOINTCAL_INSTANTIATE(dim)                                                                               \
  template void constrain_component(const DoFHandler<dim> &, types::boundary_id, unsigned int, double,             \
                                    AffineConstraints<double> &);                                                  \
  template void drain(const DoFHandler<dim> &, types::boundary_id, AffineConstraints<double> &);                   \
  template types::global_dof_index vertex_dof(const DoFHandler<dim> &, const Point<dim> &, unsigned int);
  JOINTCAL_INSTANTIATE(2)
  JOINTCAL_INSTANTIATE(3)
#undef JOINTCAL_INSTANTIATE
} // namespace jointcal
