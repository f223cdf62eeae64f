// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// One poroelastic flexion–extension cycle of the humerus (HumerusCycleScene): the end-of-cycle
// surface displacement, the growth field ϑ and the stimulus integral ∫⟨p⟩dt per quadrature
// point, and the pressure history at tracked points.

#include "forward/BiphasicSolver.h"
#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/SolverParameters.h"
#include "forward/humerus/HumerusCycleScene.h"
#include "forward/morphometrics/SurfaceInput.h"

#include <deal.II/base/point.h>

#include <functional>
#include <string>
#include <vector>

namespace jointcal
{
  // The boundary surface as the published results lay it out: per boundary face its 3 × 3 lattice
  // of Q2 nodes (points repeated per face, lattice index i + 3j), split into four quadrilaterals.
  struct SurfaceSample
  {
    std::vector<dealii::Point<3>> points;             // reference positions [µm]
    std::vector<dealii::Tensor<1, 3>> displacement;   // [µm]
    std::vector<dealii::types::boundary_id> part;     // boundary part of the face of each point
  };

  struct HumerusCycleResult
  {
    SurfaceSample surface;                            // at the end of the cycle
    std::vector<dealii::Point<3>> vertices;           // reference positions of the mesh's vertices [µm]
    std::vector<dealii::Tensor<1, 3>> vertex_displacement; // at the end of the cycle, per vertex [µm]
    std::vector<double> solution;                     // every dof at the end of the cycle (u [µm], p [kPa])
    std::vector<double> theta, stimulus_integral;     // per quadrature point (cell-major) [-], [kPa·s]
    std::vector<dealii::Point<3>> quadrature_points;  // their reference positions [µm]
    std::vector<dealii::Point<3>> tracked_points;     // cap centre, distal tip, start of each patch on the surface
    std::vector<double> times;                        // every step [s]
    std::vector<std::vector<double>> tracked_pressure; // [point][step] [kPa]
    std::vector<std::vector<double>> tracked_displacement; // |u| [point][step] [µm]
    double max_displacement_um = 0;                   // at the end of the cycle, over the surface
    double max_load_displacement_um = 0;              // largest nodal displacement component during loading
    SolverStatistics statistics;
    unsigned int dofs = 0, cells = 0;
    double seconds = 0;
  };

  // at_end (optional) sees the solver at the end of the cycle (VTU, result files).
  HumerusCycleResult run_humerus_cycle(const HumerusCycleParameters &scene, const MaterialParameters &material,
                                       const GrowthParameters &growth, const SolverParameters &solver,
                                       const std::function<void(const BiphasicSolver<3> &)> &at_end = {});

  // Where the growth stimulus peaks: its largest quadrature-point value and largest cell mean.
  struct StimulusPeak
  {
    double point_value = 0, cell_mean = 0;            // [kPa·s]
    dealii::Point<3> point, cell_centre;              // reference positions [µm]
  };
  StimulusPeak stimulus_peak(const HumerusCycleResult &r, unsigned int points_per_cell);

  SurfaceSample sample_surface(const BiphasicSolver<3> &solver);
  // The four quadrilaterals of each face's lattice (indices into SurfaceSample::points).
  std::vector<Quadrilateral> surface_quads(const SurfaceSample &surface);
  // Legacy-VTK unstructured grid of the sampled surface with its displacement (the published layout).
  void write_surface_vtk(const SurfaceSample &surface, const std::string &file);
} // namespace jointcal
