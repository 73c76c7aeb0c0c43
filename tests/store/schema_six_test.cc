// The 5 → 6 step on a file written by the version 5 schema (documents as plain text pieces,
// auto_vacuum off): every result is still served byte for byte, in whole and by range, the
// outputs of a finished job's units go, a running job's stay, and new documents are stored
// compressed and read back exactly.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "server/store/document_codec.h"
#include "server/store/document_pieces.h"
#include "server/store/job_store.h"
#include "server/store/schema.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::TempDirectory;

constexpr char kDone[] = "00000000000000aa", kRunning[] = "00000000000000bb";

// Longer than two pieces, a piece boundary inside a 3-byte character.
std::string LongResult() {
  std::string text = R"({"y":[)";
  for (int k = 0; text.size() < 2 * kStoredPieceBytes + 777; ++k)
    text += std::to_string(k * 0.000123456789) + ",≥";
  return text + R"(0]})";
}

// A version 5 file as foidd wrote it: pieces are the text's bytes, 1 MiB each.
void WriteVersionFiveFile(const std::string& path, const std::string& result) {
  SqliteDatabase database = SqliteDatabase::Open(path);
  ApplyMigrations(database, Migrations().first(5));
  Statement job(database, R"sql(
      INSERT INTO jobs (id, seq, request_id, client_id, kind, state, created_at, units_total,
                        units_done, spec)
      VALUES (:id, :seq, :request, 'c', 'simulate', :state, 1.0, 1, :done, '{}'))sql");
  job.Bind(":id", kDone).Bind(":seq", 1).Bind(":request", "r1").Bind(":state", 2).Bind(":done", 1)
      .Run();
  job.Reset();
  job.Bind(":id", kRunning).Bind(":seq", 2).Bind(":request", "r2").Bind(":state", 1)
      .Bind(":done", 0).Run();
  Statement unit(database, R"sql(
      INSERT INTO job_units (job_id, unit_index, job_seq, state, payload)
      VALUES (:job, 0, :seq, :state, '{}'))sql");
  unit.Bind(":job", kDone).Bind(":seq", 1).Bind(":state", 2).Run();
  unit.Reset();
  unit.Bind(":job", kRunning).Bind(":seq", 2).Bind(":state", 1).Run();
  Statement piece(database, R"sql(
      INSERT INTO document_pieces (job_id, document, piece, bytes)
      VALUES (:job, :document, :piece, :bytes))sql");
  const auto put = [&](const char* job_id, int document, const std::string& text) {
    for (std::size_t start = 0, index = 0; start < text.size(); start += kStoredPieceBytes) {
      piece.Reset();
      piece.Bind(":job", job_id).Bind(":document", document)
          .Bind(":piece", static_cast<std::int64_t>(index++))
          .BindBlob(":bytes", std::string_view(text).substr(start, kStoredPieceBytes)).Run();
    }
  };
  put(kDone, kJobResultDocument, result);
  put(kDone, 0, R"({"unit":"done"})");
  put(kRunning, 0, R"({"unit":"kept"})");
}

int PragmaInt(SqliteDatabase& database, const std::string& pragma) {
  Statement select(database, "PRAGMA " + pragma);
  select.Step();
  return select.ColumnInt(0);
}

TEST(SchemaVersionSix, ServesTheOldPlainPiecesByteForByte) {
  TempDirectory directory;
  const std::string path = directory.File("v5.sqlite");
  const std::string result = LongResult();
  WriteVersionFiveFile(path, result);

  JobStore store = JobStore::Open(path);
  EXPECT_EQ(store.jobs().Find(kDone)->result_json, result);
  EXPECT_EQ(store.documents().ResultBytes(kDone), static_cast<std::int64_t>(result.size()));
  const auto piece = static_cast<std::int64_t>(kStoredPieceBytes);
  EXPECT_EQ(store.documents().ReadResultRange(kDone, piece - 5, 10), result.substr(kStoredPieceBytes - 5, 10));
  EXPECT_TRUE(store.units().OfJob(kDone).empty());  // a finished job's units: dropped (v7)
  EXPECT_EQ(store.units().OfJob(kRunning)[0].result_json, R"({"unit":"kept"})");

  SqliteDatabase database = SqliteDatabase::Open(path);
  EXPECT_EQ(SchemaVersion(database), CurrentSchemaVersion());  // 6, and on to the steps after it
  EXPECT_EQ(PragmaInt(database, "auto_vacuum"), 2);  // INCREMENTAL, after one VACUUM
  Statement plain(database, "SELECT count(*) FROM document_pieces WHERE encoding = 0");
  ASSERT_TRUE(plain.Step());
  EXPECT_EQ(plain.ColumnInt(0), 4);  // copied as they were: three result pieces, one output
  Statement integrity(database, "PRAGMA integrity_check");
  ASSERT_TRUE(integrity.Step());
  EXPECT_EQ(integrity.ColumnText(0), "ok");
}

