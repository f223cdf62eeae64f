// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/BiphasicSolver.h"

#include "forward/AndersonMixing.h"
#include "forward/CellPoints.h"
#include "forward/Geometry.h"

#include <deal.II/base/work_stream.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace jointcal
{
  using namespace dealii;

  template <int dim>
  BiphasicSolver<dim>::BiphasicSolver(const Scene<dim> &scene, const MaterialParameters &material,
                                 const GrowthParameters &growth, const SolverParameters &solver)
    : scene_(scene)
    , material_(material, growth)
    , growth_(make_growth_law(growth))
    , prm_(solver)
    , fe_(FE_Q<dim>(solver.displacement_degree), dim, FE_Q<dim>(solver.displacement_degree - 1), 1)
    , cell_quadrature_(solver.quadrature_order)
    , face_quadrature_(solver.quadrature_order)
    , n_q_(cell_quadrature_.size())
  {
    material.validate();
    growth.validate();
    solver.validate();
    scene_.make_mesh(tria_);
    dof_.reinit(tria_);
    dof_.distribute_dofs(fe_);
    std::vector<unsigned int> blocks(dim + 1, 0);
    blocks[dim] = 1;
    DoFRenumbering::component_wise(dof_, blocks);
    n_u_ = DoFTools::count_dofs_per_fe_block(dof_, blocks)[0];

    // The constraint lines are fixed for the whole run; only their values change with time.
    scene_.constrain(dof_, 0.0, constraints_);
    constraints_.close();
    update_constraints_.copy_from(constraints_);
    for (const auto &line : constraints_.get_lines())
      update_constraints_.set_inhomogeneity(line.index, 0.0);

    DynamicSparsityPattern dsp(dof_.n_dofs());
    DoFTools::make_sparsity_pattern(dof_, dsp, update_constraints_, false);
    sparsity_.copy_from(dsp);
    jacobian_.reinit(sparsity_);

    for (auto *v : {&solution_, &solution_old_, &residual_, &internal_force_, &nodal_forces_, &magnitude_, &last_change_})
      v->reinit(dof_.n_dofs());
    history_.resize(tria_.n_active_cells() * n_q_);
    if (growth_.grows()) // b(X) at each point's reference position, once (an imposed ϑ needs none)
      {
        CellPoints<dim> points(fe_, cell_quadrature_);
        for (const auto &cell : dof_.active_cell_iterators())
          {
            points.reinit(cell, solution_);
            for (unsigned int q = 0; q < n_q_; ++q)
              history_[cell->active_cell_index() * n_q_ + q].biological =
                growth_.biological_factor(Geometry<dim>::cartesian(points.point(q)));
          }
      }
  }

  template <int dim>
  struct BiphasicSolver<dim>::ScratchData
  {
    CellPoints<dim> points;
    FEFaceValues<dim> face_values;
    std::vector<TestGradient> test;   // spatial gradient of each shape function N_i e_a (pressure: g = ∇ₓN_i)
    std::vector<double> value;        // N_i
    std::vector<unsigned int> component;
    std::vector<Tensor<1, dim>> face_u, face_u_old; // on a face with a surface response
    std::vector<double> face_p;

    ScratchData(const FiniteElement<dim> &fe, const Quadrature<dim> &qc, const Quadrature<dim - 1> &qf)
      : points(fe, qc)
      , face_values(fe, qf, update_values | update_quadrature_points | update_normal_vectors | update_JxW_values)
      , test(fe.n_dofs_per_cell()), value(fe.n_dofs_per_cell())
      , component(fe.n_dofs_per_cell()), face_u(qf.size()), face_u_old(qf.size()), face_p(qf.size())
    {
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        {
          component[i] = fe.system_to_component_index(i).first;
          test[i].a = component[i] < dim ? component[i] : 0; // a pressure function uses g only, never trace()
          test[i].h = 0;
        }
    }
    ScratchData(const ScratchData &s)
      : ScratchData(s.points.fe_values().get_fe(), s.points.fe_values().get_quadrature(), s.face_values.get_quadrature())
    {}
  };

  template <int dim>
  struct BiphasicSolver<dim>::CopyData
  {
    FullMatrix<double> matrix;
    Vector<double> rhs;
    std::vector<types::global_dof_index> dofs;
    bool admissible = true;
    double inadmissible_Je = 1; // Je at the point that made the cell inadmissible
    double surface_force[3] = {0, 0, 0};
    explicit CopyData(unsigned int n) : matrix(n, n), rhs(n), dofs(n) {}
  };

  template <int dim>
  struct BiphasicSolver<dim>::PointTerms
  {
    Kinematics kin;
    StressState stress;
    DarcyTerm darcy;
    double storage; // g_ϑ (Je − Je,n)
    double JxW;
  };

  // Residual and tangent in spatial form, at each point from the material's stress and Darcy term and
  // their linearisations (forward/BiphasicMaterial.h), with G_i the spatial gradient of the test
  // function N_i e_a.
  template <int dim>
  bool BiphasicSolver<dim>::assemble(const Vector<double> &state, const bool with_jacobian)
  {
    Timer timer;
    bool admissible = true;
    if (with_jacobian)
      jacobian_ = 0;
    residual_ = 0;
    internal_force_ = 0;
    magnitude_ = 0;
    surface_force_ = 0;
    WorkStream::run(
      dof_.begin_active(), dof_.end(),
      [&](const CellIterator &cell, ScratchData &s, CopyData &c) { assemble_cell(cell, state, with_jacobian, s, c); },
      [&](const CopyData &c) { copy_cell(c, with_jacobian, admissible); },
      ScratchData(fe_, cell_quadrature_, face_quadrature_), CopyData(fe_.n_dofs_per_cell()));

    // Concentrated forces act on unconstrained dofs only.
    residual_ -= nodal_forces_;
    internal_force_ -= nodal_forces_;
    for (const auto &line : update_constraints_.get_lines())
      residual_(line.index) = 0;
    // The size of the terms each residual block sums: a residual is small relative to this.
    double mu, mp;
    residual_norms(magnitude_, mu, mp);
    scale_u_ = std::max(scale_u_, mu);
    scale_p_ = std::max(scale_p_, mp);
    stats_.assembly_seconds += timer.wall_time();
    return admissible;
  }

  template <int dim>
  void BiphasicSolver<dim>::assemble_cell(const CellIterator &cell, const Vector<double> &state, const bool with_jacobian,
                                          ScratchData &s, CopyData &c) const
  {
    using G = Geometry<dim>;
    const unsigned int n = fe_.n_dofs_per_cell();
    if (with_jacobian)
      c.matrix = 0;
    c.rhs = 0;
    c.admissible = true;
    std::fill(std::begin(c.surface_force), std::end(c.surface_force), 0.0);
    cell->get_dof_indices(c.dofs);
    s.points.reinit(cell, state);
    const FEValues<dim> &fv = s.points.fe_values();
    const auto &comp = s.component;

    for (unsigned int q = 0; q < n_q_; ++q)
      {
        const PointHistory &h = history_[cell->active_cell_index() * n_q_ + q];
        const Point<dim> &X = s.points.point(q);
        const Kinematics kin = s.points.kinematics(q, h.theta);
        if (!material_.admissible(kin.Je))
          {
            c.admissible = false;
            c.inadmissible_Je = kin.Je;
            return;
          }
        const Tensor<2, 3> FinvT = transpose(invert(kin.F));
        const PointTerms p{kin, material_.stress(kin, s.points.pressure(q)),
                           material_.darcy(kin, s.points.spatial_pressure_gradient(q, FinvT), dt_),
                           material_.storage(kin, h.Je_old_minus_one), s.points.volume(q)};
        for (unsigned int i = 0; i < n; ++i)
          {
            s.test[i].g = FinvT * G::embed(fv.shape_grad(i, q));
            s.value[i] = fv.shape_value(i, q);
            if (G::axisymmetric && comp[i] < dim)
              s.test[i].h = G::hoop(comp[i], s.value[i], s.points.displacement(q), X);
          }
        add_point_residual(p, s, c);
        if (with_jacobian)
          add_point_tangent(p, s, c);
      }

    // The symmetric displacement block was filled below the diagonal only.
    if (with_jacobian)
      for (unsigned int i = 0; i < n; ++i)
        if (comp[i] < dim)
          for (unsigned int j = i + 1; j < n; ++j)
            if (comp[j] < dim)
              c.matrix(i, j) = c.matrix(j, i);

    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        assemble_face(cell, f, state, with_jacobian, s, c);
  }

  // Residual: momentum τ : G_i (eq. 5) and Δt × mass balance (eq. 6, storage weighted by g_ϑ).
  template <int dim>
  void BiphasicSolver<dim>::add_point_residual(const PointTerms &p, const ScratchData &s, CopyData &c) const
  {
    const auto &comp = s.component;
    for (unsigned int i = 0; i < comp.size(); ++i)
      if (comp[i] < dim)
        c.rhs(i) += p.stress.residual(s.test[i]) * p.JxW;
      else
        c.rhs(i) += (s.value[i] * p.storage + p.darcy.residual(s.test[i].g)) * p.JxW;
  }

  // Tangent: the displacement block below the diagonal (symmetric), ∂R_u/∂p, and the mass balance's
  // derivatives (storage, and the Darcy term's dependence on F and on p).
  template <int dim>
  void BiphasicSolver<dim>::add_point_tangent(const PointTerms &p, const ScratchData &s, CopyData &c) const
  {
    const auto &comp = s.component;
    const unsigned int n = comp.size();
    const double JxW = p.JxW;
    for (unsigned int i = 0; i < n; ++i)
      {
        const TestGradient &Gi = s.test[i];
        if (comp[i] < dim)
          {
            const StressState::TangentRow row(p.stress, Gi);
            const double dp = p.stress.pressure_tangent(Gi);
            for (unsigned int j = 0; j <= i; ++j)
              c.matrix(i, j) += (comp[j] < dim ? row(s.test[j]) : dp * s.value[j]) * JxW;
            for (unsigned int j = i + 1; j < n; ++j)
              if (comp[j] == dim)
                c.matrix(i, j) += dp * s.value[j] * JxW;
          }
        else
          for (unsigned int j = 0; j < n; ++j)
            {
              const TestGradient &Gj = s.test[j];
              if (comp[j] < dim)
                c.matrix(i, j) +=
                  (s.value[i] * material_.storage_tangent(p.kin, Gj) + p.darcy.displacement_tangent(Gi.g, Gj)) * JxW;
              else
                c.matrix(i, j) += p.darcy.pressure_tangent(Gi.g, Gj.g) * JxW;
            }
      }
  }

  // Dead traction on a loaded face; the deformation-dependent surface response:
  // R_u,i −= ∫ N_i t(x) dA, K_ij −= ∫ N_i ∂t/∂x N_j dA; where drained, an outflow Δt ∫ N_i β p dA with
  // β = 1e4 k0/h (nearly p = 0). Whether a point drains is decided once per step, from the last
  // converged shape under the new load, so that Newton does not cycle between sealing and draining
  // the points at the edge of a contact.
  template <int dim>
  void BiphasicSolver<dim>::assemble_face(const CellIterator &cell, const unsigned int f, const Vector<double> &state,
                                          const bool with_jacobian, ScratchData &s, CopyData &c) const
  {
    using G = Geometry<dim>;
    const FEValuesExtractors::Vector u(0);
    const FEValuesExtractors::Scalar pe(dim);
    const unsigned int n = fe_.n_dofs_per_cell();
    const double dt = dt_, t = time_ + dt_;
    const auto &comp = s.component;
    const auto id = cell->face(f)->boundary_id();
    if (scene_.is_loaded(id))
      {
        s.face_values.reinit(cell, f);
        for (unsigned int q = 0; q < face_quadrature_.size(); ++q)
          {
            const Point<dim> &X = s.face_values.quadrature_point(q);
            const Tensor<1, dim> T = scene_.traction(X, s.face_values.normal_vector(q), id, t);
            const double dA = s.face_values.JxW(q) * G::measure(X);
            for (unsigned int i = 0; i < n; ++i)
              if (comp[i] < dim)
                c.rhs(i) -= s.face_values.shape_value(i, q) * T[comp[i]] * dA;
          }
      }
    if (!scene_.has_surface_response(id))
      return;
    s.face_values.reinit(cell, f);
    s.face_values[u].get_function_values(state, s.face_u);
    s.face_values[u].get_function_values(solution_old_, s.face_u_old);
    s.face_values[pe].get_function_values(state, s.face_p);
    const double h = cell->face(f)->diameter();
    const double beta = 1e4 * material_.parameters().hydraulic_permeability() / h;
    for (unsigned int q = 0; q < face_quadrature_.size(); ++q)
      {
        const Point<dim> &X = s.face_values.quadrature_point(q);
        const SurfaceResponse<dim> r = scene_.surface_response(X, X + s.face_u[q], h, t);
        const bool drained = scene_.surface_response(X, X + s.face_u_old[q], h, t).drained;
        const double dA = s.face_values.JxW(q) * G::measure(X);
        for (unsigned int d = 0; d < dim; ++d)
          c.surface_force[d] += r.traction[d] * dA;
        for (unsigned int i = 0; i < n; ++i)
          {
            const double Ni = s.face_values.shape_value(i, q);
            if (comp[i] < dim)
              c.rhs(i) -= Ni * r.traction[comp[i]] * dA;
            else if (drained)
              c.rhs(i) += dt * beta * s.face_p[q] * Ni * dA;
            if (!with_jacobian)
              continue;
            for (unsigned int j = 0; j < n; ++j)
              {
                const double Nj = s.face_values.shape_value(j, q);
                if (comp[i] < dim && comp[j] < dim)
                  c.matrix(i, j) -= Ni * r.dtraction_dx[comp[i]][comp[j]] * Nj * dA;
                else if (comp[i] == dim && comp[j] == dim && drained)
                  c.matrix(i, j) += dt * beta * Ni * Nj * dA;
              }
          }
      }
  }

  template <int dim>
  void BiphasicSolver<dim>::copy_cell(const CopyData &c, const bool with_jacobian, bool &admissible)
  {
    if (!c.admissible)
      {
        admissible = false;
        smallest_Je_ = std::isfinite(c.inadmissible_Je) ? std::min(smallest_Je_, c.inadmissible_Je) : c.inadmissible_Je;
      }
    if (!admissible)
      return;
    for (unsigned int d = 0; d < dim; ++d)
      surface_force_[d] += c.surface_force[d];
    if (with_jacobian)
      update_constraints_.distribute_local_to_global(c.matrix, c.rhs, c.dofs, jacobian_, residual_);
    else
      update_constraints_.distribute_local_to_global(c.rhs, c.dofs, residual_);
    internal_force_.add(c.dofs, c.rhs);
    for (unsigned int i = 0; i < c.dofs.size(); ++i)
      magnitude_(c.dofs[i]) += std::abs(c.rhs(i));
  }

  template <int dim>
  void BiphasicSolver<dim>::factorise()
  {
    Timer timer;
    direct_.factorise(jacobian_);
    factorisation_valid_ = true;
    factorised_dt_ = dt_;
    ++stats_.factorisations;
    stats_.factorisation_seconds += timer.wall_time();
  }

  template <int dim>
  void BiphasicSolver<dim>::solve_linear(Vector<double> &update)
  {
    Timer timer;
    direct_.solve(update);
    update_constraints_.distribute(update);
    stats_.solve_seconds += timer.wall_time();
  }

  template <int dim>
  bool BiphasicSolver<dim>::krylov_step(Vector<double> &update)
  {
    if (!direct_.factorised())
      return false;
    Timer timer;
    const Vector<double> rhs = update;
    update = 0;
    struct StaleFactors
    {
      const DirectSolver &lu;
      void vmult(Vector<double> &x, const Vector<double> &b) const
      {
        x = b;
        lu.solve(x);
      }
    } preconditioner{direct_};
    SolverControl control(prm_.krylov_iterations, prm_.krylov_tolerance * rhs.l2_norm(), false, false);
    SolverGMRES<Vector<double>> gmres(control, SolverGMRES<Vector<double>>::AdditionalData(prm_.krylov_iterations + 2));
    bool converged = true;
    try
      {
        gmres.solve(jacobian_, update, rhs, preconditioner);
      }
    catch (const SolverControl::NoConvergence &)
      {
        converged = false;
      }
    update_constraints_.distribute(update);
    stats_.krylov_iterations += control.last_step();
    stats_.solve_seconds += timer.wall_time();
    if (prm_.verbose)
      std::fprintf(stderr, "      GMRES on the current Jacobian, stale factors as preconditioner: %u iterations%s\n",
                   control.last_step(), converged ? "" : ", not converged: refactorising");
    return converged;
  }

  template <int dim>
  void BiphasicSolver<dim>::residual_norms(const Vector<double> &r, double &ru, double &rp) const
  {
    ru = rp = 0;
    for (types::global_dof_index i = 0; i < r.size(); ++i)
      (i < n_u_ ? ru : rp) += r(i) * r(i);
    ru = std::sqrt(ru);
    rp = std::sqrt(rp);
  }

  template <int dim>
  void BiphasicSolver<dim>::begin_step(const double t_new, const double dt)
  {
    dt_ = dt;
    solution_old_ = solution_;
    constraints_.clear();
    scene_.constrain(dof_, t_new, constraints_);
    constraints_.close();
    constraints_.distribute(solution_);
    nodal_forces_ = 0;
    scene_.add_nodal_forces(dof_, t_new, nodal_forces_);
  }

  template <int dim>
  std::string BiphasicSolver<dim>::inadmissible_reason() const
  {
    std::ostringstream s;
    if (!std::isfinite(smallest_Je_))
      s << "the deformation is not finite";
    else if (smallest_Je_ <= 0)
      s << "an element inverts (J/theta^3 = " << smallest_Je_ << " <= 0)";
    else
      s << "the compaction point is reached (Je = " << smallest_Je_ << " <= n0S = "
        << material_.parameters().initial_solid_fraction << ")";
    return s.str();
  }

  // One time step's Newton iteration: the iterate's residual norms, this iteration's direction and
  // how it was made, and what the modified Newton carries from one iteration to the next.
  template <int dim>
  struct BiphasicSolver<dim>::NewtonState
  {
    double ru = 0, rp = 0;     // block residual norms at the iterate
    double ru_t = 0, rp_t = 0; // at the trial point
    double alpha = 1;          // step length along the update
    bool jacobian_here;        // the assembled Jacobian is the iterate's
    bool fresh = false;        // the update is a step of the current Jacobian (new factors or GMRES)
    bool krylov = false;       // ... made by GMRES
    bool mixed = false;        // ... an Anderson-mixed step of stale factors
    dealii::Vector<double> update, plain, trial, current_residual, weighted;
    AndersonMixing mixing;
    unsigned int short_steps = 0;     // consecutive iterations whose admissible step was under 1/32
    unsigned int slow_iterations = 0; // consecutive iterations that contracted by less than max_contraction
    std::vector<double> residual_history; // max of the block residuals relative to their scales

    NewtonState(const types::global_dof_index n, const bool jacobian_here, const unsigned int anderson_depth)
      : jacobian_here(jacobian_here)
      , update(n), plain(n), trial(n), current_residual(n), weighted(n)
      , mixing(anderson_depth)
    {}
    // The stale factors' own step instead of the mixed one.
    void plain_step()
    {
      update = plain;
      mixing.reset();
      mixed = false;
      alpha = 1.0;
    }
  };

  // Converged when each block is below the tolerance relative to the largest residual or term size
  // of that block seen in the run.
  template <int dim>
  bool BiphasicSolver<dim>::converged(const double ru, const double rp) const
  {
    const double tol = prm_.residual_tolerance;
    return ru <= tol * scale_u_ && rp <= tol * scale_p_;
  }

  // Contraction: new/old of the larger block residual relative to its scale. (A ratio per block
  // misreads a block that starts near zero, e.g. the mass balance after a load change, as
  // divergence, and refactorises for nothing.)
  template <int dim>
  double BiphasicSolver<dim>::contraction(const NewtonState &n, const double ru_t, const double rp_t) const
  {
    return std::max(ru_t / scale_u_, rp_t / scale_p_) / std::max(n.ru / scale_u_, n.rp / scale_p_);
  }

  template <int dim>
  bool BiphasicSolver<dim>::newton(unsigned int &iterations, const bool correct_once)
  {
    iterations = 0;
    failure_.clear();
    failed_at_start_ = false;
    smallest_Je_ = 1;
    NewtonState n(dof_.n_dofs(), !factorisation_reusable(), prm_.reuse_factorisation ? prm_.anderson_depth : 0);
    if (!assemble(solution_, n.jacobian_here))
      {
        failure_ = "at the start of the step (after the growth of the last one) " + inadmissible_reason();
        failed_at_start_ = true;
        return false;
      }
    residual_norms(residual_, n.ru, n.rp);
    scale_u_ = std::max(scale_u_, n.ru);
    scale_p_ = std::max(scale_p_, n.rp);

    for (;; ++iterations)
      {
        // An extrapolated start is corrected at least once: a residual below the tolerance does not
        // see the error of a soft mode (e.g. of pinned supports), which one Newton step removes.
        if (converged(n.ru, n.rp) && !(correct_once && iterations == 0))
          return true;
        if (iterations == prm_.max_newton_iterations)
          {
            std::ostringstream s;
            s << "Newton did not converge in " << iterations << " iterations (relative residuals " << n.ru / scale_u_
              << " and " << n.rp / scale_p_ << ", tolerance " << prm_.residual_tolerance << ")";
            failure_ = s.str();
            return false;
          }
        newton_direction(n);
        if (!line_search(n))
          {
            if (failure_.empty())
              {
                std::ostringstream s;
                s << "every step length down to " << 2 * n.alpha << " of the Newton step is inadmissible: "
                  << inadmissible_reason();
                failure_ = s.str();
              }
            if (prm_.verbose)
              std::fprintf(stderr, "    t = %.6g s  it %u  no admissible step (|R_u| = %.3e, |R_p| = %.3e)\n",
                           time_ + dt_, iterations + 1, n.ru, n.rp);
            return false;
          }
        if (!making_headway(n))
          return false;
        take_step(n, iterations);
      }
  }

  // New factors of the Jacobian at the iterate (assembled first unless it is there already).
  template <int dim>
  void BiphasicSolver<dim>::refactorise(NewtonState &n)
  {
    if (!n.jacobian_here)
      assemble(solution_, true);
    factorise();
    n.mixing.reset(); // its differences belong to the old factors
    n.jacobian_here = false;
    n.fresh = true;
  }

  // The update −J⁻¹R of the factors (new ones when the old cannot be reused), mixed with the last
  // steps when the factors are stale (AndersonMixing).
  template <int dim>
  void BiphasicSolver<dim>::newton_direction(NewtonState &n)
  {
    n.fresh = false;
    n.krylov = false;
    if (!factorisation_reusable())
      refactorise(n);
    n.current_residual = residual_;
    n.update = residual_;
    n.update *= -1.0;
    solve_linear(n.update);
    n.plain = n.update;
    for (types::global_dof_index i = 0; i < n.weighted.size(); ++i)
      n.weighted(i) = n.current_residual(i) / (i < n_u_ ? scale_u_ : scale_p_);
    n.mixing.mix(n.weighted, n.update);
    n.mixed = !n.fresh && n.mixing.size() > 0;
  }

  // Stale factors whose step does not contract: the Newton step of the Jacobian at the iterate, by
  // GMRES preconditioned with the stale factors (a few modes that changed are all it has to
  // correct); new factors only if that does not converge.
  template <int dim>
  void BiphasicSolver<dim>::current_jacobian_step(NewtonState &n)
  {
    assemble(solution_, true); // the Jacobian (and again the residual) at the iterate
    n.update = n.current_residual;
    n.update *= -1.0;
    n.krylov = krylov_step(n.update);
    if (!n.krylov)
      {
        n.jacobian_here = true;
        refactorise(n);
        n.update = n.current_residual;
        n.update *= -1.0;
        solve_linear(n.update);
      }
    n.fresh = true;
    n.alpha = 1.0;
  }

  // Backtracking along the update keeps every quadrature point on the admissible side of the
  // compaction point; stale factors whose step does not contract are replaced at once. True with
  // the accepted trial point in n.trial; false with n.alpha the last length tried (failure_ says
  // why if the residual is not finite).
  template <int dim>
  bool BiphasicSolver<dim>::line_search(NewtonState &n)
  {
    n.alpha = 1.0;
    unsigned int residual_halvings = 0;
    for (unsigned int halvings = 0; halvings <= prm_.max_line_search_halvings;)
      {
        n.trial = solution_;
        n.trial.add(n.alpha, n.update);
        const bool assemble_matrix = !prm_.reuse_factorisation && n.alpha == 1.0;
        if (!assemble(n.trial, assemble_matrix))
          {
            if (n.mixed) // an inadmissible mixed step: the plain one instead
              {
                n.plain_step();
                continue;
              }
            if (prm_.verbose)
              std::fprintf(stderr, "      step %.3g crosses the compaction point: halved\n", n.alpha);
            n.alpha *= 0.5;
            ++halvings;
            ++stats_.line_search_halvings;
            continue;
          }
        residual_norms(residual_, n.ru_t, n.rp_t);
        const bool grew = !(contraction(n, n.ru_t, n.rp_t) < 1.0) && !converged(n.ru_t, n.rp_t);
        if (n.fresh && grew && prm_.residual_line_search && residual_halvings < 4)
          {
            // A fresh Newton step that increases the residual (e.g. a contact zone changing within
            // the iteration) is shortened a few times before it is taken anyway.
            if (prm_.verbose)
              std::fprintf(stderr, "      step %.3g increases the residual: halved\n", n.alpha);
            n.alpha *= 0.5;
            ++residual_halvings;
            ++stats_.line_search_halvings;
            continue;
          }
        if (n.mixed && grew)
          {
            if (prm_.verbose)
              std::fprintf(stderr, "      mixed step does not contract: plain step\n");
            n.plain_step();
            continue;
          }
        if (n.fresh || !grew)
          {
            n.jacobian_here = assemble_matrix;
            if (std::isfinite(n.ru_t) && std::isfinite(n.rp_t))
              return true;
            failure_ = "the residual is not finite (an ill-conditioned or singular system)";
            return false;
          }
        if (prm_.verbose)
          std::fprintf(stderr, "      stale factorisation: |R_u| = %.3e, |R_p| = %.3e (contraction %.3g)\n", n.ru_t,
                       n.rp_t, contraction(n, n.ru_t, n.rp_t));
        current_jacobian_step(n);
      }
    return false;
  }

  // False (failure_ says why) when the iteration makes no headway and a shorter time step is the
  // better remedy, and sooner: three steps in a row cut to a sliver by the compaction point, or a
  // residual no smaller than eight iterations ago.
  template <int dim>
  bool BiphasicSolver<dim>::making_headway(NewtonState &n)
  {
    n.short_steps = n.alpha < 1.0 / 32 ? n.short_steps + 1 : 0;
    if (n.short_steps == 3)
      {
        failure_ = "three Newton steps in a row had to be cut below 1/32 of their length: " + inadmissible_reason();
        return false;
      }
    n.residual_history.push_back(std::max(n.ru_t / scale_u_, n.rp_t / scale_p_));
    const std::size_t k = n.residual_history.size();
    if (k > 8 && !(n.residual_history[k - 1] < n.residual_history[k - 9]))
      {
        std::ostringstream s;
        s << "Newton stagnates: the residual is no smaller after 8 more iterations (relative "
          << n.residual_history[k - 1] << ")";
        failure_ = s.str();
        return false;
      }
    return true;
  }

  // The trial point becomes the iterate. Stale factors are given up at once when the residual grew,
  // and after two slow iterations in a row: one alone is often the first of a step, whose residual
  // is the part the predictor missed, and the mixing speeds up the next.
  template <int dim>
  void BiphasicSolver<dim>::take_step(NewtonState &n, const unsigned int iterations)
  {
    const double rate = contraction(n, n.ru_t, n.rp_t);
    if (prm_.verbose)
      std::fprintf(stderr, "    t = %.6g s  it %u  |R_u| = %.3e  |R_p| = %.3e  step %.3g  contraction %.3g%s\n",
                   time_ + dt_, iterations + 1, n.ru_t, n.rp_t, n.alpha, rate,
                   n.krylov ? "  (GMRES step)" : n.fresh ? "  (new factorisation)" : n.mixed ? "  (mixed)" : "");
    n.update *= n.alpha;
    n.mixing.moved(n.update);
    solution_ = n.trial;
    n.ru = n.ru_t;
    n.rp = n.rp_t;
    ++stats_.newton_iterations;
    n.slow_iterations = rate > prm_.max_contraction ? n.slow_iterations + 1 : 0;
    if (prm_.reuse_factorisation && (rate > 1 || n.slow_iterations == 2))
      factorisation_valid_ = false;
  }

  template <int dim>
  void BiphasicSolver<dim>::commit_step(const bool growth_window)
  {
    CellPoints<dim> points(fe_, cell_quadrature_);
    for (const auto &cell : dof_.active_cell_iterators())
      {
        points.reinit(cell, solution_);
        for (unsigned int q = 0; q < n_q_; ++q)
          {
            PointHistory &h = history_[cell->active_cell_index() * n_q_ + q];
            const Kinematics kin = points.kinematics(q, h.theta);
            const double p = points.pressure(q);
            if (growth_window) // the stimulus is integrated even at k_b = k_m = 0 (it drives the growth levels)
              {
                const GrowthPointState state{p, kin.Je_minus_one, h.Je_old_minus_one, dt_, h.biological,
                                             kin.be_minus_identity};
                h.stimulus_integral += dt_ * growth_.stimulus(state);
                if (growth_.grows())
                  h.theta += dt_ * growth_.rate(state); // Δϑ = Δt (k_b b(χ) + k_m Ξ_ref⟨Ξ/Ξ_ref⟩^γ), from the next step on
              }
            h.Je_old_minus_one = kin.Je_minus_one; // with the ϑ of this step (docs/model.md (M12): Je,n = J_n/ϑ_n³)
            h.Je = kin.Je;
            h.pressure = p;
          }
      }
  }

  template <int dim>
  bool BiphasicSolver<dim>::extrapolate(const double dt)
  {
    if (!prm_.extrapolate || !(last_dt_ > 0))
      return false;
    solution_.add(dt / last_dt_, last_change_);
    constraints_.distribute(solution_);
    return true;
  }

  template <int dim>
  bool BiphasicSolver<dim>::step(const double dt, const bool growth_window, unsigned int &iterations)
  {
    begin_step(time_ + dt, dt);
    // A failed attempt leaves no trace: the residual scales it raised (of a state far off) would
    // make every later residual look converged.
    const auto undo_attempt = [this, scale_u = scale_u_, scale_p = scale_p_]() {
      solution_ = solution_old_;
      scale_u_ = scale_u, scale_p_ = scale_p;
    };
    bool converged = false;
    if (extrapolate(dt))
      {
        converged = newton(iterations, true);
        if (!converged) // from the last state instead
          {
            undo_attempt();
            constraints_.distribute(solution_);
            unsigned int more = 0;
            converged = newton(more);
            iterations += more;
          }
      }
    else
      converged = newton(iterations);
    if (!converged)
      {
        undo_attempt();
        factorisation_valid_ = false;
        ++stats_.cutbacks;
        return false;
      }
    commit_step(growth_window);
    last_change_ = solution_;
    last_change_ -= solution_old_;
    last_dt_ = dt;
    time_ += dt;
    ++stats_.steps;
    return true;
  }

  template <int dim>
  void BiphasicSolver<dim>::run(const std::function<void(const BiphasicSolver<dim> &)> &at_output)
  {
    std::vector<double> outputs = scene_.output_times();
    outputs.push_back(scene_.end_time());
    std::sort(outputs.begin(), outputs.end());
    outputs.erase(std::unique(outputs.begin(), outputs.end()), outputs.end());

    const double end = scene_.end_time();
    const double eps = 1e-12 * std::max(1.0, end);
    double dt = std::min(prm_.time_step, prm_.max_time_step);
    std::size_t next = 0;
    while (next < outputs.size() && outputs[next] <= time_ + eps)
      ++next;

    unsigned int cutbacks_in_step = 0;
    while (next < outputs.size())
      {
        const double target = outputs[next];
        double length = std::min(dt, target - time_);
        if (target - (time_ + length) < 1e-3 * length) // land exactly on the output time
          length = target - time_;
        unsigned int iterations = 0;
        if (!step(length, scene_.growth_active(time_, time_ + length), iterations))
          {
            dt = 0.5 * length;
            // A state inadmissible before the step's Newton begins is no nearer admissible in a shorter step.
            if (!failed_at_start_)
              ++cutbacks_in_step;
            if (failed_at_start_ || cutbacks_in_step > prm_.max_cutbacks || dt < prm_.min_time_step)
              {
                std::ostringstream msg;
                msg << "Newton failed at t = " << time_ + length << " s after " << (cutbacks_in_step > 0 ? cutbacks_in_step - 1 : 0)
                    << " time-step cut-backs (step " << length << " s; minimum " << prm_.min_time_step
                    << " s): " << failure_;
                throw SolverFailure(msg.str());
              }
            continue;
          }
        cutbacks_in_step = 0;
        if (std::abs(time_ - target) <= eps)
          {
            time_ = target;
            ++next;
            if (at_output)
              at_output(*this);
          }
        if (prm_.adaptive_time_step && iterations <= prm_.easy_iterations && length >= dt * (1 - 1e-12))
          dt = std::min(dt * prm_.step_growth_factor, prm_.max_time_step);
      }
  }

  template <int dim>
  double BiphasicSolver<dim>::reaction(const types::boundary_id boundary, const unsigned int component) const
  {
    ComponentMask mask(fe_.n_components(), false);
    mask.set(component, true);
    const IndexSet dofs = DoFTools::extract_boundary_dofs(dof_, mask, {boundary});
    double sum = 0;
    for (const auto i : dofs)
      sum += internal_force_(i);
    return sum;
  }

  template class BiphasicSolver<2>;
  template class BiphasicSolver<3>;
} // namespace jointcal
