# The numerical core (ilc::core): models, trajectories, controllers, plant, runner. It reads its
# inputs (a URDF, draws.csv); the scenario format, result files and processes live in front/.

add_library(ilc_core
  src/core/types.cpp
  src/core/interrupt.cpp
  src/core/text.cpp
  src/model/manipulator.cpp
  src/model/planar_2link.cpp
  src/model/base_parameters.cpp
  src/model/serial_chain.cpp
  src/model/urdf_chain.cpp
  src/model/urdf_check.cpp
  src/trajectory/reference.cpp
  src/trajectory/desired_error.cpp
  src/trajectory/rectified_reference.cpp
  src/control/adaptive_law.cpp
  src/control/learned_signals.cpp
  src/control/closed_loop.cpp
  src/plant/disturbance.cpp
  src/plant/cvodes_plant.cpp
  src/plant/sundials_fast_ops.cpp
  src/plant/rk4_plant.cpp
  src/plant/arm_ode.cpp
  src/sim/scenario.cpp
  src/sim/field_checks.cpp
  src/sim/scenario_fields.cpp
  src/sim/draws.cpp
  src/sim/paper_scenario.cpp
  src/sim/runner.cpp
  src/sim/iteration_metrics.cpp
  src/io/atomic_file.cpp
  src/io/checksum.cpp
  src/io/csv.cpp)
include(ilcComponent)
ilc_component(ilc_core core)
find_package(Threads REQUIRED)
find_package(urdfdom REQUIRED)  # no version file: give no version
find_package(ZLIB REQUIRED)  # its crc32 for the output manifests and the tuner's history rows
find_package(tinyxml2 REQUIRED)  # the URDF checks read the XML before urdfdom (urdf_check.cpp)
target_link_libraries(ilc_core
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvodes Threads::Threads urdfdom::urdfdom_model tinyxml2::tinyxml2 ZLIB::ZLIB)

# The SUNDIALS operations compiled here must round as Debian's -O0 library does: no fused
# multiply-adds (g++ contracts a * b + c by default wherever the target has FMA).
set_source_files_properties(src/plant/sundials_fast_ops.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