TEST(SchemaVersionSix, AMigratedJobFinishesWithACompressedResult) {
  TempDirectory directory;
  const std::string path = directory.File("v5.sqlite");
  WriteVersionFiveFile(path, R"({"r":0})");
  JobStore store = JobStore::Open(path);
  const std::string result = LongResult();
  ASSERT_TRUE(store.units().Complete(kRunning, 0, R"({"unit":"new"})"));
  ASSERT_TRUE(store.jobs().Finish(kRunning, JobState::kDone, result, ""));
  EXPECT_EQ(store.jobs().Find(kRunning)->result_json, result);
  EXPECT_EQ(store.documents().ResultBytes(kRunning), static_cast<std::int64_t>(result.size()));
  for (const std::int64_t offset : {std::int64_t{0}, std::int64_t(kStoredPieceBytes) - 2,
                                    std::int64_t(2 * kStoredPieceBytes) + 700}) {
    EXPECT_EQ(store.documents().ReadResultRange(kRunning, offset, 100),
              result.substr(static_cast<std::size_t>(offset), 100))
        << offset;
  }
  SqliteDatabase database = SqliteDatabase::Open(path);
  Statement pieces(database, R"sql(
      SELECT count(*), sum(length(bytes)), sum(text_bytes) FROM document_pieces
      WHERE job_id = :job AND encoding = 1)sql");
  pieces.Bind(":job", kRunning);
  ASSERT_TRUE(pieces.Step());
  EXPECT_EQ(pieces.ColumnInt(0), 3);
  EXPECT_EQ(pieces.ColumnInt64(2), static_cast<std::int64_t>(result.size()));
  EXPECT_LT(pieces.ColumnInt64(1), pieces.ColumnInt64(2) / 2);
}

// A spec is stored as one zstd frame (a BLOB in jobs.spec) when that is smaller; the TEXT specs
// of older rows read as they are.
TEST(SchemaVersionSix, SpecsAreStoredCompressedAndOldOnesStillRead) {
  TempDirectory directory;
  const std::string path = directory.File("v5.sqlite");
  WriteVersionFiveFile(path, R"({"r":0})");
  JobStore store = JobStore::Open(path);
  EXPECT_EQ(store.jobs().Find(kDone)->spec_json, "{}");
  NewJob job{.request_id = "r3", .kind = JobKind::kSimulate, .units = {"{}"}};
  job.spec_json = R"({"input":{"power":1000.0,"seed":11,"type":"white"},"kind":"simulate",)"
                  R"("model_ora":{"band":[0.1,100.0],"pairs":1},"noise_seed":7,"samples":20})";
  const std::string id = store.jobs().Submit(job).job.id;
  EXPECT_EQ(store.jobs().Find(id)->spec_json, job.spec_json);
  EXPECT_EQ(store.jobs().FindByRequestId("r3")->spec_json, job.spec_json);
  SqliteDatabase database = SqliteDatabase::Open(path);
  Statement spec(database, "SELECT typeof(spec), length(spec) FROM jobs WHERE id = :id");
  spec.Bind(":id", id);
  ASSERT_TRUE(spec.Step());
  EXPECT_EQ(spec.ColumnText(0), "blob");
  EXPECT_LT(spec.ColumnInt(1), static_cast<int>(job.spec_json.size()) / 2);
}

TEST(PieceCodec, RoundTripsTextAndKeepsWhatDoesNotShrink) {
  PieceCodec codec;
  std::string bytes, text;
  const std::string json = R"({"error":null,"kind":"simulate","result":{"y":[0.5,0.25]}})";
  EXPECT_EQ(codec.Encode(json, bytes), PieceEncoding::kZstd);
  EXPECT_LT(bytes.size(), json.size());
  codec.AppendDecoded(PieceEncoding::kZstd, bytes, json.size(), text);
  EXPECT_EQ(text, json);
  EXPECT_EQ(codec.Encode("x", bytes), PieceEncoding::kText);
  EXPECT_EQ(bytes, "x");
}

TEST(PieceCodec, ADamagedFrameIsAStoreError) {
  PieceCodec codec;
  std::string bytes, text = "kept";
  codec.Encode(std::string(5000, 'a'), bytes);
  EXPECT_THROW(codec.AppendDecoded(PieceEncoding::kZstd, bytes, 4999, text), StoreError);
  EXPECT_THROW(codec.AppendDecoded(PieceEncoding::kZstd, bytes.substr(0, 3), 5000, text),
               StoreError);
  EXPECT_EQ(text, "kept");
}

// Stored frames are read with exactly these bytes: a changed dictionary would make every
// stored kZstd piece unreadable (document_codec.h).
TEST(PieceCodec, TheDictionaryIsFrozen) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a
  for (const char byte : kDocumentDictionary) {
    hash = (hash ^ static_cast<unsigned char>(byte)) * 1099511628211ull;
  }
  EXPECT_EQ(kDocumentDictionary.size(), 6748u);
  EXPECT_EQ(hash, 18255126267234591969ull);
}

}  // namespace
}  // namespace foid::store
