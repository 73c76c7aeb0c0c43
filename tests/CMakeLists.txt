include(GoogleTest)

# What every test may use (tests/support): the one polling wait, and the skip that CI turns into
# a failure for a missing tool.
add_library(foid_test_support STATIC support/wait_until.cc support/required_tool.cc
                                     support/headless_chromium.cc)
target_include_directories(foid_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_test_support PUBLIC GTest::gtest nlohmann_json::nlohmann_json)

# One executable per unit: tests/<area>/<unit>_test.cc.
function(foid_add_test_directory directory library)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${directory}/*_test.cc)
  foreach(source IN LISTS test_sources)
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${library} foid_test_support GTest::gtest_main)
    # One OpenBLAS thread, as the workers and the Docker build run: on these small problems
    # threaded OpenBLAS spins (perf: ~30 % of the design sweep's samples in sched_yield), and
    # on a loaded 2-core machine the sweep hit its 300 s timeout with it (130 s with one).
    # FOID_TEST_STALL_REPORT_S: a daemon test still running 30 s before its timeout prints
    # its processes' stacks and aborts (tests/server/daemon_harness.cc).
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 300
                         ENVIRONMENT "OPENBLAS_NUM_THREADS=1;FOID_TEST_STALL_REPORT_S=270")
  endforeach()
endfunction()

foid_add_test_directory(support foid_test_support)
# core/, mirrored by stage: each stage's tests link only that stage.
foid_add_test_directory(core/model foid_model)
foid_add_test_directory(core/simulation foid_simulation)
foid_add_test_directory(core/identification foid_identification)
foid_add_test_directory(core/sdp foid_sdp)
foid_add_test_directory(core/design foid_design)
foid_add_test_directory(core/experiment foid_experiment)
foid_add_test_directory(core/job foid_job)
target_compile_definitions(advise_jobs_test PRIVATE FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(job_result_test PRIVATE FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(result_parts_test PRIVATE FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(campaign_job_test PRIVATE FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(campaign_rig_test PRIVATE FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
# Tests that draw their signals from the simulation stage (seeded noise, a realized input).
foreach(test oe_identification_test oe_initialization_test fractional_order_fit_test oe_predictor_test input_design_test
             realized_information_test)
  target_link_libraries(${test} PRIVATE foid_simulation)
endforeach()
foid_add_test_directory(client foid_client_lib)
target_compile_definitions(client_participant_test PRIVATE
  FOID_CYCLONEDDS_LOOPBACK_XML="${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml")
# foid plot and foid report: the figures through the real gnuplot, the page through headless
# Chromium (each skips with the Debian package's name when the program is missing).
foid_add_test_directory(client/plot foid_plot_lib)
foid_add_test_directory(client/report foid_plot_lib)
find_package(PNG REQUIRED)  # the report test reads Chromium's screenshot
target_link_libraries(html_report_test PRIVATE PNG::PNG)

# The CLI test drives the real `foid` binary.
target_compile_definitions(cli_test PRIVATE FOID_CLI="$<TARGET_FILE:foid>"
                                            FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                                            FOID_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test foid)
# The export test reads foid's files back with scipy: Debian's python3 (python3-scipy), not
# whichever python3 comes first on PATH (a pyenv or venv one may lack scipy).
find_program(FOID_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FOID_SYSTEM_PYTHON3 NAMES python3)
target_compile_definitions(export_test PRIVATE FOID_CLI="$<TARGET_FILE:foid>"
                                               FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                                               FOID_PYTHON3="${FOID_SYSTEM_PYTHON3}"
                                               FOID_EXPORT_CHECK="${CMAKE_CURRENT_SOURCE_DIR}/client/export_check.py")
add_dependencies(export_test foid)
target_compile_definitions(completion_test PRIVATE FOID_CLI="$<TARGET_FILE:foid>"
                                                   FOID_COMPLETION="${PROJECT_SOURCE_DIR}/client/completion/foid.bash")
add_dependencies(completion_test foid)
target_compile_definitions(realize_command_test PRIVATE FOID_CLI="$<TARGET_FILE:foid>"
                                                        FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(realize_command_test foid)
# The command blocks of README.md and docs/*.md, run from a copy of the repository with the
# built foid on PATH; and every relative link of those pages and bench/results.md.
target_compile_definitions(readme_commands_test PRIVATE FOID_CLI="$<TARGET_FILE:foid>"
                                                        FOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(readme_commands_test foid)
target_compile_definitions(doc_links_test PRIVATE FOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foid_add_test_directory(proto foid_transport)
foid_add_test_directory(store foid_store)
foid_add_test_directory(worker foid_worker_pool)

# The worker tests run the real foid-worker and build tasks from the committed examples.
target_link_libraries(worker_loop_test PRIVATE foid_worker_loop)
foreach(test worker_loop_test worker_process_test worker_pool_test)
  target_link_libraries(${test} PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(${test} PRIVATE FOID_WORKER="$<TARGET_FILE:foid-worker>"
                                             FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(${test} foid-worker)
endforeach()

# proto: the loopback-only Cyclone DDS configuration for the transport tests, and the test
# service as a process of its own for the tests that cross the loopback network.
add_executable(proto_test_service proto/test_service_main.cc)
target_link_libraries(proto_test_service PRIVATE foid_transport)
foreach(proto_test IN ITEMS request_reply_test job_event_test job_event_history_test loopback_test
                          daemon_presence_test)
  target_compile_definitions(${proto_test} PRIVATE
    FOID_CYCLONEDDS_LOOPBACK_XML="${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml")
endforeach()
# The wire-type test reads the idlc-generated header, which foid_transport keeps private.
target_include_directories(daemon_presence_test PRIVATE
  $<TARGET_PROPERTY:foid_wire,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(loopback_test PRIVATE
  FOID_PROTO_TEST_SERVICE="$<TARGET_FILE:proto_test_service>")
add_dependencies(loopback_test proto_test_service)

# server: end-to-end tests of the real foidd (and the real foid client) over loopback DDS,
# each test process on a DDS domain of its own and a fresh SQLite file.
# netns_hosts: separate network namespaces as hosts (tests/server/remote_hosts_test.cc).
# foid_request_flooder: a hostile participant that floods foidd and reads its replies slowly
# (tests/server/daemon_flood_test.cc, bench/flood_bench.cc).
add_executable(foid_request_flooder support/request_flooder_main.cc)
target_link_libraries(foid_request_flooder PRIVATE foid_transport foid_wire foid_test_support
                                                   CLI11::CLI11 nlohmann_json::nlohmann_json)
add_library(foid_daemon_harness STATIC server/daemon_harness.cc server/flood_probe.cc server/crowd_probe.cc
                                       server/http_exchange.cc server/prometheus_text_parser.cc
                                       server/rig_csv.cc support/netns_hosts.cc)
target_link_libraries(foid_daemon_harness PUBLIC foid_transport nlohmann_json::nlohmann_json)
target_compile_definitions(foid_daemon_harness PUBLIC
  FOIDD="$<TARGET_FILE:foidd>"
  FOID_WORKER="$<TARGET_FILE:foid-worker>"
  FOID_CLI="$<TARGET_FILE:foid>"
  FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FOID_REQUEST_FLOODER="$<TARGET_FILE:foid_request_flooder>"
  FOID_CYCLONEDDS_LOOPBACK_XML="${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml")
add_dependencies(foid_daemon_harness foidd foid-worker foid foid_request_flooder)
foid_add_test_directory(server foid_daemon_harness)
target_compile_definitions(systemd_unit_test PRIVATE
  FOID_SYSTEMD_UNIT="${PROJECT_SOURCE_DIR}/deploy/systemd/foidd.service")
target_link_libraries(foid_daemon_harness PUBLIC foid_test_support)  # the harness's waits
# The daemon's parts (admission, views, time formats) and the client's, without DDS.
foid_add_test_directory(server_parts foid_server)
file(GLOB server_parts_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server_parts/*_test.cc)
foreach(source IN LISTS server_parts_tests)
  get_filename_component(name ${source} NAME_WE)
  target_link_libraries(${name} PRIVATE foid_client_lib)
endforeach()
target_compile_definitions(job_admission_test PRIVATE FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(robust_jobs_test PRIVATE FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
# The handlers' test runs a rig campaign's step-0 job through the real scheduler and worker.
target_compile_definitions(request_handlers_admission_test PRIVATE
  FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples" FOID_WORKER="$<TARGET_FILE:foid-worker>")
add_dependencies(request_handlers_admission_test foid-worker)
# The fault tests lock and edit the daemon's SQLite file directly.
target_link_libraries(daemon_faults_test PRIVATE foid_store)
target_link_libraries(daemon_identity_test PRIVATE foid_store)
target_link_libraries(daemon_kill_test PRIVATE foid_store)
target_link_libraries(damaged_database_test PRIVATE foid_store)
# The HTTP test reads the store's ISO times back (server/time_format.h).
target_link_libraries(daemon_http_test PRIVATE foid_server)
target_link_libraries(daemon_dashboard_test PRIVATE PNG::PNG)  # reads Chromium's screenshot
# The campaign test simulates the rig's plant with core (as the simulated campaign does).
target_link_libraries(daemon_campaign_test PRIVATE foid_job)
# The security test writes a raw Request as a viewer (the generated C types of foid.idl).
target_link_libraries(daemon_security_test PRIVATE foid_wire)

# The hostile-input corpus, through the real foid and foidd (tests/hostile/cases.json).
foid_add_test_directory(hostile foid_daemon_harness)
target_compile_definitions(hostile_input_test PRIVATE FOID_HOSTILE="${CMAKE_CURRENT_SOURCE_DIR}/hostile")

# The Python package (python/, docs/python.md): its pytest suite, one CTest test per file so
# that CTest runs them in parallel, each with the package of this build tree on PYTHONPATH and
# the built programs it compares against or starts (a real foidd on a loopback domain).
if(FOID_BUILD_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file IN LISTS python_tests)
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${FOID_PYTHON3} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;OPENBLAS_NUM_THREADS=1;FOID_CLI=$<TARGET_FILE:foid>;FOIDD=$<TARGET_FILE:foidd>;FOID_WORKER=$<TARGET_FILE:foid-worker>;FOID_EXAMPLES=${PROJECT_SOURCE_DIR}/examples;FOID_HOSTILE=${CMAKE_CURRENT_SOURCE_DIR}/hostile;FOID_CYCLONEDDS_LOOPBACK_XML=${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-loopback.xml;FOID_SOURCE_DIR=${PROJECT_SOURCE_DIR};FOID_BINARY_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
endif()
