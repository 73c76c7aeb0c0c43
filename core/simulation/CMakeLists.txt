# Stage 2, the experiment's signals: seeded white noise, test inputs, an input realized from
# a designed spectrum, and the continuous plant sampled under it (SUNDIALS CVODE or the exact
# ZOH recursion), and the exact fractional plant's step response (Grünwald–Letnikov).
add_library(foid_simulation
  fractional_step_response.cc
  input_realization.cc
  sampled_simulation.cc
  test_input.cc
  white_noise.cc
)
target_link_libraries(foid_simulation
  PUBLIC foid_model
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense)
