cmake_minimum_required(VERSION 3.25)
project(ilc-toolkit VERSION 0.1.0 DESCRIPTION "Error-tracking adaptive ILC for robot arms" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvodes)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)

include(CTest)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

add_subdirectory(lib)
add_subdirectory(opt)
add_subdirectory(verify)
add_subdirectory(tuner)
add_subdirectory(identify)
add_subdirectory(front)  # writes the outputs of the compute libraries above
add_subdirectory(app)
include(ilcDocs)  # the `docs` target: the API reference (Doxygen)
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()

# The package: find_package(ilc REQUIRED COMPONENTS core verify tuner identify).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/ilcConfig.cmake.in ${PROJECT_BINARY_DIR}/ilcConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ilc)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ilcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ilcConfig.cmake ${PROJECT_BINARY_DIR}/ilcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ilc)
