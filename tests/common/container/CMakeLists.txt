wtex_add_test(test_container
  SOURCES entry_order_test.cpp
    sample_container.cpp
    round_trip_test.cpp
    reader_errors_test.cpp
    corruption_test.cpp
    inspect_test.cpp
    writer_test.cpp
    compact_test.cpp
    context_coded_test.cpp
    mixed_sizes_test.cpp
    coded_sections_test.cpp
  LIBS wtex_container)
# The inspect tests run the real binary.
add_dependencies(test_container wtex-inspect)
