// prune's and backup's bodies (server/request_decoder.h): every bad field refused with its name
// and rule, before the store is touched.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/invalid_argument.h"
#include "server/request_decoder.h"

namespace foid::server {
namespace {

using nlohmann::json;

std::string Refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const InvalidArgument& error) {
    return error.field() + ": " + error.rule();
  }
  return "accepted";
}

TEST(PruneBody, DefaultsToADryRunOfAFullBatch) {
  const PruneRequest request = ReadPruneBody(json{{"older_than_days", 30}});
  EXPECT_EQ(request.older_than_days, 30);
  EXPECT_TRUE(request.dry_run);
  EXPECT_EQ(request.filter.limit, 1000);
  EXPECT_FALSE(request.filter.state.has_value());
  EXPECT_FALSE(request.filter.kind.has_value());
}

TEST(PruneBody, ReadsEveryFilter) {
  const PruneRequest request = ReadPruneBody(json{{"older_than_days", 0.5},
                                                  {"status", "failed"},
                                                  {"kind", "design"},
                                                  {"dry_run", false},
                                                  {"limit", 10}});
  EXPECT_EQ(request.older_than_days, 0.5);
  EXPECT_EQ(request.filter.state, store::JobState::kFailed);
  EXPECT_EQ(request.filter.kind, JobKind::kDesign);
  EXPECT_FALSE(request.dry_run);
  EXPECT_EQ(request.filter.limit, 10);
}

TEST(PruneBody, RefusesBadFieldsNamingThem) {
  const auto prune = [](const json& body) { return Refusal([&] { ReadPruneBody(body); }); };
  EXPECT_EQ(prune(json::object()).rfind("older_than_days: ", 0), 0u);
  EXPECT_EQ(prune({{"older_than_days", -1}}),
            "older_than_days: must be from 0 to 36500 days (got -1.000000)");
  EXPECT_EQ(prune({{"older_than_days", 1}, {"status", "running"}}),
            "status: must be done, failed or cancelled: a queued or running job is never "
            "pruned (got \"running\")");
  EXPECT_EQ(prune({{"older_than_days", 1}, {"dry_run", "no"}}), "dry_run: must be true or false");
  EXPECT_EQ(prune({{"older_than_days", 1}, {"limit", 0}}),
            "limit: must be from 1 to 1000 (got 0)");
  EXPECT_EQ(prune({{"older_than_days", 1}, {"kind", "bake"}}).rfind("kind: must be ", 0), 0u);
  EXPECT_EQ(prune({{"older_than_days", 1}, {"older_then", 2}}).rfind("older_then", 0), 0u);
  EXPECT_EQ(prune(json::array()).rfind("body", 0), 0u);
}

TEST(BackupBody, WantsAnAbsolutePathOfBoundedLength) {
  EXPECT_EQ(ReadBackupBody(json{{"file", "/srv/foid/backup.sqlite"}}), "/srv/foid/backup.sqlite");
  const auto backup = [](const json& body) { return Refusal([&] { ReadBackupBody(body); }); };
  EXPECT_EQ(backup({{"file", "backup.sqlite"}}),
            "file: must be an absolute path on the daemon's machine (got \"backup.sqlite\")");
  EXPECT_EQ(backup({{"file", "/" + std::string(5000, 'a')}}),
            "file: must be at most 4096 bytes (got 5001)");
  EXPECT_EQ(backup(json::object()).rfind("file", 0), 0u);
}

}  // namespace
}  // namespace foid::server
