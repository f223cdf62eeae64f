// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/ResponseCycles.h"

#include "forward/ParameterFile.h"
#include "inverse/EvaluationPool.h"
#include "inverse/JournaledCache.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;

    std::vector<double> flat(const std::vector<dealii::Tensor<1, 3>> &v)
    {
      std::vector<double> x;
      for (const auto &t : v)
        x.insert(x.end(), {t[0], t[1], t[2]});
      return x;
    }

    json cycle_record(const CycleSummary &c, const HumerusCycleResult &r)
    {
      std::vector<double> points;
      for (const auto &p : r.surface.points)
        points.insert(points.end(), {p[0], p[1], p[2]});
      return {{"cycle", c.name},
              {"kb", c.kb},
              {"km", c.km},
              {"seconds", c.seconds},
              {"newton_iterations", c.newton_iterations},
              {"factorisations", c.factorisations},
              {"max_displacement_um", c.max_displacement_um},
              {"points", points},
              {"part", r.surface.part},
              {"displacement", flat(r.surface.displacement)},
              {"stimulus_integral", r.stimulus_integral},
              {"theta", r.theta},
              {"solution", r.solution}};
    }

    HumerusCycleResult cycle_from_record(const json &j, CycleSummary &c)
    {
      HumerusCycleResult r;
      const auto points = j.at("points").get<std::vector<double>>();
      const auto u = j.at("displacement").get<std::vector<double>>();
      r.surface.part = j.at("part").get<std::vector<dealii::types::boundary_id>>();
      for (std::size_t k = 0; k + 2 < points.size(); k += 3)
        {
          r.surface.points.emplace_back(points[k], points[k + 1], points[k + 2]);
          r.surface.displacement.push_back(dealii::Tensor<1, 3>({u[k], u[k + 1], u[k + 2]}));
        }
      r.stimulus_integral = j.at("stimulus_integral").get<std::vector<double>>();
      r.theta = j.value("theta", std::vector<double>{}); // journals before the biological profile: none
      r.solution = j.value("solution", std::vector<double>{});
      c.seconds = j.at("seconds").get<double>();
      c.newton_iterations = j.at("newton_iterations").get<unsigned int>();
      c.factorisations = j.at("factorisations").get<unsigned int>();
      c.max_displacement_um = j.at("max_displacement_um").get<double>();
      c.resumed = true;
      return r;
    }
    void print_done(const std::size_t k, const std::size_t n, const CycleSummary &c)
    {
      std::printf("cycle %zu/%zu (%s): %s %.1f s, %u Newton iterations, %u factorisations, largest |u| %.4g um\n", k + 1,
                  n, c.name.c_str(), c.resumed ? "from the journal;" : "", c.seconds, c.newton_iterations,
                  c.factorisations, c.max_displacement_um);
      std::fflush(stdout);
    }

    // Runs run(0 .. n−1) concurrently, one cycle per core of this rank (a cycle gains nothing from a second
    // thread: BENCHMARKS.md), journaling each record as soon as it is done. The first failure is
    // rethrown once every running cycle has ended; no cycle starts after it.
    std::vector<json> run_on_threads(const std::size_t n, const std::function<json(std::size_t)> &run,
                                     JournaledCache &cache)
    {
      std::vector<json> records(n);
      std::mutex done;
      std::atomic<std::size_t> next{0};
      std::exception_ptr failure;
      const auto work = [&]() {
        for (std::size_t i = next++; i < n; i = next++)
          try
            {
              json record = run(i);
              cache.store(record);
              const std::lock_guard<std::mutex> lock(done);
              records[i] = std::move(record);
            }
          catch (...)
            {
              const std::lock_guard<std::mutex> lock(done);
              if (!failure)
                failure = std::current_exception();
              next = n;
            }
      };
      const std::size_t cores = std::max(1u, dealii::MultithreadInfo::n_cores() / mpi_ranks()); // this rank's share
      const std::size_t threads = std::min(n, cores);
      std::vector<std::thread> pool;
      for (std::size_t t = 1; t < threads; ++t)
        pool.emplace_back(work);
      work();
      for (auto &t : pool)
        t.join();
      if (failure)
        std::rethrow_exception(failure);
      return records;
    }
  } // namespace

  namespace
  {
    // The cycles `summaries` names (their rates set), at the scene's loading: from the journal when
    // a run did them already, else run (over the ranks, or concurrently on this rank's cores) and
    // journaled. Every result is taken from its record, so it is the same wherever a cycle ran.
    std::vector<HumerusCycleResult> run_cycles(const HumerusCycleParameters &scene, const MaterialParameters &material,
                                               const GrowthParameters &growth, const SolverParameters &solver,
                                               EvaluationJournal *journal, const bool progress,
                                               std::vector<CycleSummary> &summaries, const bool over_ranks)
    {
      const std::size_t n = summaries.size();
      const std::vector<double> loading = loading_values(scene.loading); // keys the cycles of many loadings
      std::vector<HumerusCycleResult> results(n);
      std::vector<std::size_t> missing;
      JournaledCache cache(journal, {"cycle", "kb", "km", "loading"});
      for (std::size_t k = 0; k < n; ++k)
        {
          CycleSummary &c = summaries[k];
          const json key = {{"cycle", c.name}, {"kb", c.kb}, {"km", c.km}, {"loading", loading}};
          if (const JournaledCache::Entry *done = cache.find(key))
            {
              results[k] = cycle_from_record(done->record, c);
              if (progress)
                print_done(k, n, c);
            }
          else
            missing.push_back(k);
        }
      const auto run = [&](const std::size_t i) {
        CycleSummary c = summaries[missing[i]];
        if (progress)
          std::printf("cycle %zu/%zu (%s: k_b = %.3g 1/s, k_m = %.3g 1/(kPa s)) ...\n", missing[i] + 1, n,
                      c.name.c_str(), c.kb, c.km), std::fflush(stdout);
        GrowthParameters g = growth;
        g.biological_rate = c.kb, g.mechanical_rate = c.km;
        const HumerusCycleResult r = run_humerus_cycle(scene, material, g, solver);
        c.seconds = r.seconds, c.max_displacement_um = r.max_displacement_um;
        c.newton_iterations = r.statistics.newton_iterations, c.factorisations = r.statistics.factorisations;
        if (progress)
          print_done(missing[i], n, c);
        json record = cycle_record(c, r);
        record["loading"] = loading;
        return record;
      };
      const bool spread = over_ranks && mpi_ranks() > 1;
      std::vector<json> records;
      if (spread)
        records = spread_over_ranks(missing.size(), run);
      else
        records = run_on_threads(missing.size(), run, cache);
      for (std::size_t i = 0; i < missing.size(); ++i)
        {
          if (spread)
            cache.store(records[i]);
          results[missing[i]] = cycle_from_record(records[i], summaries[missing[i]]);
          summaries[missing[i]].resumed = false;
        }
      return results;
    }
  } // namespace

  GrowthResponse response_cycles(const HumerusCycleParameters &scene, const MaterialParameters &material,
                                 const GrowthParameters &growth, const SolverParameters &solver, const double kb,
                                 const double km, EvaluationJournal *journal, const bool progress,
                                 std::vector<CycleSummary> &summaries, const bool over_ranks)
  {
    summaries = {CycleSummary{"no growth", 0, 0}, CycleSummary{"biological", kb, 0}, CycleSummary{"mechanical", 0, km}};
    const std::vector<HumerusCycleResult> r =
      run_cycles(scene, material, growth, solver, journal, progress, summaries, over_ranks);
    return growth_response(r[0], r[1], kb, r[2], km, growth_window_seconds(HumerusCycleScene(scene)));
  }

  GrowthResponse response_at_loading(const GrowthResponse &base, const HumerusCycleParameters &scene,
                                     const MaterialParameters &material, const GrowthParameters &growth,
                                     const SolverParameters &solver, const double km, EvaluationJournal *journal,
                                     const bool progress, std::vector<CycleSummary> &summaries, const bool over_ranks)
  {
    summaries = {CycleSummary{"no growth", 0, 0}, CycleSummary{"mechanical", 0, km}};
    const std::vector<HumerusCycleResult> r =
      run_cycles(scene, material, growth, solver, journal, progress, summaries, over_ranks);
    return with_mechanical(base, r[0], r[1], km);
  }
} // namespace jointcal
