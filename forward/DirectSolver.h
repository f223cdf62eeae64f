// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Sparse LU with UMFPACK (SuiteSparse), for a matrix whose sparsity pattern never changes: the
// symbolic analysis is done once, each factorisation is numeric only, and solves skip UMFPACK's
// iterative refinement (Newton itself corrects what a solve leaves).

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace jointcal
{
  class DirectSolver
  {
  public:
    DirectSolver();
    ~DirectSolver();
    DirectSolver(const DirectSolver &) = delete;
    DirectSolver &operator=(const DirectSolver &) = delete;

    void factorise(const dealii::SparseMatrix<double> &matrix);
    // Solves A x = b in place (b in, x out).
    void solve(dealii::Vector<double> &b) const;
    bool factorised() const { return numeric_ != nullptr; }

  private:
    void analyse(const dealii::SparseMatrix<double> &matrix);
    void release_numeric();

    // Rows of A with sorted columns (UMFPACK reads them as the columns of Aᵀ).
    std::vector<int> starts_, columns_;
    std::vector<double> values_;
    std::vector<std::size_t> position_; // deal.II's entry k goes to values_[position_[k]]
    void *symbolic_ = nullptr, *numeric_ = nullptr;
    std::vector<double> control_;
    mutable std::vector<double> x_;
  };
} // namespace jointcal
