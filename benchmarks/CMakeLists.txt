# Benchmarks (QTUTOR_BENCHMARKS=ON; scripts/bench builds and runs them): Google Benchmark of the
# hot paths, and the qtutor side of the comparison with SymPy (sympy_baseline.py).
find_package(benchmark REQUIRED)

add_executable(qtutor_benchmarks bench_qtutor.cpp)
target_link_libraries(qtutor_benchmarks PRIVATE qtutor_render benchmark::benchmark qtutor_warnings)

add_executable(qtutor_solve_mix solve_mix.cpp)
target_link_libraries(qtutor_solve_mix PRIVATE qtutor_render qtutor_warnings)
