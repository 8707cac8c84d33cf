foreach(name scenario field_tables cli init end_to_end outputs early_checks tune_trust input_strict urdf_input)
  add_executable(test_app_${name} test_${name}.cpp)
  target_link_libraries(test_app_${name} PRIVATE ilc::core ilc::front Boost::unit_test_framework nlohmann_json::nlohmann_json)
  target_compile_definitions(test_app_${name} PRIVATE
    ILC_BINARY="$<TARGET_FILE:ilc>"
    ILC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME app.${name} COMMAND test_app_${name})
endforeach()
foreach(name cli init outputs early_checks tune_trust input_strict urdf_input)
  add_dependencies(test_app_${name} ilc)
endforeach()
set_tests_properties(app.outputs app.tune_trust PROPERTIES TIMEOUT 900)
