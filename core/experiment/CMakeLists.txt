# Stage 3, the Monte-Carlo experiment: realize → simulate → identify, run after run; and the
# search for the least power at which its estimates land in the application set.
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math (the normal quantile of Wilson's interval)
add_library(foid_experiment monte_carlo.cc min_power_search.cc)
target_link_libraries(foid_experiment PUBLIC foid_simulation foid_identification PRIVATE Boost::headers)
