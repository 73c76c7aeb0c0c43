add_library(foid_client_lib csv_data.cc spec_file.cc text_report.cc progress_bar.cc query_filter.cc
  result_fetch.cc service_commands.cc service_connection.cc service_report.cc
  security/openssl_tool.cc security/project_ca.cc security/security_documents.cc)
target_link_libraries(foid_client_lib PUBLIC foid_job foid_transport)

add_executable(foid main.cc security/security_cli.cc)
target_link_libraries(foid PRIVATE foid_client_lib CLI11::CLI11)
install(TARGETS foid RUNTIME DESTINATION bin)
