# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
include(GoogleTest)
add_executable(jointcal_tests
  test_material.cc
  test_tangent.cc
  test_verification.cc
  test_parameters.cc
  test_newton.cc
  test_each_curve_fit.cc
  test_indentation_reader.cc
  test_spherical_indentation.cc
  test_permeability_fit.cc
  test_indentation_fe.cc
  test_evaluation_journal.cc
  test_statistics.cc
  test_tradeoff.cc
  test_humerus.cc
  test_morphometrics.cc
  test_growth_fit.cc
  test_hypotheses.cc
  test_sensitivity.cc
  test_main.cc
)
jointcal_target(jointcal_tests)
target_link_libraries(jointcal_tests jointcal_inverse GTest::gtest)

# Labels (`ctest -L NAME`): verification (exact solutions and known values), regression (fits,
# results on the reference data and resumed runs: minutes), unit (everything else: about a minute at
# -j2), cli, extremes and fuzz; quick (unit, the fuzz regressions and the docs check: for everyday work).
set(JOINTCAL_VERIFICATION_TESTS
  Verification.Terzaghi Verification.RampHoldConfinedCompression Verification.FreeUniformGrowthIsStressFree
  Verification.ConfinedUniformGrowthIsHydrostatic Verification.AxisymmetricUnconfinedCompression
  Verification.MandelShowsThePressureOvershoot Verification.ConvergenceOrders*
  ModifiedNewton.* SphericalIndentation.DrainedAndUndrainedLimitsAreHertz IndentationFe.SmallIndentationMatchesTheClosedForm
  Humerus.UnloadedBiologicalGrowthIsAStressFreeDilation Humerus.GrownEquilibriumOfUniformGrowthIsTheExactFiniteDilation
  GrowthFitTest.BiologicalResponseIsNearlyAUniformDilation
  Sensitivity.IshigamiSobolIndicesMeetTheExactValues Sensitivity.SobolGFunctionIndicesMeetTheExactValues)
set(JOINTCAL_REGRESSION_TESTS
  EvaluationJournal.AResumedFeFitRepeatsNoSolve
  Humerus.AveragedSupportsSpreadTheLateralReaction Sensitivity.HumerusLocalElasticitiesGiveTheSlopeOfTheFitObjective
  IndentationTradeoff.* IndentationFe.ForwardDifferenceStepSuitsTheModelsNoise
  PermeabilityFit.ProfilesWithMuAndLambdaFreeAreSmooth PermeabilityFit.PeakNormalisedCurvesDetermineOnlyNuAndD
  GrowthFitTest.LoadFitRecoversAMovedRadiusPatch)
list(JOIN JOINTCAL_VERIFICATION_TESTS ":" verification_filter)
list(JOIN JOINTCAL_REGRESSION_TESTS ":" regression_filter)
gtest_discover_tests(jointcal_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "${verification_filter}"
                     PROPERTIES LABELS verification)
gtest_discover_tests(jointcal_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "${regression_filter}"
                     PROPERTIES LABELS regression)
gtest_discover_tests(jointcal_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "-${verification_filter}:${regression_filter}:GrowthFitTest.*"
                     TEST_LIST jointcal_unit_tests PROPERTIES LABELS unit)
# The rate fits on the idealised humerus's three response cycles: one process, so that the
# fixture solves its cycles once (12 s each time), not once per fit.
add_test(NAME GrowthFitTest.rate_fits
         COMMAND jointcal_tests "--gtest_filter=GrowthFitTest.*:-${verification_filter}:${regression_filter}")
set_tests_properties(GrowthFitTest.rate_fits PROPERTIES LABELS regression TIMEOUT 1200
                     FAIL_REGULAR_EXPRESSION "\\[==========\\] 0 tests") # a filter that selects none fails
# The unit tests are also `quick`: a list-valued label does not pass through gtest_discover_tests,
# so it is set on the discovered list after ctest has read it.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/quick_labels.cmake
     "if(jointcal_unit_tests)\n  set_tests_properties(\${jointcal_unit_tests} PROPERTIES LABELS \"unit;quick\")\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/quick_labels.cmake)

