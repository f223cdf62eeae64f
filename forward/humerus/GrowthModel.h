// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The forward model of the growth fit: (k_b, k_m) → the predicted shapes of both groups after a
// horizon of S cycles (control ← (k_b, k_m), GSK101 ← (k_b, α k_m), α the treated group's
// mechanosensitivity of the growth parameters, 0 in the paper) at a fidelity level → their
// epicondyle metrics through the same surface → map → metrics pipeline as the measured limbs
// (docs/morphometrics.md, Frame: FE frame turned 180° about z).

#include "forward/humerus/GrowthResponse.h"
#include "forward/humerus/GrowthEpochs.h"
#include "forward/humerus/GrownEquilibrium.h"
#include "forward/Words.h"
#include "forward/humerus/HumerusConfiguration.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/SurfaceMap.h"

#include <nlohmann/json.hpp>

#include <array>
#include <map>
#include <utility>
#include <string>
#include <vector>

namespace jointcal
{
  // The growth levels (docs/design.md, Fidelity levels): (a) the response cycles extrapolated linearly, (b) one grown
  // equilibrium, (c) epochs of cycles on the grown shape.
  enum class GrowthFidelity
  {
    extrapolated,
    equilibrium,
    epochs
  };
  inline const Words<GrowthFidelity> &growth_fidelities()
  {
    static const Words<GrowthFidelity> words{{"extrapolated", GrowthFidelity::extrapolated},
                                             {"equilibrium", GrowthFidelity::equilibrium},
                                             {"epochs", GrowthFidelity::epochs}};
    return words;
  }

  struct GrowthModelSettings
  {
    GrowthFidelity fidelity = GrowthFidelity::extrapolated;
    double horizon_cycles = 3600;          // S: the paper's "one hour" of 1-s cycles
    unsigned int epochs = 4;               // E of level (c)
    unsigned int lattice = 11;             // samples per quadrilateral edge (docs/morphometrics.md step 1)
    SurfaceMapOptions map = fit_map();     // trim 0.02 of the z-extent, as for the published FE surfaces

    static SurfaceMapOptions fit_map()
    {
      SurfaceMapOptions o;
      o.tilt_diagnostic = false; // a check of measured limbs; costs more than the rest of the metrics
      return o;
    }

    void validate() const;
  };


  struct ShapePrediction
  {
    MetricValues metrics{};      // a feature not found counts as area and volume 0
    SurfaceMap map;
    double seconds = 0;          // to make and measure the shape (GrowthModel::shape)
  };

  struct GroupPrediction
  {
    ShapePrediction control, gsk101;
  };

  // Everything the response cycles and the grown shapes depend on besides (k_b, k_m): the
  // identity of a journal of cycles and shapes.
  nlohmann::json identity(const GrowthModelSettings &model, const HumerusCycleParameters &scene,
                          const HumerusConfiguration &c, double reference_kb, double reference_km);

  // The metrics of a surface in the FE frame.
  ShapePrediction shape_metrics(const SurfaceSample &surface, const GrowthModelSettings &settings);

  class GrowthModel
  {
  public:
    // The cycle's set-up is needed by level (b) only.
    GrowthModel(GrowthResponse response, const GrowthModelSettings &settings, const HumerusCycleParameters &scene,
                const MaterialParameters &material, const GrowthParameters &growth, const SolverParameters &solver);

    // Throws InputError or SolverFailure with the reason when a shape cannot be made or measured.
    GroupPrediction predict(double kb, double km) const { return predict(kb, km, treated_mechanosensitivity()); }
    // With the treated group's mechanosensitivity α ∈ [0, 1] in place of the configuration's.
    GroupPrediction predict(double kb, double km, double alpha) const;
    double treated_mechanosensitivity() const { return growth_.treated_mechanosensitivity; }
    ShapePrediction shape(double kb, double km) const;
    SurfaceSample grown_surface(double kb, double km) const;
    const GrowthResponse &response() const { return response_; }
    const GrowthModelSettings &settings() const { return settings_; }

  private:
    GrowthResponse response_;
    GrowthModelSettings settings_;
    HumerusCycleParameters scene_;
    MaterialParameters material_;
    GrowthParameters growth_;
    SolverParameters solver_;
    static constexpr std::size_t max_cached_shapes = 256;
    mutable std::map<double, ShapePrediction> gsk101_; // the GSK101 shapes of α k_m = 0, by k_b (each ~0.25 MB)
  };
} // namespace jointcal
