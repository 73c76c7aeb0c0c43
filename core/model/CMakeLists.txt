# Stage 1, the model: fractional plant → ORA → continuous state space → ZOH → OE model.
add_library(foid_model
  continuous_model.cc
  discrete_oe_model.cc
  fractional_plant.cc
  ora.cc
  polynomial.cc
  state_space.cc
  zero_order_hold.cc
)
target_link_libraries(foid_model PUBLIC foid_core_errors Eigen3::Eigen)
