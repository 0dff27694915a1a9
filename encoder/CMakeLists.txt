# Offline tools: no Vulkan here. Libraries from the bottom up: core (the
# pipeline's building blocks and the Method interface), budget (the budget
# solvers), methods (one class per encoding method, make_method), pipeline
# (the stage list: encode_session); then the programs wtex-encode, wtex-eval
# and wtex-rd.
foreach(part core budget methods pipeline encode eval rd)
  add_subdirectory(${part})
endforeach()
