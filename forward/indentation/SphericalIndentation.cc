#include "forward/indentation/SphericalIndentation.h"

#include <deal.II/base/quadrature_lib.h>

namespace jointcal
{
  UnitInterval::UnitInterval(const unsigned int n)
  {
    const dealii::QGauss<1> q(n);
    for (unsigned int i = 0; i < q.size(); ++i)
      {
        x.push_back(q.point(i)[0]);
        w.push_back(q.weight(i));
      }
  }
} // namespace jointcal
