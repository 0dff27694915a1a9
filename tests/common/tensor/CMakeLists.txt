wtex_add_test(test_tensor SOURCES npy_test.cpp LIBS wtex_tensor)
