# Stage 4, the job layer: the JSON contract (parse + validate) and the in-process runner
# shared by the CLI and the daemon. The numerics stay in the stages below; this adds JSON.
# A job's kind alone (its names): the store and the client name kinds without the parser.
add_library(foid_job_kind job_kind.cc)
target_link_libraries(foid_job_kind PUBLIC foid_core_errors)

add_library(foid_job json_reader.cc json_archive.cc job_result.cc result_parts.cc json_text.cc nearest_name.cc data_section.cc identify_data.cc job_spec.cc spec_enums.cc job_work_bounds.cc
  design_section.cc campaign_section.cc
  min_power_section.cc
  placement_section.cc
  robust_section.cc
  signal_section.cc signal_jobs.cc amplitude_design.cc
  identify_section.cc identify_jobs.cc advise_section.cc advise_jobs.cc
  job_runner.cc design_jobs.cc campaign_jobs.cc robust_jobs.cc min_power_jobs.cc
  experiment_units.cc experiment_input_cache.cc monte_carlo_json.cc heap_retention.cc)
target_link_libraries(foid_job PUBLIC foid_job_kind foid_experiment foid_design nlohmann_json::nlohmann_json)
