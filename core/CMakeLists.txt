# The numerical library, one target per stage of the pipeline (docs/design.md §1):
#
#   job ─▶ experiment ─▶ identification, simulation ─▶ model
#    │                                                  ▲
#    └──────────────▶ design ─▶ sdp                     │
#                        └──────────────────────────────┘
#
# Each stage links only the stages it may use, and foid_check_stage_includes below stops the
# configure step when a file includes a header of a stage its own stage may not use: the
# folders are the floor plan, and no arrow runs back up.

# Caller errors (foid::InvalidArgument) and invariant checks (FOID_INVARIANT): below every stage.
add_library(foid_core_errors invalid_argument.cc invariant.cc)
target_include_directories(foid_core_errors PUBLIC ${PROJECT_SOURCE_DIR})

# Fails the configure step when a source of `stage` includes "core/<other>/…" for an <other>
# that is neither `stage` nor in ALLOWED.
function(foid_check_stage_includes stage)
  cmake_parse_arguments(PARSE_ARGV 1 check "" "" "ALLOWED")
  file(GLOB stage_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.h
                                          ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cc)
  foreach(file IN LISTS stage_files)
    file(STRINGS ${file} includes REGEX "^#include \"core/[a-z_]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"core/([a-z_]+)/.*" "\\1" included_stage "${line}")
      if(NOT included_stage STREQUAL stage AND NOT included_stage IN_LIST check_ALLOWED)
        message(FATAL_ERROR "${file}: ${line} points from core/${stage}/ to core/${included_stage}/, "
                            "which ${stage} may not use (allowed: ${check_ALLOWED})")
      endif()
    endforeach()
  endforeach()
endfunction()

foid_check_stage_includes(model)
foid_check_stage_includes(sdp)
foid_check_stage_includes(simulation ALLOWED model)
foid_check_stage_includes(identification ALLOWED model)
foid_check_stage_includes(design ALLOWED model sdp)
foid_check_stage_includes(experiment ALLOWED model simulation identification)
foid_check_stage_includes(job ALLOWED model simulation identification design sdp experiment)

add_subdirectory(model)
add_subdirectory(sdp)
add_subdirectory(simulation)
add_subdirectory(identification)
add_subdirectory(design)
add_subdirectory(experiment)
add_subdirectory(job)
