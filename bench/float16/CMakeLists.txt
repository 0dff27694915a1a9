# The float16 conversions before and after Imath, side by side (hand-run).
add_executable(bench_float16 bench_float16.cpp)
target_link_libraries(bench_float16 PRIVATE wtex_container)
