add_library(jointcal_inverse
  FitStatistics.cc
  EvaluationJournal.cc
  CsvCells.cc
  RunOutputs.cc
  statistics/GroupTests.cc
  statistics/MorphometricsTable.cc
  statistics/GroupStatistics.cc
  statistics/StatsCommand.cc
  indentation/IndentationCurve.cc
  indentation/IndentationCsv.cc
  indentation/PermeabilityFit.cc
  indentation/SyntheticCurve.cc
  indentation/FeResidual.cc
  indentation/PermeabilityFitOutput.cc
  indentation/FitPermeabilityCommand.cc
  indentation/ForwardIndentationCommand.cc
  IndentationDemo.cc
  HumerusDemo.cc
  humerus/ForwardHumerusCommand.cc
  morphometrics/MorphometricsCommand.cc
  tradeoff/IndentationTradeoff.cc
  tradeoff/TradeoffCommand.cc
)
jointcal_target(jointcal_inverse)
target_link_libraries(jointcal_inverse jointcal_forward Ceres::ceres Eigen3::Eigen nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(jointcal_inverse PRIVATE JOINTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(jointcal main.cc)
set_target_properties(jointcal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
jointcal_target(jointcal)
target_link_libraries(jointcal jointcal_inverse NLopt::nlopt_cxx CLI11::CLI11)
