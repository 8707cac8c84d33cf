# ilc::identify: the arm's parameters from data (Ceres), against what the adaptive law learns.
# The only part that links Ceres, so the core stays light. Depends on lib and opt.
find_package(Ceres 2.1 REQUIRED)
add_library(ilc_identify src/measurement.cpp src/excitation.cpp src/synthetic.cpp src/estimate.cpp src/compare.cpp src/identify.cpp src/outputs.cpp)
add_library(ilc::identify ALIAS ilc_identify)
target_include_directories(ilc_identify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ilc_identify PUBLIC ilc::ilc Ceres::ceres PRIVATE ilc::opt
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
