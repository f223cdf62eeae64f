// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Independent forward evaluations, journaled and spread over MPI ranks.
//
// Each evaluation is named by a key (the complete JSON of its inputs besides the journal's
// identity) and is a pure function of it, so any rank can do it and the result is the same for
// any number of ranks. Work goes out in rounds of one task per rank (a task: the evaluations that
// share costly work, kept on one rank); after each round every rank has every result and rank 0
// alone appends them to the journal, so an interruption loses at most one round and a resumed run,
// on any number of ranks, repeats no finished evaluation. Cheap tasks go out several per rank and
// round (doubling while a round takes under a second), so that the journal's writes stay few.

#include "inverse/EvaluationJournal.h"
#include "inverse/JournaledCache.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace jointcal
{
  struct PooledEvaluation
  {
    std::vector<double> values;
    std::string error;     // the model's message when it failed; empty when it did not
    bool resumed = false;  // read back from the journal
    double seconds = 0;
    bool done = false;     // false: not reached (time limit)
  };

  class EvaluationPool
  {
  public:
    // The journal at journal_path with the given identity (written by rank 0); resume reads it back.
    EvaluationPool(const std::string &journal_path, const nlohmann::json &identity, bool resume);

    unsigned int rank() const { return rank_; }
    unsigned int ranks() const { return ranks_; }
    bool root() const { return rank_ == 0; }
    std::size_t journaled() const { return cache_.resumed(); }
    const std::string &journal_path() const { return journal_path_; }

    // Evaluates f(i) for every key i not in the journal. groups[i] (may be empty) keeps tasks
    // together; progress (rank 0) after every round; no round starts after max_seconds (may be infinite), but the
    // first always runs.
    std::vector<PooledEvaluation> evaluate(const std::vector<nlohmann::json> &keys,
                                           const std::vector<std::string> &groups,
                                           const std::function<std::vector<double>(std::size_t)> &f,
                                           double max_seconds, bool progress);

  private:
    unsigned int rank_ = 0, ranks_ = 1;
    std::string journal_path_;
    EvaluationJournal journal_;
    JournaledCache cache_; // by "key"
  };

  // f(i) for every i < n spread over the MPI ranks (rank r does the i with i mod ranks = r); every
  // rank gets every result, in order. Every rank must call it.
  std::vector<nlohmann::json> spread_over_ranks(std::size_t n, const std::function<nlohmann::json(std::size_t)> &f);

  // This process's MPI rank and the number of ranks: 0 and 1 when MPI was not started (main.cc
  // starts it only for the commands that use it).
  unsigned int mpi_rank();
  unsigned int mpi_ranks();

  // Runs f on rank 0; an exception there is raised on every rank with the same message (so that no
  // rank waits for a broadcast that never comes). Returns f's string result on every rank.
  std::string on_root(const std::function<std::string()> &f);
} // namespace jointcal
