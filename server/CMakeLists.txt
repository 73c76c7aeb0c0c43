# foidd: the DDS front, the scheduler, the SQLite store and the supervised worker processes.
add_subdirectory(log)
add_subdirectory(store)
add_subdirectory(worker)
add_subdirectory(metrics)
add_subdirectory(http)

add_library(foid_server admission_queue.cc campaign_handlers.cc daemon.cc daemon_id.cc disk_full_spell.cc fair_request_queue.cc
  job_admission.cc job_views.cc maintenance_handlers.cc recent_replies.cc retention_sweep.cc
  peer_reconcile.cc query_page.cc request_decoder.cc request_handlers.cc result_pages.cc scheduler.cc
  spread_coordinator.cc spread_plan.cc time_format.cc)
target_include_directories(foid_server PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(foid_server PRIVATE FOID_VERSION="${PROJECT_VERSION}")
target_link_libraries(foid_server PUBLIC foid_job foid_store foid_worker_pool foid_transport foid_metrics
                                  foid_http foid_log)

add_executable(foidd main.cc)
target_link_libraries(foidd PRIVATE foid_server foid_service_notify CLI11::CLI11)
# foidd finds its workers beside itself (in the build tree as once installed).
set_target_properties(foid-worker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(foidd foid-worker)
install(TARGETS foidd foid-worker RUNTIME DESTINATION bin)
