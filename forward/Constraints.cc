#include "forward/Constraints.h"

#include "forward/Scene.h"

#include <deal.II/base/function.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/numerics/vector_tools.h>

#include <limits>

namespace jointcal
{
  using namespace dealii;

  void constrain_component(const DoFHandler<3> &dof, const types::boundary_id boundary, const unsigned int component,
                           const double value, AffineConstraints<double> &c)
  {
    const unsigned int n = dof.get_fe().n_components();
    ComponentMask mask(n, false);
    mask.set(component, true);
    VectorTools::interpolate_boundary_values(dof, boundary, Functions::ConstantFunction<3>(value, n), c, mask);
  }

  void drain(const DoFHandler<3> &dof, const types::boundary_id boundary, AffineConstraints<double> &c)
  {
    constrain_component(dof, boundary, pressure_component, 0.0, c);
  }

  types::global_dof_index vertex_dof(const DoFHandler<3> &dof, const Point<3> &near, const unsigned int component)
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
} // namespace jointcal
