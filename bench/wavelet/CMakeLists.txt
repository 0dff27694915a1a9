add_executable(bench_dwt bench_dwt.cpp)
target_link_libraries(bench_dwt PRIVATE wtex_wavelet benchmark::benchmark)
