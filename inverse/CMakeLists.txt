add_executable(jointcal main.cc)
set_target_properties(jointcal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
jointcal_target(jointcal)
target_link_libraries(jointcal jointcal_forward Ceres::ceres NLopt::nlopt_cxx CLI11::CLI11 nlohmann_json::nlohmann_json)
