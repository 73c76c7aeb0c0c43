#include "server/store/stored_documents.h"

#include "server/store/document_pieces.h"

namespace foid::store {

std::int64_t StoredDocuments::ResultBytes(const std::string& job_id) {
  return DocumentBytes(*database_, job_id, kJobResultDocument);
}

std::string StoredDocuments::ReadResultRange(const std::string& job_id, std::int64_t offset,
                                             std::size_t max_bytes) {
  return ReadDocumentRange(*database_, job_id, kJobResultDocument, offset, max_bytes);
}

}  // namespace foid::store
