# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# jointcal: calibration and inverse analysis for joint-morphogenesis models.
cmake_minimum_required(VERSION 3.13)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release by default)" FORCE)
endif()

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
deal_ii_initialize_cached_variables()
project(jointcal LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Ceres 2.1 REQUIRED)
find_package(NLopt 2.7 REQUIRED CONFIG PATHS /usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx NO_DEFAULT_PATH)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# SuiteSparse (UMFPACK) and the MPI build of HDF5 come in through deal.II's own configuration:
# deal.II is linked against them, and adding the serial HDF5 headers as well would break the build.
if(NOT DEAL_II_WITH_UMFPACK OR NOT DEAL_II_WITH_HDF5)
  message(FATAL_ERROR "jointcal needs a deal.II built with UMFPACK (SuiteSparse) and HDF5")
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer on every jointcal target (deal.II, Ceres and the
# other libraries stay as Debian built them), with debug information. deal.II accepts only Debug and
# Release (it turns RelWithDebInfo into Debug, -O0): configure a Release build of its own, e.g.
#   cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DJOINTCAL_SANITIZE=ON
option(JOINTCAL_SANITIZE "Build the jointcal targets with -fsanitize=address,undefined" OFF)
set(JOINTCAL_SANITIZE_FLAGS -g -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)

# Warnings-clean with -Wall -Wextra on the project's own code.
function(jointcal_target target)
  deal_ii_setup_target(${target})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(JOINTCAL_SANITIZE)
    target_compile_options(${target} PRIVATE ${JOINTCAL_SANITIZE_FLAGS})
    target_link_options(${target} PRIVATE ${JOINTCAL_SANITIZE_FLAGS})
  endif()
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(forward)
add_subdirectory(inverse)

enable_testing()
add_subdirectory(tests)
