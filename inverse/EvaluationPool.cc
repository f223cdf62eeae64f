// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/EvaluationPool.h"

#include "forward/ParameterFile.h"
#include "forward/BiphasicSolver.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <cstdio>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;
    const MPI_Comm world = MPI_COMM_WORLD;

    PooledEvaluation from_record(const json &record, const bool resumed)
    {
      PooledEvaluation e;
      e.values = record.value("values", std::vector<double>{});
      e.error = record.value("error", "");
      e.seconds = record.value("seconds", 0.0);
      e.resumed = resumed, e.done = true;
      return e;
    }

    bool mpi_started()
    {
      int started = 0;
      MPI_Initialized(&started);
      return started;
    }
  } // namespace

  unsigned int mpi_rank() { return mpi_started() ? dealii::Utilities::MPI::this_mpi_process(world) : 0; }

  unsigned int mpi_ranks() { return mpi_started() ? dealii::Utilities::MPI::n_mpi_processes(world) : 1; }

  std::string on_root(const std::function<std::string()> &f)
  {
    json message;
    if (mpi_rank() == 0)
      try
        {
          message = {{"result", f()}};
        }
      catch (const InputError &e)
        {
          message = {{"input_error", e.what()}};
        }
      catch (const std::exception &e)
        {
          message = {{"error", e.what()}};
        }
    if (mpi_ranks() > 1)
      message = json::parse(dealii::Utilities::MPI::broadcast(world, message.dump(), 0));
    if (message.contains("input_error"))
      throw InputError(message["input_error"].get<std::string>());
    if (message.contains("error"))
      throw std::runtime_error(message["error"].get<std::string>());
    return message["result"].get<std::string>();
  }

  std::vector<json> spread_over_ranks(const std::size_t n, const std::function<json(std::size_t)> &f)
  {
    const unsigned int rank = mpi_rank(), ranks = mpi_ranks();
    // A failure is gathered like a result, so that every rank reaches the gather and then throws
    // the same error (the first by index): the ranks stay in step whatever a caller does next.
    json mine = json::array();
    for (std::size_t i = rank; i < n; i += ranks)
      try
        {
          mine.push_back(f(i));
        }
      catch (const InputError &e)
        {
          mine.push_back({{"spread_failure", e.what()}, {"input_error", true}});
        }
      catch (const std::exception &e)
        {
          mine.push_back({{"spread_failure", e.what()}, {"input_error", false}});
        }
    std::vector<json> all(n);
    const std::vector<std::string> parts =
      ranks > 1 ? dealii::Utilities::MPI::all_gather(world, mine.dump()) : std::vector<std::string>{mine.dump()};
    for (unsigned int r = 0; r < parts.size(); ++r)
      {
        const json part = json::parse(parts[r]);
        for (std::size_t k = 0; k < part.size(); ++k)
          all[r + k * ranks] = part[k];
      }
    for (const json &a : all)
      if (a.is_object() && a.contains("spread_failure"))
        {
          const std::string message = a["spread_failure"].get<std::string>();
          if (a["input_error"].get<bool>())
            throw InputError(message);
          throw SolverFailure(message);
        }
    return all;
  }

  EvaluationPool::EvaluationPool(const std::string &journal_path, const nlohmann::json &identity, const bool resume)
    : rank_(mpi_rank()), ranks_(mpi_ranks()),
      journal_path_(journal_path), journal_(journal_path, identity, resume), cache_(&journal_, {"key"})
  {}

  std::vector<PooledEvaluation> EvaluationPool::evaluate(const std::vector<json> &keys,
                                                         const std::vector<std::string> &groups,
                                                         const std::function<std::vector<double>(std::size_t)> &f,
                                                         const double max_seconds, const bool progress)
  {
    std::vector<PooledEvaluation> out(keys.size());
    // Tasks: the pending evaluations, those of one group together, in the order of first appearance.
    std::vector<std::vector<std::size_t>> tasks;
    std::map<std::string, std::size_t> task_of_group;
    std::map<std::string, std::size_t> first_of_key; // a key asked twice is evaluated once
    std::vector<std::pair<std::size_t, std::size_t>> copies;
    for (std::size_t i = 0; i < keys.size(); ++i)
      {
        if (const JournaledCache::Entry *e = cache_.find({{"key", keys[i]}}))
          {
            out[i] = from_record(e->record, e->resumed);
            continue;
          }
        const std::string key = keys[i].dump();
        if (const auto c = first_of_key.find(key); c != first_of_key.end())
          {
            copies.emplace_back(i, c->second);
            continue;
          }
        first_of_key[key] = i;
        const std::string g = groups.empty() ? std::string() : groups[i];
        if (g.empty() || !task_of_group.count(g))
          {
            if (!g.empty())
              task_of_group[g] = tasks.size();
            tasks.emplace_back();
          }
        tasks[g.empty() ? tasks.size() - 1 : task_of_group[g]].push_back(i);
      }

    std::size_t pending = 0, finished = 0;
    for (const auto &t : tasks)
      pending += t.size();
    dealii::Timer timer;
    double last_report = 0;
    std::size_t per_rank = 1; // tasks per rank in a round: rank 0's choice, broadcast
    for (std::size_t start = 0; start < tasks.size();)
      {
        const double round_start = timer.wall_time();
        const std::size_t round = std::min(tasks.size() - start, per_rank * ranks_);
        // One task per call: its evaluations' records, on whichever rank spread_over_ranks gives it.
        const std::vector<json> done = spread_over_ranks(round, [&](const std::size_t t) {
          json records = json::array();
          for (const std::size_t i : tasks[start + t])
            {
              dealii::Timer one;
              json record = {{"key", keys[i]}};
              try
                {
                  record["values"] = f(i);
                }
              catch (const std::exception &e)
                {
                  record["error"] = e.what();
                }
              record["seconds"] = one.wall_time();
              records.push_back(record);
            }
          return records;
        });
        std::vector<json> journaled;
        for (std::size_t t = 0; t < round; ++t)
          for (std::size_t k = 0; k < tasks[start + t].size(); ++k)
            {
              out[tasks[start + t][k]] = from_record(cache_.store(done[t][k], false).record, false);
              journaled.push_back(done[t][k]);
            }
        journal_.append_all(journaled);
        finished += journaled.size();
        start += round;
        const double now = timer.wall_time();
        if (now - round_start < 1.0 && per_rank < (std::size_t(1) << 16))
          per_rank *= 2;
        if (ranks_ > 1)
          per_rank = dealii::Utilities::MPI::broadcast(world, per_rank, 0);
        if (progress && root() && (now - last_report > 2 || start == tasks.size()))
          {
            last_report = now;
            std::printf("  evaluations %zu/%zu done (%zu from the journal), %.1f s, ETA %.0f s\n",
                        finished + keys.size() - pending, keys.size(), keys.size() - pending - copies.size(), now,
                        now / finished * (pending - finished));
            std::fflush(stdout);
          }
        // The time limit is rank 0's decision, so that every rank stops after the same round.
        bool stop = now > max_seconds && start < tasks.size();
        if (ranks_ > 1)
          stop = dealii::Utilities::MPI::broadcast(world, stop, 0);
        if (stop)
          break;
      }
    for (const auto &[copy, original] : copies)
      out[copy] = out[original];
    return out;
  }
} // namespace jointcal
