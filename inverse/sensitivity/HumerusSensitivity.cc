// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/HumerusSensitivity.h"

#include "forward/ParameterFile.h"
#include "forward/io/RunRecord.h"
#include "EmbeddedSensitivityRanges.h"
#include "inverse/EvaluationPool.h"
#include "inverse/humerus/ResponseCycles.h"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace jointcal
{
  namespace
  {
    const std::vector<std::string> rate_parameters = {"kb", "km", "horizon"};
    const std::vector<std::string> loading_parameters = {"K0", "mu", "lambda", "q_min", "q_max",
                                                         "radius_patch_radius", "ulna_patch_radius"};

    double value_or(const ParameterValues &p, const std::string &name, const double fallback)
    {
      const auto it = p.find(name);
      return it == p.end() ? fallback : it->second;
    }
  } // namespace

  HumerusSensitivity::HumerusSensitivity(const HumerusCycleParameters &scene, const HumerusConfiguration &c,
                                         const GrowthModelSettings &model, const double reference_kb,
                                         const double reference_km, const bool progress)
    : scene_(scene), configuration_(c), model_(model), reference_kb_(reference_kb), reference_km_(reference_km),
      progress_(progress)
  {
    scene_.validate();
    model_.validate();
    if (model_.fidelity == GrowthFidelity::epochs)
      throw InputError("option --level: the humerus scene has levels extrapolated (a) and equilibrium (b), not 'epochs'");
  }

  std::vector<std::string> HumerusSensitivity::parameters() const
  {
    std::vector<std::string> names = rate_parameters;
    names.insert(names.end(), loading_parameters.begin(), loading_parameters.end());
    return names;
  }

  std::vector<Observable> HumerusSensitivity::observables() const
  {
    std::vector<Observable> o;
    for (const char *group : {"control", "gsk101"})
      for (const auto &metric : fitted_metrics)
        o.push_back({std::string(group) + "_" + metric, metric.find("area") != std::string::npos ? "R^2" : "R^3"});
    o.push_back({"max_growth_stretch_minus_1", "1"});
    o.push_back({"max_displacement", "um"});
    return o;
  }

  HumerusSensitivity::Loading HumerusSensitivity::loading(const ParameterValues &p) const
  {
    Loading l{scene_, configuration_.material};
    l.material.initial_permeability = value_or(p, "K0", l.material.initial_permeability);
    l.material.shear_modulus = value_or(p, "mu", l.material.shear_modulus);
    l.material.lame_lambda = value_or(p, "lambda", l.material.lame_lambda);
    for (const LoadParameter &q : load_parameters()) // the ranges name only those of loading_parameters
      q.set(l.scene.loading, value_or(p, q.name, q.of(l.scene.loading)));
    return l;
  }

  std::string HumerusSensitivity::shared_work(const ParameterValues &p) const
  {
    const Loading l = loading(p);
    const auto &m = l.material;
    return nlohmann::json({m.initial_permeability, m.shear_modulus, m.lame_lambda, l.scene.loading.q_min_kPa, l.scene.loading.q_max_kPa,
                           l.scene.loading.radius_patch.angular_radius, l.scene.loading.ulna_patch.angular_radius})
      .dump();
  }

  const GrowthResponse &HumerusSensitivity::response(const ParameterValues &p) const
  {
    const std::string key = shared_work(p);
    if (const auto it = responses_.find(key); it != responses_.end())
      return *it->second;
    const Loading l = loading(p);
    l.material.validate();
    l.scene.validate();
    std::vector<CycleSummary> cycles;
    auto r = std::make_shared<const GrowthResponse>(response_cycles(l.scene, l.material, configuration_.growth,
                                                                    configuration_.solver, reference_kb_, reference_km_,
                                                                    nullptr, false, cycles));
    double seconds = 0;
    for (const auto &c : cycles)
      seconds += c.seconds;
    seconds_per_cycle_ = seconds / cycles.size();
    responses_.clear(); // one loading at a time: a task's points share it, and responses are large
    return *responses_.emplace(key, r).first->second;
  }

  std::vector<double> HumerusSensitivity::evaluate(const ParameterValues &p) const
  {
    const double kb = value_or(p, "kb", configuration_.growth.biological_rate);
    const double km = value_or(p, "km", configuration_.growth.mechanical_rate);
    GrowthModelSettings settings = model_;
    settings.horizon_cycles = value_or(p, "horizon", model_.horizon_cycles);
    if (!(kb >= 0) || !(km >= 0) || !std::isfinite(kb) || !std::isfinite(km))
      throw InputError("parameters kb, km: the growth rates must be finite and non-negative");
    const Loading l = loading(p);
    const GrowthResponse &r = response(p);
    const GrowthModel model(r, settings, l.scene, l.material, configuration_.growth, configuration_.solver);
    const SurfaceSample grown = model.grown_surface(kb, km);
    const ShapePrediction control = shape_metrics(grown, settings),
                          gsk101 = model.shape(kb, configuration_.growth.treated_mechanosensitivity * km);
    std::vector<double> y(control.metrics.begin(), control.metrics.end());
    y.insert(y.end(), gsk101.metrics.begin(), gsk101.metrics.end());
    const std::vector<double> increment = growth_increment(r, kb, km);
    y.push_back(settings.horizon_cycles * *std::max_element(increment.begin(), increment.end()));
    double largest = 0;
    for (const auto &u : grown.displacement)
      largest = std::max(largest, u.norm());
    y.push_back(largest);
    return y;
  }

  nlohmann::json HumerusSensitivity::inputs() const
  {
    nlohmann::json j = identity(model_, scene_, configuration_, reference_kb_, reference_km_);
    j["scene_name"] = "humerus";
    return j;
  }

  std::string HumerusSensitivity::default_ranges() const { return embedded_sensitivity_humerus_csv; }

  // Every rank r runs the response cycles of the r-th loading, the task the pool gives it first
  // (EvaluationPool.h: tasks in the order of first appearance, one per rank), and times them.
  std::string HumerusSensitivity::plan(const std::vector<ParameterValues> &points) const
  {
    std::vector<std::string> loadings;
    std::vector<std::size_t> first;
    for (std::size_t k = 0; k < points.size(); ++k)
      if (const std::string key = shared_work(points[k]); std::find(loadings.begin(), loadings.end(), key) == loadings.end())
        loadings.push_back(key), first.push_back(k);
    const unsigned int rank = mpi_rank(), ranks = mpi_ranks();
    if (progress_ && rank == 0)
      std::printf("  timing the response cycles of the first %zu loading(s), one per rank...\n",
                  std::min<std::size_t>(ranks, loadings.size())), std::fflush(stdout);
    double seconds = 0;
    if (rank < loadings.size())
      try
        {
          response(points[first[rank]]);
          seconds = seconds_per_cycle_;
        }
      catch (const std::exception &) // the evaluations of that loading will report it
        {
        }
    if (ranks > 1)
      seconds = dealii::Utilities::MPI::max(seconds, MPI_COMM_WORLD);
    const std::size_t rest = loadings.size() > ranks ? loadings.size() - ranks : 0;
    char text[256];
    std::snprintf(text, sizeof text, "%zu loading(s) x 3 response cycles = %zu cycles at %.1f s per cycle; the first "
                  "%zu done, the rest about %.0f s on %u rank(s)",
                  loadings.size(), 3 * loadings.size(), seconds, loadings.size() - rest,
                  3 * seconds * std::ceil(double(rest) / ranks), ranks);
    return text;
  }
} // namespace jointcal
