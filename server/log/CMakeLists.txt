# The log every line of foidd and foid-worker goes through (text or JSON lines on fd 2, a
# --log-file reopened on SIGHUP), and foidd's sd_notify messages to systemd.
add_library(foid_log logger.cc log_file.cc)
target_include_directories(foid_log PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_log PUBLIC nlohmann_json::nlohmann_json)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(foid_service_notify service_notify.cc)
target_link_libraries(foid_service_notify PUBLIC foid_log PRIVATE PkgConfig::SYSTEMD)
