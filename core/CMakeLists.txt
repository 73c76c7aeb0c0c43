add_library(foid_core
  continuous_model.cc
  discrete_oe_model.cc
  fisher_information.cc
  fractional_plant.cc
  input_realization.cc
  invalid_argument.cc
  monte_carlo.cc
  oe_identification.cc
  oe_levenberg_marquardt.cc
  oe_predictor.cc
  ora.cc
  polynomial.cc
  sampled_simulation.cc
  state_space.cc
  test_input.cc
  white_noise.cc
  zero_order_hold.cc
)
target_include_directories(foid_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_core
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense)
add_subdirectory(job)
add_subdirectory(sdp)
add_subdirectory(design)
