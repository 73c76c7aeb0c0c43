#pragma once

#include <string>

namespace foid::server {

/// The default daemon id (foidd --daemon-id): "HOST-XXXXXXXX", the host name and 8 hex digits
/// of a hash (FNV-1a, 32 bits) of the database file's absolute path, distinct for two daemons
/// on one host (two databases: DatabaseLock forbids sharing one). A database keeps the id of
/// its first start (StoredDaemonId::Adopt): its jobs live in that file, so a restarted
/// daemon is the same one to clients even with another host name (a new container on the same
/// volume) or path.
std::string DefaultDaemonId(const std::string& database_path);

/// This machine's host name ("localhost" if it has none).
std::string HostName();

/// Throws InvalidArgument naming --daemon-id unless `id` is 1..128 characters of
/// [A-Za-z0-9._-] (it appears in replies, results and client command lines).
void CheckDaemonId(const std::string& id);

}  // namespace foid::server
