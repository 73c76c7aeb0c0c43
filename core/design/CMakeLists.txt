# Stage 2, input design: the FIM basis of the OE model and the SDP formulation over it,
# solved by a foid_sdp backend.
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math (χ² quantiles)
add_library(foid_design design_objective.cc fisher_information.cc input_design.cc sdp_backend_name.cc design_program.cc
  output_error_power.cc ora_advisor.cc realized_information.cc
  design_recovery.cc robust_design.cc prior_information.cc)
target_link_libraries(foid_design PUBLIC foid_model foid_sdp PRIVATE Boost::headers)
