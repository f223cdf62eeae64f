// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Time stepping, Newton and linear-solver controls of the biphasic solver.

#include <deal.II/base/parameter_handler.h>

namespace jointcal
{
  struct SolverParameters
  {
    // Time stepping [s]
    double time_step = 0.01;
    bool adaptive_time_step = true;
    double min_time_step = 1e-8;
    double max_time_step = 1e30;
    double step_growth_factor = 1.5;      // after an easy step
    unsigned int easy_iterations = 4;     // a step converged within this many iterations is easy
    unsigned int max_cutbacks = 12;       // halvings of one step before giving up
    // Start each step's Newton from the last step's rate of change, u_n + (Δt/Δt_{n-1})(u_n − u_{n-1}),
    // instead of from u_n (a step whose Newton fails from there is retried from u_n).
    bool extrapolate = true;

    // Newton
    unsigned int max_newton_iterations = 25;
    double residual_tolerance = 1e-10;    // relative to the characteristic residual of the run
    unsigned int max_line_search_halvings = 12;
    bool residual_line_search = false;    // also halve (up to 4 times) a fresh step that increases the residual
    // Modified Newton: keep the factorised Jacobian across iterations and time steps while
    // the residual contracts at least by this factor per iteration; refactorise otherwise.
    bool reuse_factorisation = false;
    double max_contraction = 0.5;         // (a stale step that does not contract at all gets a GMRES step, below)
    // When stale factors stop contracting, first try the current Jacobian's Newton step by GMRES with
    // the stale factors as preconditioner (an assembly and a few solves instead of a factorisation).
    // Stale steps mixed with this many previous ones (Anderson acceleration; 0: plain modified Newton).
    unsigned int anderson_depth = 3;
    unsigned int krylov_iterations = 20;  // 0: refactorise at once
    double krylov_tolerance = 1e-6;       // relative to the right-hand side

    bool verbose = false;                 // print every Newton iteration to stderr

    unsigned int quadrature_order = 3;    // Gauss points per direction (the paper's choice)
    unsigned int displacement_degree = 2; // Q2–Q1 Taylor–Hood

    // The entries of this section with `defaults` as their defaults (a file then changes only what it sets).
    static void declare(dealii::ParameterHandler &prm, const SolverParameters &defaults);
    static void declare(dealii::ParameterHandler &prm) { declare(prm, SolverParameters()); }
    void parse(dealii::ParameterHandler &prm);
    void validate() const;
  };
} // namespace jointcal
