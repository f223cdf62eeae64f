add_executable(jointcal main.cc)
jointcal_target(jointcal)
target_link_libraries(jointcal jointcal_forward Ceres::ceres NLopt::nlopt_cxx CLI11::CLI11 nlohmann_json::nlohmann_json)
