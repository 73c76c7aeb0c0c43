#pragma once

#include <string>

namespace foid::store {

/// Refuses a second foidd on the same database: an exclusive flock(2) on "<db path>.lock",
/// held for the life of the object, with the holder's pid written into the file for the
/// refusal message. The kernel drops the lock when the holder exits, however it exits, so a
/// crashed daemon leaves no stale lock behind (only its pid in the file, which the next holder
/// overwrites).
///
/// flock locks belong to an open file description: a second DatabaseLock on the same path
/// conflicts even inside the same process. The descriptor is close-on-exec, so worker
/// processes that foidd spawns do not keep the lock after foidd is gone; a child that is
/// forked without exec does share it.
class DatabaseLock {
 public:
  /// Throws StoreError "database <path> is in use by another foidd (pid N)" when the lock is
  /// held, and StoreError naming the system call for any other failure.
  explicit DatabaseLock(const std::string& db_path);
  ~DatabaseLock();

  DatabaseLock(DatabaseLock&& other) noexcept;
  DatabaseLock& operator=(DatabaseLock&& other) noexcept;
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

  /// "<db path>.lock".
  const std::string& lock_path() const { return lock_path_; }

 private:
  void Release() noexcept;

  std::string lock_path_;
  int descriptor_ = -1;
};

}  // namespace foid::store
