# What foidd counts for /metrics and its Prometheus text exposition (no HTTP here).
add_library(foid_metrics histogram.cc prometheus_text.cc service_metrics.cc metrics_exposition.cc)
target_include_directories(foid_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_metrics PUBLIC foid_worker_pool foid_transport foid_store)
