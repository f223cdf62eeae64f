# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
add_library(jointcal_inverse
  FitStatistics.cc
  ProfileLikelihood.cc
  EvaluationJournal.cc
  EvaluationPool.cc
  JournaledCache.cc
  NloptStage.cc
  ResultTree.cc
  RunOutputs.cc
  Resources.cc
  statistics/GroupTests.cc
  statistics/MorphometricsTable.cc
  statistics/GroupStatistics.cc
  indentation/IndentationCurve.cc
  indentation/IndentationReader.cc
  indentation/CurveColumns.cc
  indentation/ContactPoint.cc
  indentation/CurveMetadataFile.cc
  indentation/PermeabilityProblem.cc
  indentation/PermeabilityFit.cc
  indentation/CorrelatedNoise.cc
  indentation/ContactPointEffect.cc
  indentation/SyntheticCurve.cc
  indentation/FeResidual.cc
  indentation/PermeabilityFitOutput.cc
  indentation/EachCurveFit.cc
  humerus/GrowthTargets.cc
  humerus/MeanMaps.cc
  humerus/LoadFit.cc
  humerus/LoadFitOutput.cc
  humerus/ResponseCycles.cc
  humerus/GrowthObjective.cc
  humerus/GrowthFit.cc
  humerus/GrowthFitRun.cc
  humerus/HypothesisComparison.cc
  humerus/NestedBootstrap.cc
  humerus/HypothesisFile.cc
  humerus/GrowthFitOutput.cc
  tradeoff/IndentationTradeoff.cc
  tradeoff/HumerusTradeoff.cc
  sensitivity/ParameterRange.cc
  sensitivity/IndexEstimate.cc
  sensitivity/SobolIndices.cc
  sensitivity/MorrisScreening.cc
  sensitivity/OneAtATime.cc
  sensitivity/LocalSensitivity.cc
  sensitivity/AnalyticScenes.cc
  sensitivity/IndentationSensitivity.cc
  sensitivity/HumerusSensitivity.cc
  sensitivity/SensitivityAnalysis.cc
  sensitivity/SensitivityPrintout.cc
  # the command-line layer
  cli/HumerusSceneOptions.cc
  cli/ForwardIndentationCommand.cc
  cli/FitPermeabilityCommand.cc
  cli/ForwardHumerusCommand.cc
  cli/FitGrowthCommand.cc
  cli/CompareCommand.cc
  cli/MorphometricsCommand.cc
  cli/StatsCommand.cc
  cli/SensitivityCommand.cc
  cli/TradeoffCommand.cc
  cli/HumerusTradeoffCommand.cc
  cli/ReportCommand.cc
  cli/IndentationDemo.cc
  cli/HumerusDemo.cc
  cli/SensitivityDemo.cc
)
jointcal_target(jointcal_inverse)
target_link_libraries(jointcal_inverse jointcal_forward Ceres::ceres Eigen3::Eigen NLopt::nlopt_cxx nlohmann_json::nlohmann_json CLI11::CLI11)
# The growth fit's embedded default targets, compiled in from configs/.
file(READ ${PROJECT_SOURCE_DIR}/configs/growth-targets.csv JOINTCAL_GROWTH_TARGETS_CSV)
configure_file(humerus/EmbeddedGrowthTargets.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/EmbeddedGrowthTargets.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/growth-targets.csv)
# The sensitivity's embedded default parameter ranges, from configs/.
file(READ ${PROJECT_SOURCE_DIR}/configs/sensitivity-indentation.csv JOINTCAL_SENSITIVITY_INDENTATION_CSV)
file(READ ${PROJECT_SOURCE_DIR}/configs/sensitivity-humerus.csv JOINTCAL_SENSITIVITY_HUMERUS_CSV)
configure_file(sensitivity/EmbeddedSensitivityRanges.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/EmbeddedSensitivityRanges.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/sensitivity-indentation.csv
             ${PROJECT_SOURCE_DIR}/configs/sensitivity-humerus.csv)
target_include_directories(jointcal_inverse PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(jointcal_inverse PRIVATE JOINTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(jointcal cli/main.cc)
set_target_properties(jointcal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
jointcal_target(jointcal)
target_link_libraries(jointcal jointcal_inverse NLopt::nlopt_cxx CLI11::CLI11)

# An installed jointcal finds its report scripts, configurations and reference data in PREFIX/share/jointcal
# (Resources.h).
install(TARGETS jointcal RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/reports/ DESTINATION share/jointcal/reports FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION share/jointcal/configs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION share/jointcal/data)
