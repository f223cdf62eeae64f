# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# The readers' mutation fuzzer (docs/testing.md "Sanitizers and fuzzing"): one target per reader, seeded from
# the repository's configs and data, and tests/fuzz/seeds.
add_executable(jointcal_fuzz jointcal_fuzz.cc FuzzTargets.cc Mutator.cc)
jointcal_target(jointcal_fuzz)
target_link_libraries(jointcal_fuzz jointcal_inverse)
target_compile_definitions(jointcal_fuzz PRIVATE JOINTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           JOINTCAL_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")

# Per target: every input that once failed (tests/fuzz/regressions/TARGET/*.input), replayed; and a
# short run from a fixed seed over a fixed number of inputs (about 3 s here; the same inputs on any
# machine), whose finding (if any) goes to the build tree, not the sources. Longer runs: docs/testing.md.
set(JOINTCAL_FUZZ_TARGETS indentation:2000 csv:6000 morphometrics:8000 growth-targets:8000 parameter-ranges:10000
    abaqus:1500 vtk:3000 prm:400 metadata:8000 journal:6000)
foreach(entry ${JOINTCAL_FUZZ_TARGETS})
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 target)
  list(GET entry 1 inputs)
  add_test(NAME fuzz.${target}.regressions
           COMMAND jointcal_fuzz ${target} --replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  add_test(NAME fuzz.${target}
           COMMAND jointcal_fuzz ${target} --inputs ${inputs} --seed 1 --regressions ${CMAKE_CURRENT_BINARY_DIR}/findings)
  set_tests_properties(fuzz.${target}.regressions PROPERTIES LABELS "fuzz;regression;quick" TIMEOUT 300)
  set_tests_properties(fuzz.${target} PROPERTIES LABELS "fuzz" TIMEOUT 300)
endforeach()
