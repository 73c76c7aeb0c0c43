#include "server/store/document_pieces.h"

#include <string>

#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "server/store/sqlite_statement.h"
#include "server/store/transaction.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::TempDirectory;

class DocumentPiecesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = directory_.File("jobs.sqlite");
    JobStore::Open(path_);  // creates the schema
    database_.emplace(SqliteDatabase::Open(path_));
    // document_pieces references jobs (foreign_keys=ON): one job to hang documents on.
    database_->Execute(R"sql(
        INSERT INTO jobs (id, seq, request_id, client_id, kind, state, created_at, units_total,
                          spec)
        VALUES ('j', 1, 'r', 'c', 'simulate', 0, 0, 1, '{}'))sql");
  }

  void Write(int document, const std::string& text) {
    Transaction transaction(*database_);
    WriteDocument(*database_, "j", document, text);
    transaction.Commit();
  }

  int PieceCount(int document) {
    Statement count(*database_, "SELECT count(*) FROM document_pieces WHERE document = :d");
    count.Bind(":d", document);
    count.Step();
    return count.ColumnInt(0);
  }

  // Deterministic bytes that differ at every offset within a piece and across pieces.
  static std::string Bytes(std::size_t size) {
    std::string text(size, '\0');
    for (std::size_t i = 0; i < size; ++i) text[i] = static_cast<char>('a' + (i * 7 + i / 4093) % 26);
    return text;
  }

  TempDirectory directory_;
  std::string path_;
  std::optional<SqliteDatabase> database_;
};

TEST_F(DocumentPiecesTest, RoundTripsAcrossPieceBoundaries) {
  for (const std::size_t size : {std::size_t{1}, kStoredPieceBytes - 1, kStoredPieceBytes,
                                 kStoredPieceBytes + 1, 3 * kStoredPieceBytes + 17}) {
    const std::string text = Bytes(size);
    Write(0, text);
    EXPECT_EQ(ReadDocument(*database_, "j", 0), text) << size;
    EXPECT_EQ(DocumentBytes(*database_, "j", 0), static_cast<std::int64_t>(size));
    EXPECT_EQ(PieceCount(0), static_cast<int>((size + kStoredPieceBytes - 1) / kStoredPieceBytes));
  }
}

TEST_F(DocumentPiecesTest, RangesMatchTheSubstring) {
  const std::string text = Bytes(2 * kStoredPieceBytes + 500);
  Write(kJobResultDocument, text);
  const std::int64_t piece = static_cast<std::int64_t>(kStoredPieceBytes);
  for (const std::int64_t offset : {std::int64_t{0}, piece - 3, piece, 2 * piece + 499,
                                    2 * piece + 500, 2 * piece + 501}) {
    for (const std::size_t length : {std::size_t{1}, std::size_t{10}, kStoredPieceBytes + 5}) {
      const std::string expected =
          static_cast<std::size_t>(offset) >= text.size()
              ? std::string()
              : text.substr(static_cast<std::size_t>(offset), length);
      EXPECT_EQ(ReadDocumentRange(*database_, "j", kJobResultDocument, offset, length), expected)
          << "offset " << offset << " length " << length;
    }
  }
}

TEST_F(DocumentPiecesTest, RewritingReplacesEveryOldPiece) {
  Write(1, Bytes(3 * kStoredPieceBytes));
  Write(1, "short");
  EXPECT_EQ(ReadDocument(*database_, "j", 1), "short");
  EXPECT_EQ(PieceCount(1), 1);
  Write(1, "");
  EXPECT_EQ(PieceCount(1), 0);
  EXPECT_EQ(ReadDocument(*database_, "j", 1), "");
  EXPECT_EQ(DocumentBytes(*database_, "j", 1), 0);
}

TEST_F(DocumentPiecesTest, DocumentsOfOneJobAreSeparate) {
  Write(kJobResultDocument, "result");
  Write(0, "unit zero");
  EXPECT_EQ(ReadDocument(*database_, "j", kJobResultDocument), "result");
  EXPECT_EQ(ReadDocument(*database_, "j", 0), "unit zero");
}

}  // namespace
}  // namespace foid::store
