#include "forward/BiphasicSolver.h"

#include <deal.II/base/work_stream.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace jointcal
{
  using namespace dealii;

  BiphasicSolver::BiphasicSolver(const Scene &scene, const MaterialParameters &material,
                                 const GrowthParameters &growth, const SolverParameters &solver)
    : scene_(scene)
    , material_(material, growth)
    , growth_(make_growth_law(growth))
    , prm_(solver)
    , fe_(FE_Q<3>(solver.displacement_degree), 3, FE_Q<3>(solver.displacement_degree - 1), 1)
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
    DoFRenumbering::component_wise(dof_, std::vector<unsigned int>{0, 0, 0, 1});
    n_u_ = DoFTools::count_dofs_per_fe_block(dof_, std::vector<unsigned int>{0, 0, 0, 1})[0];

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

    for (auto *v : {&solution_, &solution_old_, &residual_, &internal_force_, &nodal_forces_, &magnitude_})
      v->reinit(dof_.n_dofs());
    history_.resize(tria_.n_active_cells() * n_q_);
  }

  namespace
  {
    struct ScratchData
    {
      FEValues<3> fe_values;
      FEFaceValues<3> face_values;
      std::vector<Tensor<2, 3>> grad_u;
      std::vector<double> p;
      std::vector<Tensor<1, 3>> grad_p;
      std::vector<Tensor<1, 3>> grad_x; // spatial shape-function gradients ∇ₓN_i
      std::vector<double> value;        // N_i
      std::vector<unsigned int> component;

      ScratchData(const FiniteElement<3> &fe, const Quadrature<3> &qc, const Quadrature<2> &qf)
        : fe_values(fe, qc, update_values | update_gradients | update_JxW_values)
        , face_values(fe, qf, update_values | update_quadrature_points | update_normal_vectors | update_JxW_values)
        , grad_u(qc.size()), p(qc.size()), grad_p(qc.size())
        , grad_x(fe.n_dofs_per_cell()), value(fe.n_dofs_per_cell()), component(fe.n_dofs_per_cell())
      {
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          component[i] = fe.system_to_component_index(i).first;
      }
      ScratchData(const ScratchData &s)
        : ScratchData(s.fe_values.get_fe(), s.fe_values.get_quadrature(), s.face_values.get_quadrature()) {}
    };

    struct CopyData
    {
      FullMatrix<double> matrix;
      Vector<double> rhs;
      std::vector<types::global_dof_index> dofs;
      bool admissible = true;
      explicit CopyData(unsigned int n) : matrix(n, n), rhs(n), dofs(n) {}
    };
  } // namespace

  bool BiphasicSolver::assemble(const Vector<double> &state, const bool with_jacobian)
  {
    Timer timer;
    const FEValuesExtractors::Vector u(0);
    const FEValuesExtractors::Scalar pe(pressure_component);
    const double dt = dt_, t = time_ + dt_;
    const unsigned int n = fe_.n_dofs_per_cell();
    bool admissible = true;

    if (with_jacobian)
      jacobian_ = 0;
    residual_ = 0;
    internal_force_ = 0;
    magnitude_ = 0;

    auto worker = [&](const typename DoFHandler<3>::active_cell_iterator &cell, ScratchData &s, CopyData &c) {
      c.matrix = 0;
      c.rhs = 0;
      c.admissible = true;
      cell->get_dof_indices(c.dofs);
      s.fe_values.reinit(cell);
      s.fe_values[u].get_function_gradients(state, s.grad_u);
      s.fe_values[pe].get_function_values(state, s.p);
      s.fe_values[pe].get_function_gradients(state, s.grad_p);
      const auto &comp = s.component;

      for (unsigned int q = 0; q < n_q_; ++q)
        {
          const PointHistory &h = history_[cell->active_cell_index() * n_q_ + q];
          const Kinematics kin(s.grad_u[q], h.theta);
          const double theta = h.theta, J = kin.J, Je = kin.Je;
          if (!material_.admissible(Je))
            {
              c.admissible = false;
              return;
            }
          const Tensor<2, 3> FinvT = transpose(invert(kin.F));
          const StressState st = material_.stress(kin, s.p[q]);
          const double g = material_.growth_weight(theta);
          const double k = material_.permeability(Je), dk = material_.permeability_derivative(Je);
          const Tensor<1, 3> grad_x_p = FinvT * s.grad_p[q];
          const Tensor<1, 3> flux = dt * J * k * grad_x_p; // −Δt J w
          const double JxW = s.fe_values.JxW(q);

          for (unsigned int i = 0; i < n; ++i)
            {
              s.grad_x[i] = FinvT * s.fe_values.shape_grad(i, q);
              s.value[i] = s.fe_values.shape_value(i, q);
            }

          // Residual: momentum (eq. 5) and Δt × mass balance (eq. 6, storage weighted by g_ϑ).
          for (unsigned int i = 0; i < n; ++i)
            if (comp[i] < 3)
              c.rhs(i) += (st.tau * s.grad_x[i])[comp[i]] * JxW;
            else
              c.rhs(i) += (s.value[i] * g * (kin.Je_minus_one - h.Je_old_minus_one) + s.grad_x[i] * flux) * JxW;

          if (!with_jacobian)
            continue;

          const double dkJ = dt * J * (k + dk * Je); // Δt d(Jk)/d(tr l)
          const double kJ = dt * J * k;
          for (unsigned int i = 0; i < n; ++i)
            {
              const Tensor<1, 3> &gi = s.grad_x[i];
              if (comp[i] < 3)
                {
                  const unsigned int a = comp[i];
                  const Tensor<1, 3> bgi = st.shear_weight * (st.be * gi);
                  for (unsigned int j = 0; j <= i; ++j)
                    if (comp[j] < 3)
                      {
                        const Tensor<1, 3> &lj = s.grad_x[j];
                        const unsigned int b = comp[j];
                        // g_ϑμ δ_ab ∇N_i·b_e·∇N_j + c (∇N_i)_a (∇N_j)_b − σ_iso (∇N_j)_a (∇N_i)_b
                        double v = st.volumetric * gi[a] * lj[b] - st.isotropic * lj[a] * gi[b];
                        if (a == b)
                          v += bgi * lj;
                        c.matrix(i, j) += v * JxW;
                      }
                    else // ∂R_u/∂p = −J (∇ₓN_i)_a N_j
                      c.matrix(i, j) -= J * gi[a] * s.value[j] * JxW;
                  for (unsigned int j = i + 1; j < n; ++j)
                    if (comp[j] == pressure_component)
                      c.matrix(i, j) -= J * gi[a] * s.value[j] * JxW;
                }
              else
                for (unsigned int j = 0; j < n; ++j)
                  {
                    const Tensor<1, 3> &lj = s.grad_x[j];
                    if (comp[j] < 3)
                      {
                        const unsigned int b = comp[j];
                        // storage g_ϑ Je tr(l) and the Darcy term's dependence on F
                        const double v = s.value[i] * g * Je * lj[b] + dkJ * lj[b] * (gi * grad_x_p) -
                                         kJ * (gi[b] * (lj * grad_x_p) + (lj * gi) * grad_x_p[b]);
                        c.matrix(i, j) += v * JxW;
                      }
                    else
                      c.matrix(i, j) += kJ * (gi * lj) * JxW;
                  }
            }
        }

      // The symmetric displacement block was filled below the diagonal only.
      if (with_jacobian)
        for (unsigned int i = 0; i < n; ++i)
          if (comp[i] < 3)
            for (unsigned int j = i + 1; j < n; ++j)
              if (comp[j] < 3)
                c.matrix(i, j) = c.matrix(j, i);

      // Dead traction on loaded faces.
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && scene_.is_loaded(cell->face(f)->boundary_id()))
          {
            const auto id = cell->face(f)->boundary_id();
            s.face_values.reinit(cell, f);
            for (unsigned int q = 0; q < face_quadrature_.size(); ++q)
              {
                const Tensor<1, 3> T =
                  scene_.traction(s.face_values.quadrature_point(q), s.face_values.normal_vector(q), id, t);
                for (unsigned int i = 0; i < n; ++i)
                  if (comp[i] < 3)
                    c.rhs(i) -= s.face_values.shape_value(i, q) * T[comp[i]] * s.face_values.JxW(q);
              }
          }
    };

    auto copier = [&](const CopyData &c) {
      if (!c.admissible)
        admissible = false;
      if (!admissible)
        return;
      if (with_jacobian)
        update_constraints_.distribute_local_to_global(c.matrix, c.rhs, c.dofs, jacobian_, residual_);
      else
        update_constraints_.distribute_local_to_global(c.rhs, c.dofs, residual_);
      internal_force_.add(c.dofs, c.rhs);
      for (unsigned int i = 0; i < n; ++i)
        magnitude_(c.dofs[i]) += std::abs(c.rhs(i));
    };

    WorkStream::run(dof_.begin_active(), dof_.end(), worker, copier,
                    ScratchData(fe_, cell_quadrature_, face_quadrature_), CopyData(n));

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

  void BiphasicSolver::factorise()
  {
    Timer timer;
    direct_.factorise(jacobian_);
    factorisation_valid_ = true;
    factorised_dt_ = dt_;
    ++stats_.factorisations;
    stats_.factorisation_seconds += timer.wall_time();
  }

  void BiphasicSolver::solve_linear(Vector<double> &update)
  {
    Timer timer;
    direct_.solve(update);
    update_constraints_.distribute(update);
    stats_.solve_seconds += timer.wall_time();
  }

  void BiphasicSolver::residual_norms(const Vector<double> &r, double &ru, double &rp) const
  {
    ru = rp = 0;
    for (types::global_dof_index i = 0; i < r.size(); ++i)
      (i < n_u_ ? ru : rp) += r(i) * r(i);
    ru = std::sqrt(ru);
    rp = std::sqrt(rp);
  }

  void BiphasicSolver::begin_step(const double t_new, const double dt)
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

  bool BiphasicSolver::newton(unsigned int &iterations)
  {
    const bool reuse = prm_.reuse_factorisation;
    bool jacobian_here = !factorisation_reusable();
    iterations = 0;
    if (!assemble(solution_, jacobian_here))
      return false;

    double ru, rp;
    residual_norms(residual_, ru, rp);
    scale_u_ = std::max(scale_u_, ru);
    scale_p_ = std::max(scale_p_, rp);
    const double tol = prm_.residual_tolerance;
    // Converged when each block is below the tolerance relative to the largest residual or
    // term size of that block seen in the run.
    const auto converged = [&](double a, double b) { return a <= tol * scale_u_ && b <= tol * scale_p_; };
    // Contraction: the worst ratio new/old over the blocks that are not converged yet.
    const auto contraction = [&](double a, double b) {
      double c = 0;
      if (ru > tol * scale_u_)
        c = std::max(c, a / ru);
      if (rp > tol * scale_p_)
        c = std::max(c, b / rp);
      return c;
    };

    Vector<double> update(dof_.n_dofs()), trial(dof_.n_dofs()), current_residual(dof_.n_dofs());
    for (;; ++iterations)
      {
        if (converged(ru, rp))
          return true;
        if (iterations == prm_.max_newton_iterations)
          return false;

        bool fresh = false;
        const auto refresh = [&]() {
          if (!jacobian_here)
            assemble(solution_, true);
          factorise();
          jacobian_here = false;
          fresh = true;
        };
        if (!factorisation_reusable())
          refresh();
        current_residual = residual_;
        update = residual_;
        update *= -1.0;
        solve_linear(update);

        // Backtracking keeps every quadrature point on the admissible side of the compaction
        // point. A stale factorisation whose step does not contract is replaced at once.
        double alpha = 1.0, ru_t = 0, rp_t = 0;
        bool accepted = false;
        for (unsigned int halvings = 0; halvings <= prm_.max_line_search_halvings;)
          {
            trial = solution_;
            trial.add(alpha, update);
            const bool assemble_matrix = !reuse && alpha == 1.0;
            if (assemble(trial, assemble_matrix))
              {
                residual_norms(residual_, ru_t, rp_t);
                if (fresh || contraction(ru_t, rp_t) < 1.0 || converged(ru_t, rp_t))
                  {
                    accepted = std::isfinite(ru_t) && std::isfinite(rp_t);
                    jacobian_here = assemble_matrix;
                    break;
                  }
                // stale factors, no contraction: refactorise at the current point, new direction
                residual_ = current_residual;
                jacobian_here = false;
                refresh();
                update = current_residual;
                update *= -1.0;
                solve_linear(update);
                alpha = 1.0;
                continue;
              }
            if (prm_.verbose)
              std::fprintf(stderr, "      step %.3g crosses the compaction point: halved\n", alpha);
            alpha *= 0.5;
            ++halvings;
            ++stats_.line_search_halvings;
          }
        if (!accepted)
          {
            if (prm_.verbose)
              std::fprintf(stderr, "    t = %.6g s  it %u  no admissible step (|R_u| = %.3e, |R_p| = %.3e)\n",
                           time_ + dt_, iterations + 1, ru, rp);
            return false;
          }

        const double rate = contraction(ru_t, rp_t);
        if (prm_.verbose)
          std::fprintf(stderr, "    t = %.6g s  it %u  |R_u| = %.3e  |R_p| = %.3e  step %.3g  contraction %.3g%s\n",
                       time_ + dt_, iterations + 1, ru_t, rp_t, alpha, rate, fresh ? "  (new factorisation)" : "");
        solution_ = trial;
        ru = ru_t;
        rp = rp_t;
        ++stats_.newton_iterations;
        if (reuse && rate > prm_.max_contraction)
          factorisation_valid_ = false;
      }
  }

  void BiphasicSolver::commit_step(const bool grow)
  {
    FEValues<3> fe_values(fe_, cell_quadrature_, update_values | update_gradients);
    const FEValuesExtractors::Vector u(0);
    const FEValuesExtractors::Scalar pe(pressure_component);
    std::vector<Tensor<2, 3>> grad_u(n_q_);
    std::vector<double> p(n_q_);
    for (const auto &cell : dof_.active_cell_iterators())
      {
        fe_values.reinit(cell);
        fe_values[u].get_function_gradients(solution_, grad_u);
        fe_values[pe].get_function_values(solution_, p);
        for (unsigned int q = 0; q < n_q_; ++q)
          {
            PointHistory &h = history_[cell->active_cell_index() * n_q_ + q];
            const Kinematics kin(grad_u[q], h.theta);
            if (grow)
              {
                const GrowthPointState state{p[q], kin.Je_minus_one, h.Je_old_minus_one, dt_};
                h.stimulus_integral += dt_ * growth_.stimulus(state);
                h.theta += dt_ * growth_.rate(state); // Δϑ = Δt (k_b + k_m⟨Ξ⟩), used from the next step on
              }
            h.Je_old_minus_one = kin.Je_minus_one; // with the ϑ of this step (MODEL.md: Je,n = J_n/ϑ_n³)
            h.Je = kin.Je;
            h.pressure = p[q];
          }
      }
  }

  void BiphasicSolver::run(const std::function<void(const BiphasicSolver &)> &at_output)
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
        double step = std::min(dt, target - time_);
        if (target - (time_ + step) < 1e-3 * step) // land exactly on the output time
          step = target - time_;
        begin_step(time_ + step, step);
        unsigned int iterations = 0;
        if (!newton(iterations))
          {
            solution_ = solution_old_;
            factorisation_valid_ = false;
            ++stats_.cutbacks;
            dt = 0.5 * step;
            if (++cutbacks_in_step > prm_.max_cutbacks || dt < prm_.min_time_step)
              {
                std::ostringstream msg;
                msg << "Newton failed at t = " << time_ + step << " s after " << cutbacks_in_step - 1
                    << " time-step cut-backs (step " << step << " s; minimum " << prm_.min_time_step
                    << " s): the load or growth drives the tissue to its compaction point or beyond what the solver can follow";
                throw SolverFailure(msg.str());
              }
            continue;
          }
        cutbacks_in_step = 0;
        commit_step(growth_.grows() && scene_.growth_active(time_, time_ + step));
        time_ += step;
        ++stats_.steps;
        if (std::abs(time_ - target) <= eps)
          {
            time_ = target;
            ++next;
            if (at_output)
              at_output(*this);
          }
        if (prm_.adaptive_time_step && iterations <= prm_.easy_iterations && step >= dt * (1 - 1e-12))
          dt = std::min(dt * prm_.step_growth_factor, prm_.max_time_step);
      }
  }

  double BiphasicSolver::reaction(const types::boundary_id boundary, const unsigned int component) const
  {
    ComponentMask mask(fe_.n_components(), false);
    mask.set(component, true);
    const IndexSet dofs = DoFTools::extract_boundary_dofs(dof_, mask, {boundary});
    double sum = 0;
    for (const auto i : dofs)
      sum += internal_force_(i);
    return sum;
  }
} // namespace jointcal
