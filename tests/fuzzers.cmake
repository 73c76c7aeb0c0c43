# libFuzzer targets (clang: -DFOID_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER=clang++), each
# beside the unit it exercises; tests/run_fuzzers.sh builds and runs them. Built with ASan,
# UBSan and libFuzzer's coverage, and from only the sources they reach (not the whole library
# graph): the short CI setting then builds in about a minute.
set(foid_fuzz_parser_sources
  core/invalid_argument.cc core/invariant.cc core/job/json_text.cc core/job/json_reader.cc core/job/job_spec.cc
  core/job/job_kind.cc
  core/job/spec_enums.cc
  core/job/design_section.cc core/job/identify_section.cc core/job/job_work_bounds.cc
  core/job/campaign_section.cc core/design/prior_information.cc core/design/sdp_backend_name.cc
  core/job/advise_section.cc
  core/job/min_power_section.cc
  core/job/placement_section.cc
  core/job/robust_section.cc
  core/job/signal_section.cc core/job/data_section.cc core/job/nearest_name.cc
  # design.signal's families by name, input.c checked to be a spectrum (SpectrumMinimum)
  core/simulation/signal_family_name.cc core/simulation/input_realization.cc
  core/simulation/white_noise.cc
  # the advise section checks plant_ora against the advisor's candidate bands
  core/design/design_objective.cc core/design/ora_advisor.cc core/design/output_error_power.cc
  core/model/fractional_plant.cc core/model/ora.cc core/model/state_space.cc
  # model.structure and identification.estimate are validated by the identification stage
  core/identification/oe_initialization.cc core/identification/fractional_order_fit.cc
  core/identification/oe_identification.cc core/identification/oe_levenberg_marquardt.cc
  core/identification/oe_predictor.cc core/identification/identification_options.cc
  core/identification/data_preprocessing.cc
  core/model/polynomial.cc core/model/continuous_model.cc core/model/zero_order_hold.cc
  core/model/discrete_oe_model.cc)
# request_decoder.cc reads every method's body, prune's and backup's included.
set(foid_fuzz_decoder_sources
  server/request_decoder.cc server/time_format.cc server/store/job_state.cc)
list(TRANSFORM foid_fuzz_parser_sources PREPEND ${PROJECT_SOURCE_DIR}/)
list(TRANSFORM foid_fuzz_decoder_sources PREPEND ${PROJECT_SOURCE_DIR}/)

add_library(foid_fuzz_parser STATIC ${foid_fuzz_parser_sources})
target_include_directories(foid_fuzz_parser PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_fuzz_parser PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
add_library(foid_fuzz_decoder STATIC ${foid_fuzz_decoder_sources})
target_link_libraries(foid_fuzz_decoder PUBLIC foid_fuzz_parser SQLite::SQLite3)

function(foid_add_fuzzer name source)
  add_executable(${name} ${PROJECT_SOURCE_DIR}/tests/${source} ${ARGN})
  target_link_libraries(${name} PRIVATE foid_fuzz_decoder)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endfunction()

add_custom_target(fuzzers)
foid_add_fuzzer(job_spec_fuzzer core/job/job_spec_fuzzer.cc)
foid_add_fuzzer(request_decoder_fuzzer server_parts/request_decoder_fuzzer.cc)
foid_add_fuzzer(csv_data_fuzzer client/csv_data_fuzzer.cc ${PROJECT_SOURCE_DIR}/client/csv_data.cc)
foid_add_fuzzer(query_filter_fuzzer server_parts/query_filter_fuzzer.cc
  ${PROJECT_SOURCE_DIR}/client/query_filter.cc)
foid_add_fuzzer(http_request_guard_fuzzer server_parts/http_request_guard_fuzzer.cc
  ${PROJECT_SOURCE_DIR}/server/http/request_guard.cc)
