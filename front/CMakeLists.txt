# ilc::front: what the `ilc` program reads and writes. The scenario file format (YAML), the
# result files (CSV, JSON), the plots (gnuplot, run as a child process), verify's report, the
# tuner's history.csv and outputs, identify's outputs, and the staged output folders. The compute
# libraries below it know none of this.
set(ILC_PAPER_SCENARIO "${PROJECT_SOURCE_DIR}/examples/paper_2link/scenario.yaml")
file(READ "${ILC_PAPER_SCENARIO}" ILC_PAPER_SCENARIO_TEXT)
configure_file(src/paper_scenario.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/paper_scenario.cpp" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${ILC_PAPER_SCENARIO}")
configure_file(src/version.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/version.cpp" @ONLY)

add_library(ilc_front
  src/scenario_file.cpp
  src/scenario_emit.cpp
  src/scenario_keys.cpp
  src/starting_scenario.cpp
  src/yaml_limits.cpp
  src/results.cpp
  src/plots.cpp
  src/child_process.cpp
  src/output_folder.cpp
  src/verify_report_html.cpp
  src/verify_report_json.cpp
  src/verify_outputs.cpp
  src/tune_history.cpp
  src/tune_run.cpp
  src/tune_summary.cpp
  src/identify_outputs.cpp
  src/identify_comparison.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/paper_scenario.cpp"
  "${CMAKE_CURRENT_BINARY_DIR}/version.cpp")
ilc_component(ilc_front front)
target_link_libraries(ilc_front PUBLIC ilc::core ilc::verify ilc::tuner ilc::identify
                      PRIVATE yaml-cpp $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)  # header-only: not exported
