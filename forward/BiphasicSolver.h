// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Monolithic u–p solver of the finite-strain biphasic tissue with volumetric growth:
// Q2–Q1 Taylor–Hood, backward Euler, Newton with a compaction-point line search,
// adaptive time steps with cut-back, UMFPACK with optional reuse of the factorisation.
// dim = 3: Cartesian; dim = 2: axisymmetric r–z with the hoop terms (forward/Geometry.h).

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include "forward/BiphasicMaterial.h"
#include "forward/DirectSolver.h"
#include "forward/GrowthLaw.h"
#include "forward/Kinematics.h"
#include "forward/PointHistory.h"
#include "forward/Scene.h"
#include "forward/SolverParameters.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace jointcal
{
  // A solve that cannot go on (time step below its minimum, cut-backs exhausted): the message says why.
  struct SolverFailure : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  // Counters and timings of a run, for progress and benchmarks.
  struct SolverStatistics
  {
    unsigned int steps = 0, newton_iterations = 0, cutbacks = 0, factorisations = 0, line_search_halvings = 0;
    unsigned int krylov_iterations = 0;   // GMRES steps preconditioned by stale factors
    double assembly_seconds = 0, factorisation_seconds = 0, solve_seconds = 0;
  };

  template <int dim>
  class BiphasicSolver
  {
  public:
    BiphasicSolver(const Scene<dim> &scene, const MaterialParameters &material, const GrowthParameters &growth,
                   const SolverParameters &solver);

    // Runs the scene to its end time; at_output is called after each requested output time.
    void run(const std::function<void(const BiphasicSolver &)> &at_output = {});

    // One backward-Euler step of length dt [s] from time(): true when Newton converged (the step is
    // committed, in the growth window with its growth); false leaves the state as it was.
    bool step(double dt, bool growth_window, unsigned int &iterations);

    // --- state ---
    double time() const { return time_; }
    const dealii::DoFHandler<dim> &dof_handler() const { return dof_; }
    const dealii::Vector<double> &solution() const { return solution_; }
    const dealii::FESystem<dim> &fe() const { return fe_; }
    const dealii::Quadrature<dim> &quadrature() const { return cell_quadrature_; }
    const BiphasicMaterial &material() const { return material_; }
    const std::vector<PointHistory> &history() const { return history_; }
    const PointHistory &history(unsigned int cell, unsigned int q) const { return history_[cell * n_q_ + q]; }
    const SolverStatistics &statistics() const { return stats_; }
    const dealii::Triangulation<dim> &triangulation() const { return tria_; }

    // Consistent reaction [nN]: the internal-force residual summed over the dofs of one
    // displacement component on one boundary part (axisymmetric: the whole ring's force).
    double reaction(dealii::types::boundary_id boundary, unsigned int component) const;
    // Total force [nN] of the scene's surface responses (e.g. contact) on the tissue at the last
    // assembled state (axisymmetric: the whole ring's force).
    const dealii::Tensor<1, dim> &surface_force() const { return surface_force_; }

    // --- pieces exposed for tests and benchmarks ---
    // Assembles the residual (and the Jacobian when asked) at the given state;
    // returns false if any quadrature point is at or beyond the compaction point.
    bool assemble(const dealii::Vector<double> &state, bool with_jacobian);
    const dealii::Vector<double> &residual() const { return residual_; }
    const dealii::SparseMatrix<double> &jacobian() const { return jacobian_; }
    // Prepares the step to t_new with length dt (constraints, predictor) without solving it.
    void begin_step(double t_new, double dt);
    dealii::Vector<double> &mutable_solution() { return solution_; }
    std::vector<PointHistory> &mutable_history() { return history_; }
    const dealii::AffineConstraints<double> &update_constraints() const { return update_constraints_; }
    void factorise();
    void solve_linear(dealii::Vector<double> &update);
    dealii::types::global_dof_index n_displacement_dofs() const { return n_u_; }

  private:
    // --- Newton, in stages ---
    struct NewtonState; // the iterate's residual norms, the direction, and the modified Newton's memory
    // false leaves the reason in failure_; correct_once: take at least one Newton step.
    bool newton(unsigned int &iterations, bool correct_once = false);
    bool converged(double ru, double rp) const;
    double contraction(const NewtonState &n, double ru_t, double rp_t) const;
    void newton_direction(NewtonState &n);
    void refactorise(NewtonState &n);
    void current_jacobian_step(NewtonState &n);
    bool line_search(NewtonState &n);
    bool making_headway(NewtonState &n);
    void take_step(NewtonState &n, unsigned int iterations);
    // Why the last assembly found a state inadmissible (an inverted element or the compaction point).
    std::string inadmissible_reason() const;
    // Modified Newton may keep the factors: they exist and were made with this step length (to
    // round-off: a step that lands on an output time differs from the nominal one in its last bits).
    bool factorisation_reusable() const
    {
      return prm_.reuse_factorisation && factorisation_valid_ && std::abs(factorised_dt_ - dt_) <= 1e-9 * dt_;
    }
    // Adds the last committed step's change, scaled to dt, to the start of this step (constraints
    // kept); false if there is none to add or extrapolation is off.
    bool extrapolate(double dt);
    // Converged state into the history; in the scene's growth window also the stimulus and ϑ.
    void commit_step(bool growth_window);
    // The Newton step J update = rhs (update holds rhs on entry) of the assembled Jacobian, by GMRES
    // with the stale factorisation as preconditioner; false if it does not converge.
    bool krylov_step(dealii::Vector<double> &update);
    void residual_norms(const dealii::Vector<double> &r, double &ru, double &rp) const;

    // --- assembly, cell by cell (WorkStream) ---
    struct ScratchData; // per-thread cell points, and the values and shape gradients at one point
    struct CopyData;    // one cell's matrix, residual, surface force and admissibility
    struct PointTerms;  // kinematics, stress, Darcy term and storage at one quadrature point
    using CellIterator = typename dealii::DoFHandler<dim>::active_cell_iterator;
    // One cell's residual (and tangent) at `state`: its quadrature points, then its boundary faces.
    void assemble_cell(const CellIterator &cell, const dealii::Vector<double> &state, bool with_jacobian, ScratchData &s,
                       CopyData &c) const;
    void add_point_residual(const PointTerms &p, const ScratchData &s, CopyData &c) const;
    void add_point_tangent(const PointTerms &p, const ScratchData &s, CopyData &c) const;
    // A boundary face's dead traction and surface response (contact, drainage).
    void assemble_face(const CellIterator &cell, unsigned int face, const dealii::Vector<double> &state,
                       bool with_jacobian, ScratchData &s, CopyData &c) const;
    // A cell's contribution into the global residual and Jacobian; admissible turns false for good
    // at the first inadmissible cell.
    void copy_cell(const CopyData &c, bool with_jacobian, bool &admissible);

    const Scene<dim> &scene_;
    BiphasicMaterial material_;
    GrowthLaw growth_;
    SolverParameters prm_;

    dealii::Triangulation<dim> tria_;
    dealii::FESystem<dim> fe_;
    dealii::DoFHandler<dim> dof_;
    dealii::QGauss<dim> cell_quadrature_;
    dealii::QGauss<dim - 1> face_quadrature_;
    unsigned int n_q_;
    dealii::types::global_dof_index n_u_ = 0;

    dealii::AffineConstraints<double> constraints_;        // values at the new time
    dealii::AffineConstraints<double> update_constraints_; // the same lines, homogeneous
    dealii::SparsityPattern sparsity_;
    dealii::SparseMatrix<double> jacobian_;
    DirectSolver direct_;
    bool factorisation_valid_ = false;
    double factorised_dt_ = 0;
    double smallest_Je_ = 1;  // of the last assembly, where it stopped at an inadmissible point
    std::string failure_;     // why the last Newton solve failed
    bool failed_at_start_ = false; // the last failure was the state the step began from

    dealii::Vector<double> solution_, solution_old_, residual_, internal_force_, nodal_forces_;
    dealii::Vector<double> last_change_; // solution change of the last committed step, of length last_dt_
    double last_dt_ = 0;
    // Σ|local contributions| per dof: the size of the terms a residual entry sums (its scale).
    dealii::Vector<double> magnitude_;
    std::vector<PointHistory> history_;

    dealii::Tensor<1, dim> surface_force_;
    double time_ = 0, dt_ = 0;
    double scale_u_ = 0, scale_p_ = 0; // largest residual or term size of each block in the run
    SolverStatistics stats_;
  };
} // namespace jointcal
