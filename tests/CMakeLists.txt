# Unit tests of the library (unit/) and tests of the scenario format and the ilc program (app/),
# all Boost.Test executables driven by CTest.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
add_subdirectory(unit)
add_subdirectory(app)
