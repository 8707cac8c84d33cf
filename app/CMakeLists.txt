# The `ilc` program: the only place that knows every part. Each subcommand parses its options
# (main.cpp, the one file that includes CLI11) and calls one entry function.
add_executable(ilc main.cpp simulate.cpp verify.cpp tune.cpp identify.cpp model.cpp init.cpp)
target_link_libraries(ilc PRIVATE ilc::core ilc::front ilc::verify ilc::tuner ilc::identify CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS ilc RUNTIME DESTINATION bin)

# The scenario key reference from the field tables (not installed): docs/guide/scenario-keys.md.
add_executable(ilc_scenario_keys scenario_keys_main.cpp)
target_link_libraries(ilc_scenario_keys PRIVATE ilc::front)
