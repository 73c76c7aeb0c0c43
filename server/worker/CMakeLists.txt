# The worker processes and their supervisor. The SDP libraries keep global state and are
# not thread-safe, so each job unit runs in a foid-worker process; foid_worker_pool is the
# daemon's side (frames, one supervised child, the pool of slots) and needs no numerics.
find_package(Threads REQUIRED)

add_library(foid_worker_pool frame.cc worker_process.cc worker_pool.cc)
target_include_directories(foid_worker_pool PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foid_worker_pool PUBLIC Threads::Threads foid_core_errors)

find_package(BLAS REQUIRED)
add_library(foid_worker_loop worker_loop.cc memory_limit.cc)
target_link_libraries(foid_worker_loop PUBLIC foid_worker_pool foid_job foid_log PRIVATE BLAS::BLAS)

add_executable(foid-worker worker_main.cc)
target_link_libraries(foid-worker PRIVATE foid_worker_loop)
