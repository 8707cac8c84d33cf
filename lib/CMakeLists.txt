# The core library: models, trajectories, controllers, plant, runner, scenario I/O, outputs.
set(ILC_PAPER_SCENARIO "${PROJECT_SOURCE_DIR}/examples/paper_2link/scenario.yaml")
file(READ "${ILC_PAPER_SCENARIO}" ILC_PAPER_SCENARIO_TEXT)
configure_file(src/sim/paper_scenario.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/paper_scenario.cpp" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${ILC_PAPER_SCENARIO}")
configure_file(src/io/version.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/version.cpp" @ONLY)

add_library(ilc_lib
  src/core/types.cpp
  src/model/planar_2link.cpp
  src/trajectory/reference.cpp
  src/trajectory/desired_error.cpp
  src/trajectory/rectified_reference.cpp
  src/control/adaptive_law.cpp
  src/control/learned_signals.cpp
  src/control/closed_loop.cpp
  src/plant/disturbance.cpp
  src/plant/cvodes_plant.cpp
  src/sim/scenario.cpp
  src/sim/scenario_yaml.cpp
  src/sim/draws.cpp
  src/sim/runner.cpp
  src/io/atomic_file.cpp
  src/io/csv.cpp
  src/io/results.cpp
  src/io/plots.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/paper_scenario.cpp"
  "${CMAKE_CURRENT_BINARY_DIR}/version.cpp")
add_library(ilc::ilc ALIAS ilc_lib)
set_target_properties(ilc_lib PROPERTIES OUTPUT_NAME ilc)
target_include_directories(ilc_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ilc_lib
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvodes yaml-cpp nlohmann_json::nlohmann_json)
