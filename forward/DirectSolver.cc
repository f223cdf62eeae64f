// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/DirectSolver.h"

#include <suitesparse/umfpack.h>

#include <algorithm>
#include <limits>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>

namespace jointcal
{
  namespace
  {
    void check(int status, const char *what)
    {
      if (status != UMFPACK_OK)
        throw std::runtime_error(
          std::string("UMFPACK ") + what + " failed with status " + std::to_string(status) +
          (status == UMFPACK_WARNING_singular_matrix ? " (singular matrix: a support or drainage condition is missing)"
           : status == UMFPACK_ERROR_out_of_memory   ? " (out of memory: the factors do not fit)"
                                                     : ""));
    }

    // What UMFPACK calls keeps state in globals, so that two threads must not be in it at once:
    // METIS (the symbolic analysis) its random state, which would change the ordering and with it
    // the results in their last digits; the BLAS of the numeric factorisation (Debian's
    // single-threaded OpenBLAS is not safe to call from two threads: concurrent response cycles gave
    // different results from run to run). Solves call no BLAS and run concurrently.
    std::mutex &shared_state()
    {
      static std::mutex m;
      return m;
    }
  } // namespace

  DirectSolver::DirectSolver() : control_(UMFPACK_CONTROL)
  {
    umfpack_di_defaults(control_.data());
    control_[UMFPACK_IRSTEP] = 0;
    control_[UMFPACK_ORDERING] = UMFPACK_ORDERING_METIS;
  }

  DirectSolver::~DirectSolver()
  {
    release_numeric();
    if (symbolic_)
      umfpack_di_free_symbolic(&symbolic_);
  }

  void DirectSolver::release_numeric()
  {
    if (numeric_)
      umfpack_di_free_numeric(&numeric_);
    numeric_ = nullptr;
  }

  void DirectSolver::analyse(const dealii::SparseMatrix<double> &A)
  {
    const std::size_t n = A.m();
    // 32-bit indices: the factors' index patterns take half the memory, and a solve, which is
    // memory-bound, reads less.
    if (A.n_nonzero_elements() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("the matrix has " + std::to_string(A.n_nonzero_elements()) +
                               " entries, more than UMFPACK's 32-bit indices can hold");
    starts_.assign(n + 1, 0);
    columns_.clear();
    position_.clear();
    for (std::size_t row = 0; row < n; ++row)
      {
        std::vector<std::pair<int, std::size_t>> entries; // (column, deal.II entry index)
        std::size_t k = position_.size();
        for (auto it = A.begin(row); it != A.end(row); ++it, ++k)
          entries.emplace_back(it->column(), k);
        std::sort(entries.begin(), entries.end());
        position_.resize(k);
        for (const auto &[column, index] : entries)
          {
            position_[index] = columns_.size();
            columns_.push_back(column);
          }
        starts_[row + 1] = columns_.size();
      }
    // The analysis reads the values too (its choice of strategy looks at the diagonal).
    values_.assign(columns_.size(), 0.0);
    std::size_t k = 0;
    for (auto it = A.begin(); it != A.end(); ++it, ++k)
      values_[position_[k]] = it->value();
    std::vector<double> info(UMFPACK_INFO);
    const std::lock_guard<std::mutex> lock(shared_state());
    check(umfpack_di_symbolic(n, n, starts_.data(), columns_.data(), values_.data(), &symbolic_, control_.data(),
                              info.data()),
          "symbolic analysis");
  }

  void DirectSolver::factorise(const dealii::SparseMatrix<double> &A)
  {
    if (!symbolic_)
      analyse(A);
    std::size_t k = 0;
    for (auto it = A.begin(); it != A.end(); ++it, ++k)
      values_[position_[k]] = it->value();
    release_numeric();
    std::vector<double> info(UMFPACK_INFO);
    const std::lock_guard<std::mutex> lock(shared_state());
    check(umfpack_di_numeric(starts_.data(), columns_.data(), values_.data(), symbolic_, &numeric_, control_.data(),
                             info.data()),
          "numeric factorisation");
  }

  void DirectSolver::solve(dealii::Vector<double> &b) const
  {
    x_.resize(b.size());
    std::vector<double> info(UMFPACK_INFO);
    // The stored arrays are Aᵀ in compressed columns, so A x = b is UMFPACK's transposed system.
    check(umfpack_di_solve(UMFPACK_At, starts_.data(), columns_.data(), values_.data(), x_.data(), b.begin(),
                           numeric_, control_.data(), info.data()),
          "solve");
    std::copy(x_.begin(), x_.end(), b.begin());
  }
} // namespace jointcal
