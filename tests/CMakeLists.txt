include(GoogleTest)
add_executable(jointcal_tests
  test_material.cc
  test_tangent.cc
  test_verification.cc
  test_parameters.cc
  test_newton.cc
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
# shared-data results and resumed runs: minutes), unit (everything else: under a minute at -j2),
# cli, extremes and fuzz.
set(JOINTCAL_VERIFICATION_TESTS
  Verification.Terzaghi Verification.RampHoldConfinedCompression Verification.FreeUniformGrowthIsStressFree
  Verification.ConfinedUniformGrowthIsHydrostatic Verification.AxisymmetricUnconfinedCompression
  Verification.MandelShowsThePressureOvershoot Verification.ConvergenceOrders*
  ModifiedNewton.* SphericalIndentation.DrainedAndUndrainedLimitsAreHertz IndentationFe.SmallIndentationMatchesTheClosedForm
  Humerus.UnloadedBiologicalGrowthIsAStressFreeDilation Humerus.GrownEquilibriumOfUniformGrowthIsTheExactFiniteDilation
  GrowthFitTest.BiologicalResponseIsNearlyAUniformDilation
  Sensitivity.IshigamiSobolIndicesMeetTheExactValues Sensitivity.SobolGFunctionIndicesMeetTheExactValues)
set(JOINTCAL_REGRESSION_TESTS
  GrowthFitTest.FitRecoversTheRatesBehindSyntheticTargets GrowthFitTest.ResumedFitRepeatsNoEvaluationAndEndsIdentically
  GrowthFitTest.FailingForwardModelIsReportedWithItsMessage EvaluationJournal.AResumedFeFitRepeatsNoSolve
  Humerus.AveragedSupportsSpreadTheLateralReaction Sensitivity.HumerusLocalElasticitiesGiveTheSlopeOfTheFitObjective
  IndentationTradeoff.* IndentationFe.ForwardDifferenceStepSuitsTheModelsNoise
  PermeabilityFit.ProfilesWithMuAndLambdaFreeAreSmooth PermeabilityFit.PeakNormalisedCurvesDetermineOnlyNuAndD)
list(JOIN JOINTCAL_VERIFICATION_TESTS ":" verification_filter)
list(JOIN JOINTCAL_REGRESSION_TESTS ":" regression_filter)
gtest_discover_tests(jointcal_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "${verification_filter}"
                     PROPERTIES LABELS verification)
gtest_discover_tests(jointcal_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "${regression_filter}"
                     PROPERTIES LABELS regression)
gtest_discover_tests(jointcal_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "-${verification_filter}:${regression_filter}"
                     PROPERTIES LABELS unit)

# The extremes matrix (`ctest -L extremes`): one ctest test per case, each bounded in time.
add_executable(jointcal_extremes test_extremes.cc test_main.cc)
jointcal_target(jointcal_extremes)
target_link_libraries(jointcal_extremes jointcal_forward GTest::gtest)
gtest_discover_tests(jointcal_extremes DISCOVERY_TIMEOUT 120 PROPERTIES LABELS extremes TIMEOUT 150)

add_subdirectory(bench)
# The shared reference data (meshes, measured morphometrics, maps), read in place, never copied.
set(JOINTCAL_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "the shared reference data directory")
foreach(target jointcal_tests jointcal_extremes)
  target_compile_definitions(${target} PRIVATE JOINTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             JOINTCAL_SHARED_DATA="${JOINTCAL_SHARED_DATA}")
endforeach()

# Command-line end-to-end runs.
add_test(NAME cli.fit_permeability
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_fit_permeability.sh $<TARGET_FILE:jointcal> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.stats_morphometrics
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_stats_morphometrics.sh $<TARGET_FILE:jointcal> ${JOINTCAL_SHARED_DATA})
add_test(NAME cli.fit_growth
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_fit_growth.sh $<TARGET_FILE:jointcal> ${JOINTCAL_SHARED_DATA})
add_test(NAME cli.compare
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_compare.sh $<TARGET_FILE:jointcal> ${JOINTCAL_SHARED_DATA})
add_test(NAME cli.report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_report.sh $<TARGET_FILE:jointcal> ${PROJECT_SOURCE_DIR} ${JOINTCAL_SHARED_DATA})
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
set_tests_properties(cli.fit_permeability cli.stats_morphometrics cli.fit_growth cli.compare cli.report cli.options cli.sensitivity
                     cli.kill_resume cli.install PROPERTIES LABELS cli)
add_subdirectory(fuzz)

# Results regression: the JSON summaries of the demo and of fits on the shared data against
# tests/regression/ (tests/regression_summaries.py --update rewrites them after an intended change).
add_test(NAME regression.summaries
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression_summaries.py $<TARGET_FILE:jointcal>
                 ${CMAKE_CURRENT_BINARY_DIR}/regression ${PROJECT_SOURCE_DIR} ${JOINTCAL_SHARED_DATA})
set_tests_properties(regression.summaries PROPERTIES LABELS regression TIMEOUT 1500)
