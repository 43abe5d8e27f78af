# Google Benchmark micro-benchmarks of the hot kernels (configure with -DPERIFRAC_BENCH=ON).
find_package(benchmark REQUIRED)
add_executable(micro_benchmarks micro/bench_solid_forces.cpp micro/bench_fluid_kernels.cpp
                                micro/bench_crack_flow.cpp)
target_link_libraries(micro_benchmarks PRIVATE perifrac_lib benchmark::benchmark)
# case_builder.hpp (solid blocks) and fluid_test_support.hpp (jittered fluid blocks).
target_include_directories(micro_benchmarks PRIVATE ${CMAKE_SOURCE_DIR}/tests/verification
                                                    ${CMAKE_SOURCE_DIR}/tests/unit)
# -Wno-restrict: GCC 12 false positive in std::string concatenation (GCC bug 105329).
target_compile_options(micro_benchmarks PRIVATE ${PERIFRAC_WARNINGS} -Wno-restrict)
