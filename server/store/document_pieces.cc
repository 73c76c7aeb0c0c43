#include "server/store/document_pieces.h"

#include <algorithm>

#include "server/store/document_codec.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"

namespace foid::store {
namespace {

PieceEncoding StoredEncoding(const Statement& row, int column) {
  const int value = row.ColumnInt(column);
  if (value != static_cast<int>(PieceEncoding::kText) &&
      value != static_cast<int>(PieceEncoding::kZstd)) {
    throw StoreError("stored piece encoding " + std::to_string(value) + " is not a PieceEncoding");
  }
  return static_cast<PieceEncoding>(value);
}

// Appends the text of every piece `select` returns (encoding, text_bytes, bytes), in order.
void AppendPieces(Statement& select, std::string& text) {
  PieceCodec codec;
  std::string bytes;
  while (select.Step()) {
    bytes.clear();
    select.AppendColumnBytes(2, bytes);
    codec.AppendDecoded(StoredEncoding(select, 0), bytes,
                        static_cast<std::size_t>(select.ColumnInt64(1)), text);
  }
}

}  // namespace

void WriteDocument(SqliteDatabase& database, std::string_view job_id, int document,
                   std::string_view text) {
  Statement remove(database,
                   "DELETE FROM document_pieces WHERE job_id = :job_id AND document = :document");
  remove.Bind(":job_id", job_id).Bind(":document", document).Run();
  if (text.empty()) return;
  Statement insert(database, R"sql(
      INSERT INTO document_pieces (job_id, document, piece, encoding, text_bytes, bytes)
      VALUES (:job_id, :document, :piece, :encoding, :text_bytes, :bytes))sql");
  insert.Bind(":job_id", job_id).Bind(":document", document);
  PieceCodec codec;
  std::string bytes;
  for (std::int64_t piece = 0; !text.empty(); ++piece) {
    const std::string_view piece_text = text.substr(0, kStoredPieceBytes);
    text.remove_prefix(piece_text.size());
    const PieceEncoding encoding = codec.Encode(piece_text, bytes);
    insert.Reset();
    insert.Bind(":piece", piece)
        .Bind(":encoding", static_cast<int>(encoding))
        .Bind(":text_bytes", static_cast<std::int64_t>(piece_text.size()))
        .BindBlob(":bytes", bytes)
        .Run();
  }
}

std::string ReadDocument(SqliteDatabase& database, std::string_view job_id, int document) {
  std::string text;
  text.reserve(static_cast<std::size_t>(DocumentBytes(database, job_id, document)));
  Statement select(database, R"sql(
      SELECT encoding, text_bytes, bytes FROM document_pieces
      WHERE job_id = :job_id AND document = :document ORDER BY piece)sql");
  select.Bind(":job_id", job_id).Bind(":document", document);
  AppendPieces(select, text);
  return text;
}

std::int64_t DocumentBytes(SqliteDatabase& database, std::string_view job_id, int document) {
  // text_bytes comes before bytes in the row: summing it reads no overflow page.
  Statement select(database, R"sql(
      SELECT coalesce(sum(text_bytes), 0) FROM document_pieces
      WHERE job_id = :job_id AND document = :document)sql");
  select.Bind(":job_id", job_id).Bind(":document", document);
  select.Step();
  return select.ColumnInt64(0);
}

std::string ReadDocumentRange(SqliteDatabase& database, std::string_view job_id, int document,
                              std::int64_t offset, std::size_t max_bytes) {
  if (offset < 0 || max_bytes == 0) return {};
  const auto piece_bytes = static_cast<std::int64_t>(kStoredPieceBytes);
  const std::int64_t first = offset / piece_bytes;
  const std::int64_t last = (offset + static_cast<std::int64_t>(max_bytes) - 1) / piece_bytes;
  Statement select(database, R"sql(
      SELECT encoding, text_bytes, bytes FROM document_pieces
      WHERE job_id = :job_id AND document = :document AND piece BETWEEN :first AND :last
      ORDER BY piece)sql");
  select.Bind(":job_id", job_id).Bind(":document", document).Bind(":first", first).Bind(":last", last);
  std::string text;
  AppendPieces(select, text);
  const auto skip = static_cast<std::size_t>(offset - first * piece_bytes);
  if (skip >= text.size()) return {};
  return text.substr(skip, std::min(max_bytes, text.size() - skip));
}

}  // namespace foid::store
