# The SQLite job store of foidd: connection, statement and transaction RAII, the schema and its
# migrations, the job/unit store and the one-daemon-per-database lock.
add_library(foid_store
  job_state.cc
  schema.cc
  sqlite_database.cc
  sqlite_statement.cc
  transaction.cc
)
target_include_directories(foid_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_store PUBLIC SQLite::SQLite3)
