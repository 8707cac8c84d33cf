# ilc verify: Theorem 1's claims checked numerically on simulated runs. Depends on lib and opt.
add_library(ilc_verify src/claims.cpp src/properties.cpp src/verify.cpp src/report_html.cpp)
add_library(ilc::verify ALIAS ilc_verify)
target_include_directories(ilc_verify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
find_package(Threads REQUIRED)
target_link_libraries(ilc_verify PUBLIC ilc::ilc PRIVATE ilc::opt Threads::Threads $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
