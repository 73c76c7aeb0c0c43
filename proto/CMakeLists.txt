# The wire types (generated C from foid.idl) and the RAII request-reply layer over the
# Cyclone DDS C API that foidd and foid share.
idlc_generate(TARGET foid_wire FILES foid.idl)

add_library(foid_transport
  daemon_presence.cc
  dds_entity.cc
  dds_error.cc
  filtered_reader.cc
  job_event_listener.cc
  participant.cc
  qos.cc
  reply_status.cc
  request_client.cc
  request_server.cc
  result_paging.cc
  security_qos.cc
  uuid.cc
  wait_set.cc
  wire_codec.cc
)
target_include_directories(foid_transport PUBLIC ${PROJECT_SOURCE_DIR})
# foid_wire is an interface library carrying the generated foid.c: linked PRIVATE, foid.c is
# compiled once, into foid_transport, and the generated header stays out of the public API.
# result_paging.h speaks JSON (nlohmann, header-only).
target_link_libraries(foid_transport PUBLIC CycloneDDS::ddsc nlohmann_json::nlohmann_json PRIVATE foid_wire ${CMAKE_DL_LIBS})
