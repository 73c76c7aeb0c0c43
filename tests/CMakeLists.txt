include(GoogleTest)

# One executable per unit: tests/<area>/<unit>_test.cc.
function(foid_add_test_directory directory library)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${directory}/*_test.cc)
  foreach(source IN LISTS test_sources)
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endforeach()
endfunction()

foid_add_test_directory(core foid_core)
foid_add_test_directory(job foid_job)
foid_add_test_directory(client foid_client_lib)

# The CLI test drives the real `foid` binary.
target_compile_definitions(cli_test PRIVATE FOID_CLI="$<TARGET_FILE:foid>"
                                            FOID_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(cli_test foid)
foid_add_test_directory(sdp foid_sdp)
foid_add_test_directory(design foid_design)
foid_add_test_directory(proto foid_transport)
foid_add_test_directory(store foid_store)
foid_add_test_directory(worker foid_worker_pool)
