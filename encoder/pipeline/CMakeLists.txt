# The encoder's entry points (encode_session, encode_sampled): the stage
# list over one method object.
add_library(wtex_encoder STATIC encoder.cpp)
target_link_libraries(wtex_encoder PUBLIC wtex_encoder_methods)
