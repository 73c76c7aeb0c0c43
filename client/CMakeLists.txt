find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math (the χ² quantile of the ellipses)

# The figures and the HTML page of a result document: gnuplot as a child process, no DDS, no
# SQLite, no command line. `foid plot`/`foid report` and foidd's dashboard (server/http) link it.
add_library(foid_report parameter_names.cc counted_noun.cc number_text.cc identified_model.cc
  plot/gnuplot_script.cc plot/plot_input.cc plot/figures.cc plot/spectrum_figure.cc
  plot/signal_figure.cc plot/ellipses_figure.cc plot/accuracy_figures.cc plot/model_figures.cc
  plot/estimate_uncertainty.cc report/html_report.cc report/figure_captions.cc)
target_include_directories(foid_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_report PUBLIC foid_job foid_simulation PRIVATE Boost::headers)

add_library(foid_client_lib csv_data.cc spec_file.cc text_report.cc signal_report.cc robust_report.cc min_power_report.cc advice_report.cc campaign_report.cc progress_bar.cc query_filter.cc
  client_participant.cc command_error.cc daemon_merge.cc error_printer.cc final_state.cc maintenance_commands.cc result_fetch.cc result_source.cc service_commands.cc
  service_connection.cc service_report.cc
  export/export_data.cc export/csv_export.cc export/json_export.cc export/mat_export.cc
  export/matio_library.cc
  export/export_command.cc
  security/openssl_tool.cc security/project_ca.cc security/security_documents.cc)
# matio is opened at the first MAT export, not linked (client/export/matio_library.h): only its
# headers are compiled against, and the name of the library they belong to is read here.
find_library(FOID_MATIO_LIBRARY NAMES ${MATIO_LIBRARIES} HINTS ${MATIO_LIBRARY_DIRS} REQUIRED)
file(REAL_PATH "${FOID_MATIO_LIBRARY}" matio_file)
get_filename_component(matio_file_name "${matio_file}" NAME)
if(NOT matio_file_name MATCHES "^(libmatio\\.so\\.[0-9]+)")
  message(FATAL_ERROR "cannot tell the soname of ${matio_file} (expected libmatio.so.N…)")
endif()
set(FOID_MATIO_SONAME "${CMAKE_MATCH_1}")
message(STATUS "foid: MAT export opens ${FOID_MATIO_SONAME}")
target_link_libraries(foid_client_lib PUBLIC foid_report foid_job foid_transport PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(foid_client_lib PRIVATE ${MATIO_INCLUDE_DIRS})
set_source_files_properties(export/matio_library.cc PROPERTIES
  COMPILE_DEFINITIONS "FOID_MATIO_SONAME=\"${FOID_MATIO_SONAME}\"")

# `foid plot` and `foid report`: figures drawn by gnuplot (a child process) and the HTML page.
add_library(foid_plot_lib plot/plot_command.cc realize/realize_command.cc campaign_commands.cc)
target_link_libraries(foid_plot_lib PUBLIC foid_report foid_client_lib foid_simulation CLI11::CLI11)

configure_file(foid_version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/client/foid_version.h @ONLY)
add_executable(foid main.cc command_line_errors.cc security/security_cli.cc)
target_include_directories(foid PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(foid PRIVATE foid_client_lib foid_plot_lib CLI11::CLI11)
install(TARGETS foid RUNTIME DESTINATION bin)
install(FILES completion/foid.bash DESTINATION share/bash-completion/completions RENAME foid)
