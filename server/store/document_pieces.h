#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "server/store/sqlite_database.h"

namespace foid::store {

// The store's big documents (a job's result, a unit's output) live in the table
// document_pieces (schema v2) as BLOB pieces of at most kStoredPieceBytes, never as one row
// value: a 10^7-sample simulation is ~700 MB of JSON, near SQLite's 1e9-byte value limit and
// far beyond what one row should hold. The concatenation of a document's pieces, in piece
// order, is its text. Since schema v6 each piece is stored compressed (document_codec.h,
// PieceEncoding) with its text's length beside it; pieces are cut from the text, not from the
// compressed bytes, so byte offset B of the text is still in piece B / kStoredPieceBytes and a
// range is read by decompressing only the pieces it covers.

/// The largest piece of a stored document's text (1 MiB). Every piece but the last has this size,
/// so byte offset B is in piece B / kStoredPieceBytes.
inline constexpr std::size_t kStoredPieceBytes = std::size_t{1} << 20;

/// document_pieces.document of a job's result document; units use their index (≥ 0).
inline constexpr int kJobResultDocument = -1;

/// Replaces the document (deleting its old pieces; an empty text stores none). Call inside
/// the caller's transaction.
void WriteDocument(SqliteDatabase& database, std::string_view job_id, int document,
                   std::string_view text);

/// The whole document; "" if it has no pieces.
std::string ReadDocument(SqliteDatabase& database, std::string_view job_id, int document);

/// The length in bytes of the document's text (0 if it has none); reads no piece.
std::int64_t DocumentBytes(SqliteDatabase& database, std::string_view job_id, int document);

/// Bytes [offset, offset + max_bytes) of the document, shorter at its end; "" past it.
std::string ReadDocumentRange(SqliteDatabase& database, std::string_view job_id, int document,
                              std::int64_t offset, std::size_t max_bytes);

}  // namespace foid::store
