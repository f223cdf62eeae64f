# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
add_library(jointcal_forward
  Parameters.cc
  ParameterFile.cc
  BiphasicSolver.cc
  AndersonMixing.cc
  DirectSolver.cc
  Constraints.cc
  io/FieldOutput.cc
  io/ResultFile.cc
  io/AtomicFile.cc
  io/RunRecord.cc
  io/Hdf5Probe.cc
  io/CsvCells.cc
  io/InputIdentity.cc
  io/InputError.cc
  geometry/IdealisedHumerusMesh.cc
  geometry/AbaqusMesh.cc
  humerus/HumerusCycleScene.cc
  humerus/HumerusCycle.cc
  humerus/GrowthResponse.cc
  humerus/GrownEquilibrium.cc
  humerus/GrowthEpochs.cc
  humerus/HumerusLoading.cc
  humerus/HumerusConfiguration.cc
  humerus/GrowthModel.cc
  BiologicalField.cc
  morphometrics/SurfaceMap.cc
  morphometrics/InterpolatedMap.cc
  morphometrics/MapRegions.cc
  morphometrics/EpicondyleMetrics.cc
  morphometrics/SurfaceInput.cc
  verification/ExactSolutions.cc
  verification/ColumnScenes.cc
  verification/MandelScene.cc
  verification/UniformGrowthScene.cc
  verification/UnconfinedCompressionScene.cc
  verification/Verification.cc
  indentation/SphericalIndentation.cc
  indentation/IndentationScene.cc
  indentation/IndentationModel.cc
)
jointcal_target(jointcal_forward)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
target_link_libraries(jointcal_forward ${UMFPACK_LIBRARY} Ceres::ceres)
