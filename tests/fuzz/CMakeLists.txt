# The readers' mutation fuzzer (README "Sanitizers and fuzzing"): one target per reader, seeded from
# the shared data (read in place), the repository's configs and data, and tests/fuzz/seeds.
add_executable(jointcal_fuzz jointcal_fuzz.cc FuzzTargets.cc Mutator.cc)
jointcal_target(jointcal_fuzz)
target_link_libraries(jointcal_fuzz jointcal_inverse)
target_compile_definitions(jointcal_fuzz PRIVATE JOINTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           JOINTCAL_SHARED_DATA="${JOINTCAL_SHARED_DATA}"
                           JOINTCAL_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")

# Per target: every input that once failed (tests/fuzz/regressions/TARGET/*.input), replayed; and a
# short run from a fixed seed, whose finding (if any) goes to the build tree, not the sources.
set(JOINTCAL_FUZZ_TARGETS indentation csv morphometrics growth-targets parameter-ranges abaqus vtk prm metadata
    journal)
foreach(target ${JOINTCAL_FUZZ_TARGETS})
  add_test(NAME fuzz.${target}.regressions
           COMMAND jointcal_fuzz ${target} --replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  add_test(NAME fuzz.${target}
           COMMAND jointcal_fuzz ${target} --seconds 10 --seed 1 --regressions ${CMAKE_CURRENT_BINARY_DIR}/findings)
  set_tests_properties(fuzz.${target}.regressions PROPERTIES LABELS "fuzz;regression" TIMEOUT 300)
  set_tests_properties(fuzz.${target} PROPERTIES LABELS "fuzz" TIMEOUT 300)
endforeach()
