file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
# The admission, finished-jobs and security benches are plain programs of their own (below), not
# Google Benchmarks.
list(FILTER bench_sources EXCLUDE REGEX
  "/(admission|finished_jobs|security|flood|crowd|store_size|store_query)_bench\\.cc$")
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE foid_job benchmark::benchmark_main)
endforeach()

# foid_service_bench: foidd's round trips, design-job throughput and experiment time, measured
# from outside on foidd children of its own (a plain main: multi-process wall-clock times are
# not what Google Benchmark repeats). bench/run_service_bench.sh runs it beside ddsperf.
add_executable(foid_service_bench service_bench/main.cc service_bench/harness.cc
  service_bench/round_trips.cc service_bench/design_jobs.cc service_bench/experiment.cc)
target_link_libraries(foid_service_bench PRIVATE foid_transport nlohmann_json::nlohmann_json
                                                 CLI11::CLI11)
target_compile_definitions(foid_service_bench PRIVATE
  FOIDD="$<TARGET_FILE:foidd>"
  FOID_WORKER="$<TARGET_FILE:foid-worker>"
  FOID_CLI="$<TARGET_FILE:foid>"
  FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FOID_CYCLONEDDS_LOOPBACK_XML="${PROJECT_SOURCE_DIR}/tests/cyclonedds-loopback.xml")
add_dependencies(foid_service_bench foidd foid-worker foid)

# The job store's hot calls on a real file (fsync per commit).
target_link_libraries(store_bench PRIVATE foid_store)

# foid_store_size_bench: the database's size after 10^5 small finished jobs, stored through the
# JobStore calls foidd makes (a plain main: the number is a size, not a time).
add_executable(foid_store_size_bench store_size_bench.cc)
target_link_libraries(foid_store_size_bench PRIVATE foid_server foid_store foid_job CLI11::CLI11)
# foid_store_query_bench: `foid list` and `foid query` times on such a database.
add_executable(foid_store_query_bench store_query_bench.cc)
target_link_libraries(foid_store_query_bench PRIVATE foid_store CLI11::CLI11 nlohmann_json::nlohmann_json)

# Starting a foid-worker, as the pool does after every crash, time limit or cancellation.
target_link_libraries(worker_bench PRIVATE foid_worker_pool)
target_compile_definitions(worker_bench PRIVATE FOID_WORKER="$<TARGET_FILE:foid-worker>")
add_dependencies(worker_bench foid-worker)
# foid_admission_bench: health round trips while foidd admits the largest jobs it accepts (a
# plain main on the tests' foidd harness, so only with FOID_BUILD_TESTS).
if(TARGET foid_daemon_harness)
  add_executable(foid_admission_bench admission_bench.cc)
  target_link_libraries(foid_admission_bench PRIVATE foid_daemon_harness)
  # foid_finished_jobs_bench: foidd's memory as it finishes 10^5 jobs.
  add_executable(foid_finished_jobs_bench finished_jobs_bench.cc)
  target_link_libraries(foid_finished_jobs_bench PRIVATE foid_daemon_harness CLI11::CLI11)
  # foid_security_bench: health and status round trips to a plain and a secured foidd side by
  # side, and the refusals of DDS Security (bench/results.md "DDS Security").
  add_executable(foid_security_bench security_bench.cc)
  target_link_libraries(foid_security_bench PRIVATE foid_daemon_harness)
  # foid_flood_bench: health round trips while another participant floods foidd.
  add_executable(foid_flood_bench flood_bench.cc)
  target_link_libraries(foid_flood_bench PRIVATE foid_daemon_harness CLI11::CLI11)
  # foid_crowd_bench: many clients joining foidd at once.
  add_executable(foid_crowd_bench crowd_bench.cc)
  target_link_libraries(foid_crowd_bench PRIVATE foid_daemon_harness CLI11::CLI11)
endif()

# foid_compare_probe: foid's side of bench/compare (the design SDP exported for cvxopt, and
# per-call CPU times of the design and of one Monte-Carlo run).
add_executable(foid_compare_probe compare/compare_probe.cc)
target_link_libraries(foid_compare_probe PRIVATE foid_job)
