# The budget solvers (docs/encoder.md, "Budgets"): a coefficient count, a
# PSNR target, the compact byte split and the albedo-step bisection.
add_library(wtex_encoder_budget STATIC
  coefficient_coding.cpp
  coefficient_count.cpp
  psnr_search.cpp
  size_fit.cpp
  byte_split.cpp
  albedo_bisection.cpp
)
target_link_libraries(wtex_encoder_budget PUBLIC wtex_encoder_core)
