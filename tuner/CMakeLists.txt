# ilc::tuner: gain tuning with NLopt (through ilc::opt) over the simulation library.
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
add_library(ilc_tuner src/candidate.cpp src/history.cpp src/tune.cpp)
add_library(ilc::tuner ALIAS ilc_tuner)
target_include_directories(ilc_tuner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ilc_tuner PUBLIC ilc::ilc ilc::opt PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
