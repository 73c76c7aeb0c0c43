# The SQLite job store of foidd: connection, statement and transaction RAII, the schema and its
# migrations, the job store and its parts (jobs, units, documents, parts, daemon id), the
# compressed documents and the one-daemon-per-database lock.
add_library(foid_store
  database_backup.cc
  database_check.cc
  database_lock.cc
  document_codec.cc
  document_dictionary.cc
  document_pieces.cc
  job_filter.cc
  job_prune.cc
  job_rows.cc
  job_state.cc
  job_store.cc
  part_rows.cc
  part_state.cc
  schema.cc
  sqlite_database.cc
  sqlite_failure.cc
  sqlite_statement.cc
  statement_cache.cc
  stored_campaigns.cc
  stored_daemon_id.cc
  stored_documents.cc
  stored_jobs.cc
  stored_parts.cc
  stored_units.cc
  transaction.cc
  unsynced_commits.cc
)
target_include_directories(foid_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_store PUBLIC SQLite::SQLite3 foid_core_errors foid_job_kind
                                PRIVATE zstd::libzstd_shared)
