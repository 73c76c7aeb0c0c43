# Input design: the SDP formulation over the FIM basis, solved by a foid_sdp backend.
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math (χ² quantiles)
add_library(foid_design input_design.cc design_program.cc)
target_link_libraries(foid_design PUBLIC foid_core foid_sdp PRIVATE Boost::headers)
