# The SDP layer: the solver-neutral problem (semidefinite_program) and two backends.
# DSDP and CSDP ship no CMake config on Debian, so they are found by header and library.
find_path(DSDP_INCLUDE_DIR dsdp/dsdp5.h REQUIRED)
find_library(DSDP_LIBRARY dsdp REQUIRED)
find_path(CSDP_INCLUDE_DIR csdp/declarations.h REQUIRED)
find_library(CSDP_LIBRARY sdp REQUIRED)
# Debian's libsdp.so leaves its BLAS/LAPACK symbols (dgemm_, dpotrf_ …) unresolved.
find_package(LAPACK REQUIRED)
find_package(BLAS REQUIRED)

add_library(foid_sdp semidefinite_program.cc coupling_reduction.cc dsdp_solver.cc csdp_solver.cc)
# Vendor headers stay private: the public headers name no DSDP or CSDP type.
target_include_directories(foid_sdp SYSTEM PRIVATE ${DSDP_INCLUDE_DIR} ${CSDP_INCLUDE_DIR})
# CSDP's index.h switches its index macros to 64-bit arithmetic under BIT64; the Debian
# build does not define it and the data structures use int either way, so neither do we.
target_link_libraries(foid_sdp
  PUBLIC foid_core_errors Eigen3::Eigen
  PRIVATE ${DSDP_LIBRARY} ${CSDP_LIBRARY} LAPACK::LAPACK BLAS::BLAS)
