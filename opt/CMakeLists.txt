# A thin wrapper over NLopt, shared by the falsifier, the tuner and the excitation design.
find_package(NLopt 2.7 REQUIRED)
add_library(ilc_opt src/search.cpp)
add_library(ilc::opt ALIAS ilc_opt)
target_include_directories(ilc_opt PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ilc_opt PUBLIC ilc::ilc PRIVATE NLopt::nlopt)
