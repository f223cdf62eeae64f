# Benchmarks: built with the project, run by hand (see the README), never by ctest.
add_executable(jointcal_bench_newton bench_newton.cc)
jointcal_target(jointcal_bench_newton)
target_link_libraries(jointcal_bench_newton jointcal_forward)
add_executable(jointcal_bench_convergence bench_convergence.cc)
jointcal_target(jointcal_bench_convergence)
target_link_libraries(jointcal_bench_convergence jointcal_forward)
