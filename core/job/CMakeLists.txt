# The job layer: the JSON contract (parse + validate) and the in-process runner shared by
# the CLI and the daemon. Numerics stay in foid_core; this adds only JSON.
add_library(foid_job json_reader.cc job_spec.cc job_runner.cc design_jobs.cc
  experiment_units.cc monte_carlo_json.cc)
target_link_libraries(foid_job PUBLIC foid_core foid_design nlohmann_json::nlohmann_json)
