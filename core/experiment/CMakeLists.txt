# Stage 3, the Monte-Carlo experiment: realize → simulate → identify, run after run.
add_library(foid_experiment monte_carlo.cc)
target_link_libraries(foid_experiment PUBLIC foid_simulation foid_identification)
