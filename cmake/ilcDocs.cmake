# The API reference: Doxygen over the public headers of every component, with the examples/
# programs, into ${CMAKE_BINARY_DIR}/docs/api/html. `cmake --build build --target docs` builds it
# and fails on any Doxygen warning (they are kept in docs/api/warnings.log and printed); the CTest
# docs.api_reference runs the same build, so the reference stays warning-free. Without Doxygen
# (Debian's doxygen package) there is neither the target nor the test.
find_package(Doxygen)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: no `docs` target (the API reference)")
  return()
endif()

set(ILC_DOCS_DIR ${CMAKE_BINARY_DIR}/docs/api)
set(ILC_DOCS_WARNINGS ${ILC_DOCS_DIR}/warnings.log)
# The components' public headers (their include/ folders), each also stripped from the include
# paths the reference shows, so that a class page says #include "ilc/sim/runner.hpp".
set(ILC_DOCS_INPUT)
foreach(component lib opt verify tuner identify front)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${component}/include)
    list(APPEND ILC_DOCS_INPUT ${PROJECT_SOURCE_DIR}/${component}/include)
  endif()
endforeach()
list(JOIN ILC_DOCS_INPUT " " ILC_DOCS_HEADERS)
configure_file(${PROJECT_SOURCE_DIR}/docs/api/Doxyfile.in ${ILC_DOCS_DIR}/Doxyfile @ONLY)

set(ILC_DOCS_COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${ILC_DOCS_DIR}/Doxyfile
    -DWARNINGS=${ILC_DOCS_WARNINGS} -P ${PROJECT_SOURCE_DIR}/cmake/ilcRunDoxygen.cmake)
add_custom_target(docs COMMAND ${ILC_DOCS_COMMAND} WORKING_DIRECTORY ${ILC_DOCS_DIR}
                  COMMENT "API reference (Doxygen): ${ILC_DOCS_DIR}/html/index.html" VERBATIM)

if(BUILD_TESTING)
  add_test(NAME docs.api_reference COMMAND ${ILC_DOCS_COMMAND} WORKING_DIRECTORY ${ILC_DOCS_DIR})
  set_tests_properties(docs.api_reference PROPERTIES LABELS docs TIMEOUT 120)  # a few seconds
endif()
