// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/humerus/GrowthModel.h"

#include "forward/ParameterFile.h"
#include "forward/io/InputIdentity.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/InterpolatedMap.h"
#include "forward/morphometrics/SurfaceInput.h"

#include <deal.II/base/timer.h>

#include <cmath>

namespace jointcal
{
  void GrowthModelSettings::validate() const
  {
    if (epochs == 0)
      throw InputError("option --epochs: at least one epoch");
    if (!(horizon_cycles > 0) || !std::isfinite(horizon_cycles))
      throw InputError("option --horizon: the horizon S must be a positive number of cycles");
    if (lattice < 2)
      throw InputError("option --lattice: at least 2 samples per quadrilateral edge");
  }

  nlohmann::json identity(const GrowthModelSettings &model, const HumerusCycleParameters &scene,
                          const HumerusConfiguration &c, const double reference_kb, const double reference_km)
  {
    const auto &map = model.map;
    return {{"scene", identity(scene)},
            {"configuration", identity(c)},
            {"reference_rates", {{"kb_per_s", reference_kb}, {"km_per_kPa_s", reference_km}}},
            {"model", {{"fidelity", word(growth_fidelities(), model.fidelity)},
                       {"horizon_cycles", model.horizon_cycles},
                       {"epochs", model.epochs},
                       {"lattice", model.lattice},
                       {"map", {{"trim_fraction", map.trim_fraction},
                                {"shaft_height", map.shaft_height},
                                {"cylinder_loss", word(cylinder_losses(), map.cylinder_loss)},
                                {"frame_radius", map.frame.radius}}}}}};
  }

  ShapePrediction shape_metrics(const SurfaceSample &surface, const GrowthModelSettings &s)
  {
    std::vector<dealii::Point<3>> vertices = surface.points;
    for (std::size_t k = 0; k < vertices.size(); ++k)
      vertices[k] += surface.displacement[k];
    rotate_half_turn_about_z(vertices); // FE frame → the aligned frame of the metrics
    ShapePrediction p;
    p.map = interpolated_surface_map(vertices, surface_quads(surface), s.lattice, s.map);
    p.metrics = fitted_metric_values(epicondyle_metrics(p.map));
    return p;
  }

  GrowthModel::GrowthModel(GrowthResponse response, const GrowthModelSettings &settings,
                           const HumerusCycleParameters &scene, const MaterialParameters &material,
                           const GrowthParameters &growth, const SolverParameters &solver)
    : response_(std::move(response)), settings_(settings), scene_(scene), material_(material), growth_(growth),
      solver_(solver)
  {
    settings_.validate();
  }

  SurfaceSample GrowthModel::grown_surface(const double kb, const double km) const
  {
    if (settings_.fidelity == GrowthFidelity::extrapolated)
      return extrapolated_shape(response_, kb, km, settings_.horizon_cycles);
    if (settings_.fidelity == GrowthFidelity::equilibrium)
      return grown_equilibrium(scene_, material_, growth_, solver_, growth_increment(response_, kb, km),
                               settings_.horizon_cycles, extrapolated_dofs(response_, kb, km, settings_.horizon_cycles))
        .surface;
    return growth_epochs(scene_, material_, growth_, solver_, kb, km, settings_.horizon_cycles, settings_.epochs).surface;
  }

  ShapePrediction GrowthModel::shape(const double kb, const double km) const
  {
    dealii::Timer timer;
    ShapePrediction p = shape_metrics(grown_surface(kb, km), settings_);
    p.seconds = timer.wall_time();
    return p;
  }

  GroupPrediction GrowthModel::predict(const double kb, const double km, const double alpha) const
  {
    GroupPrediction g;
    g.control = shape(kb, km);
    if (alpha * km != 0) // (k_b, α k_m): a shape of its own
      {
        g.gsk101 = shape(kb, alpha * km);
        return g;
      }
    auto it = gsk101_.find(kb); // (k_b, 0): one per k_b, whatever k_m
    if (it == gsk101_.end())
      {
        if (gsk101_.size() >= max_cached_shapes) // a bound on the memory (a profile revisits few k_b)
          gsk101_.clear();
        it = gsk101_.emplace(kb, shape(kb, 0.0)).first;
      }
    g.gsk101 = it->second;
    return g;
  }
} // namespace jointcal
