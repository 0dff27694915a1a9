# The budget solvers of encoder/budget/, each on its own: a coefficient
# count, a PSNR target and the albedo bisection on synthetic blocks, the
# compact byte split on a small simulated session.
wtex_add_test(test_encoder_budget
  SOURCES budget_solvers_test.cpp byte_split_test.cpp
  LIBS wtex_encoder_budget nlohmann_json::nlohmann_json)
add_dependencies(test_encoder_budget wtex-simulate)
