# foidd: the DDS front, the scheduler, the SQLite store and the supervised worker processes.
add_subdirectory(store)
add_subdirectory(worker)
