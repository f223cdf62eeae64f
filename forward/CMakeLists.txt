add_library(jointcal_forward
  Parameters.cc
  ParameterFile.cc
  BiphasicSolver.cc
  DirectSolver.cc
  Constraints.cc
  output/FieldOutput.cc
  output/ResultFile.cc
  geometry/IdealisedHumerusMesh.cc
  geometry/AbaqusMesh.cc
  humerus/HumerusCycleScene.cc
  humerus/HumerusCycle.cc
  morphometrics/SurfaceMap.cc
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
