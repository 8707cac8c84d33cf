# Benchmarks print figures; they are never timed unit tests. Run: build/bench/bench_paper
add_executable(bench_paper bench_paper.cpp)
target_link_libraries(bench_paper PRIVATE ilc::ilc)
add_executable(bench_convergence bench_convergence.cpp)
target_link_libraries(bench_convergence PRIVATE ilc::ilc)
add_executable(bench_tune bench_tune.cpp)
target_link_libraries(bench_tune PRIVATE ilc::tuner)
add_executable(bench_identify bench_identify.cpp)
target_link_libraries(bench_identify PRIVATE ilc::identify)
