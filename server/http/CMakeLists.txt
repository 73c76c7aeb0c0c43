# foidd --http: /metrics, the dashboard and the reports, over cpp-httplib (Debian's
# libcpp-httplib-dev, a compiled library: foidd links libcpp-httplib.so.0.11).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(foid_http http_options.cc request_guard.cc guarded_server.cc dashboard_page.cc
  report_cache.cc http_front.cc)
target_include_directories(foid_http PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_http PUBLIC foid_metrics foid_store foid_core_errors
                                PRIVATE foid_report PkgConfig::CPP_HTTPLIB)
# <httplib.h> brings in <resolv.h>, whose `_res` macro breaks Eigen's headers when a unity
# build (CMAKE_UNITY_BUILD) pastes a file that includes Eigen after one that includes httplib.
set_source_files_properties(guarded_server.cc http_front.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
