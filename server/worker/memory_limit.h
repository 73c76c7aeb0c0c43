#pragma once

#include <cstddef>
#include <string>

namespace foid::server {

// A worker's memory limit (RLIMIT_AS), applied by the worker itself once it has started.
//
// Why not by the supervisor before exec: OpenBLAS (Debian's libblas.so.3 once a
// libopenblas0 package is installed, as .ci/install_dependencies.sh does) maps a work buffer of
// 128 MiB at its first BLAS call that needs one, and OpenBLAS 0.3.21 (bookworm) retries that
// allocation forever when it fails (OpenMathLib/OpenBLAS#5289, fixed upstream in 0.3.30 by
// #5303): a worker started under a limit that leaves no room for the buffer spins at 100 %
// CPU in blas_memory_alloc, inside the first design's DSDP set-up, until the job's deadline.
// So the worker makes OpenBLAS map its buffer first (one 1×1 dsymv; OpenBLAS keeps the
// buffer for reuse, and with one BLAS thread one buffer is all it ever needs), then lowers its
// own RLIMIT_AS. Later allocations that the limit refuses fail as std::bad_alloc.

/// Makes the BLAS library allocate its work buffer now (a no-op for the reference BLAS).
void ReserveBlasWorkBuffer();

/// The process's address-space size now (VmSize), in bytes; 0 if /proc is unreadable.
std::size_t AddressSpaceBytes();

/// Sets RLIMIT_AS: the soft limit to `limit_mib` MiB, where a task's allocations start failing
/// as std::bad_alloc, and the hard limit to twice that, the headroom in which such a task
/// unwinds (below). Returns "" on success, else why not: the limit is below what the process
/// already maps (its start-up footprint), or setrlimit failed.
///
/// Why the headroom: destructors allocate. nlohmann::json frees an array through a temporary
/// vector as long as the array (json_value::destroy), so the unwinding of a task that ran out
/// of memory while it built a large result allocated again, and a throw from that destructor
/// ended the worker in std::terminate (WorkerProcess.MemoryLimitTurnsAnOversizeTaskInto…
/// failed so on one machine). operator new's handler therefore raises the soft limit to the
/// hard one when an allocation fails while an exception unwinds, and retries; every other
/// failure throws std::bad_alloc. The one case left is a destructor that runs out of memory
/// outside any unwinding (a result that itself fills the limit): the worker then dies and its
/// supervisor reports the signal.
std::string ApplyMemoryLimit(std::size_t limit_mib);

/// After a task: if its unwinding used the headroom, returns the freed heap to the system
/// (malloc_trim) and lowers the soft limit again. A no-op otherwise.
void EndTaskUnderMemoryLimit();

}  // namespace foid::server
