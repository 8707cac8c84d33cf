# Unit tests of the library (unit/) and tests of the scenario format and the ilc program (app/),
# all Boost.Test executables driven by CTest.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
add_subdirectory(unit)
add_subdirectory(app)
add_subdirectory(verify)
add_subdirectory(tuner)
add_subdirectory(identify)

# The SciPy peer of the benchmarks (bench/peers) computes the same right-hand side as the
# toolkit: all 400 reference cases (Debian's python3 with python3-scipy and python3-yaml).
add_test(NAME peers.check_rhs COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/peers/check_rhs.py)
# ... and the same iterations: both schemes of a short paper scenario at rtol 1e-10, to 1e-6.
add_test(NAME peers.agreement COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/peers/check_agreement.py $<TARGET_FILE:ilc>)
# ... and the benchmark driver's own logic (scenario rewriting, the equal-accuracy counterpart).
add_test(NAME peers.bench_driver COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/peers/test_bench_peers.py)

# The installed CMake package works for an outside project: examples/custom_arm with every
# component and examples/hello_ilc with the core alone, built and run against the installed tree.
add_test(NAME package.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/package
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_work
                 -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)

# The paper run's iterations, draws and signals byte-identical to a copy stored before the
# architecture change (tests/regression/paper_run_identity.py says why bytes, not a tolerance).
add_test(NAME regression.paper_run COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/paper_run_identity.py
                 $<TARGET_FILE:ilc>)

# The components' layering from their include lines (tests/architecture/check_layers.py).
add_test(NAME architecture.layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py
                 ${PROJECT_SOURCE_DIR})

# Every link of README.md and docs/ resolves, and every option of every command is in its guide.
add_test(NAME docs.links_and_options COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ilc>)

# The scenario key reference is what the field tables say (app/scenario_keys_main.cpp).
add_test(NAME docs.scenario_keys COMMAND ilc_scenario_keys --check ${PROJECT_SOURCE_DIR}/docs/guide/scenario-keys.md)
