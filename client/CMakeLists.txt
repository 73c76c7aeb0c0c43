add_library(foid_client_lib csv_data.cc spec_file.cc text_report.cc)
target_link_libraries(foid_client_lib PUBLIC foid_job)

add_executable(foid main.cc)
target_link_libraries(foid PRIVATE foid_client_lib CLI11::CLI11)