# The extremes matrix (`ctest -L extremes`): one ctest test per case, each bounded in time.
add_executable(jointcal_extremes test_extremes.cc test_main.cc)
jointcal_target(jointcal_extremes)
target_link_libraries(jointcal_extremes jointcal_forward GTest::gtest)
gtest_discover_tests(jointcal_extremes DISCOVERY_TIMEOUT 120 PROPERTIES LABELS extremes TIMEOUT 150)

add_subdirectory(bench)
# The reference data the tests read (meshes, measured morphometrics, maps): the repository's data/.
set(JOINTCAL_DATA "${PROJECT_SOURCE_DIR}/data")
foreach(target jointcal_tests jointcal_extremes)
  target_compile_definitions(${target} PRIVATE JOINTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             JOINTCAL_DATA="${JOINTCAL_DATA}")
endforeach()

# Command-line end-to-end runs.
add_test(NAME cli.fit_permeability
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_fit_permeability.sh $<TARGET_FILE:jointcal> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.stats_morphometrics
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_stats_morphometrics.sh $<TARGET_FILE:jointcal> ${JOINTCAL_DATA})
foreach(part rates loads)
  add_test(NAME cli.fit_growth.${part}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_fit_growth.sh $<TARGET_FILE:jointcal> ${JOINTCAL_DATA} ${part})
endforeach()
add_test(NAME cli.compare
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_compare.sh $<TARGET_FILE:jointcal> ${JOINTCAL_DATA})
add_test(NAME cli.report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_report.sh $<TARGET_FILE:jointcal> ${PROJECT_SOURCE_DIR} ${JOINTCAL_DATA})
set_tests_properties(cli.report PROPERTIES TIMEOUT 600)
add_test(NAME cli.options
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_options.py $<TARGET_FILE:jointcal> ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.sensitivity
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_sensitivity.sh $<TARGET_FILE:jointcal>)
add_test(NAME cli.kill_resume
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_kill_resume.py $<TARGET_FILE:jointcal> ${CMAKE_CURRENT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.kill_resume PROPERTIES TIMEOUT 900)
add_test(NAME cli.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(cli.fit_permeability cli.stats_morphometrics cli.fit_growth.rates cli.fit_growth.loads cli.compare cli.report cli.options cli.sensitivity
                     cli.kill_resume cli.install PROPERTIES LABELS cli)
add_subdirectory(fuzz)

# The examples: the Slurm batch job under mpirun.
add_test(NAME examples.slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples_slurm.sh $<TARGET_FILE:jointcal> ${PROJECT_SOURCE_DIR})
set_tests_properties(examples.slurm PROPERTIES LABELS cli TIMEOUT 600)

# The per-option reference docs/commands.md against each command's --help.
add_test(NAME docs.commands
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/command_reference.py $<TARGET_FILE:jointcal> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.commands PROPERTIES LABELS "unit;quick")

# Results regression: the JSON summaries of the demo and of fits on the reference data against
# tests/regression/ (tests/regression_summaries.py --update rewrites them after an intended change).
add_test(NAME regression.summaries
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression_summaries.py $<TARGET_FILE:jointcal>
                 ${CMAKE_CURRENT_BINARY_DIR}/regression ${PROJECT_SOURCE_DIR})
set_tests_properties(regression.summaries PROPERTIES LABELS regression TIMEOUT 1500)

# The longest tests start first on a fresh build too (ctest orders by COST until it has measured
# times): their seconds alone on a 2-core machine (BENCHMARKS.md, test-suite durations).
foreach(test_cost cli.fit_growth.loads:110 cli.report:120 regression.summaries:110 cli.kill_resume:75
                  GrowthFitTest.rate_fits:90 cli.options:60 cli.compare:45 cli.fit_growth.rates:40)
  string(REPLACE ":" ";" test_cost ${test_cost})
  list(GET test_cost 0 test)
  list(GET test_cost 1 cost)
  set_tests_properties(${test} PROPERTIES COST ${cost})
endforeach()
