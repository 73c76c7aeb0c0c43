#include "server/store/document_pieces.h"

#include <algorithm>

#include "server/store/sqlite_statement.h"

namespace foid::store {

void WriteDocument(SqliteDatabase& database, std::string_view job_id, int document,
                   std::string_view text) {
  Statement remove(database,
                   "DELETE FROM document_pieces WHERE job_id = :job_id AND document = :document");
  remove.Bind(":job_id", job_id).Bind(":document", document).Run();
  Statement insert(database, R"sql(
      INSERT INTO document_pieces (job_id, document, piece, bytes)
      VALUES (:job_id, :document, :piece, :bytes))sql");
  insert.Bind(":job_id", job_id).Bind(":document", document);
  for (std::int64_t piece = 0; !text.empty(); ++piece) {
    const std::string_view bytes = text.substr(0, kStoredPieceBytes);
    text.remove_prefix(bytes.size());
    insert.Reset();
    insert.Bind(":piece", piece).BindBlob(":bytes", bytes).Run();
  }
}

std::string ReadDocument(SqliteDatabase& database, std::string_view job_id, int document) {
  std::string text;
  text.reserve(static_cast<std::size_t>(DocumentBytes(database, job_id, document)));
  Statement select(database, R"sql(
      SELECT bytes FROM document_pieces WHERE job_id = :job_id AND document = :document
      ORDER BY piece)sql");
  select.Bind(":job_id", job_id).Bind(":document", document);
  while (select.Step()) select.AppendColumnBytes(0, text);
  return text;
}

std::int64_t DocumentBytes(SqliteDatabase& database, std::string_view job_id, int document) {
  Statement select(database, R"sql(
      SELECT coalesce(sum(length(bytes)), 0) FROM document_pieces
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
      SELECT bytes FROM document_pieces
      WHERE job_id = :job_id AND document = :document AND piece BETWEEN :first AND :last
      ORDER BY piece)sql");
  select.Bind(":job_id", job_id).Bind(":document", document).Bind(":first", first).Bind(":last", last);
  std::string bytes;
  while (select.Step()) select.AppendColumnBytes(0, bytes);
  const auto skip = static_cast<std::size_t>(offset - first * piece_bytes);
  if (skip >= bytes.size()) return {};
  return bytes.substr(skip, std::min(max_bytes, bytes.size() - skip));
}

}  // namespace foid::store
