#include "server/store/document_codec.h"

#include <zstd.h>

#include <new>

#include "server/store/store_error.h"

namespace foid::store {
namespace {

// Level 1: zstd's fastest regular level is also the smallest here on number-heavy JSON (a
// 10^5-sample simulation's 10.4 MB: 2.84 MB at level 1, 3.26 MB at level 3, 2.55 MB at 19 at
// twenty times the time), and a 10^7-sample result is ~690 MB to compress inside its commit.
constexpr int kCompressionLevel = 1;

template <typename Pointer>
Pointer RequireCreated(Pointer created) {
  if (created == nullptr) throw std::bad_alloc();
  return created;
}

}  // namespace

void PieceCodec::Free::operator()(ZSTD_CCtx_s* context) const { ZSTD_freeCCtx(context); }
void PieceCodec::Free::operator()(ZSTD_DCtx_s* context) const { ZSTD_freeDCtx(context); }
void PieceCodec::Free::operator()(ZSTD_CDict_s* dictionary) const { ZSTD_freeCDict(dictionary); }
void PieceCodec::Free::operator()(ZSTD_DDict_s* dictionary) const { ZSTD_freeDDict(dictionary); }

PieceCodec::PieceCodec() = default;

PieceCodec::~PieceCodec() = default;

const ZSTD_CDict_s* PieceCodec::CompressionDictionary() {
  // A throw leaves the static unmade, and the next call tries again.
  static const std::unique_ptr<ZSTD_CDict_s, Free> dictionary(RequireCreated(ZSTD_createCDict(
      kDocumentDictionary.data(), kDocumentDictionary.size(), kCompressionLevel)));
  return dictionary.get();
}

const ZSTD_DDict_s* PieceCodec::DecompressionDictionary() {
  static const std::unique_ptr<ZSTD_DDict_s, Free> dictionary(
      RequireCreated(ZSTD_createDDict(kDocumentDictionary.data(), kDocumentDictionary.size())));
  return dictionary.get();
}

PieceEncoding PieceCodec::Encode(std::string_view text, std::string& bytes) {
  if (!compressor_) compressor_.reset(RequireCreated(ZSTD_createCCtx()));
  bytes.resize(ZSTD_compressBound(text.size()));
  const std::size_t size =
      ZSTD_compress_usingCDict(compressor_.get(), bytes.data(), bytes.size(), text.data(),
                               text.size(), CompressionDictionary());
  if (ZSTD_isError(size) || size >= text.size()) {
    bytes.assign(text);
    return PieceEncoding::kText;
  }
  bytes.resize(size);
  return PieceEncoding::kZstd;
}

void PieceCodec::RequireDecompressor() {
  if (!decompressor_) decompressor_.reset(RequireCreated(ZSTD_createDCtx()));
}

std::string PieceCodec::DecodeFrame(std::string_view bytes, std::size_t max_bytes) {
  const unsigned long long size = ZSTD_getFrameContentSize(bytes.data(), bytes.size());
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN || size > max_bytes) {
    throw StoreError("stored frame of " + std::to_string(bytes.size()) +
                     " bytes does not record a text length of at most " +
                     std::to_string(max_bytes));
  }
  std::string text;
  AppendDecoded(PieceEncoding::kZstd, bytes, static_cast<std::size_t>(size), text);
  return text;
}

void PieceCodec::AppendDecoded(PieceEncoding encoding, std::string_view bytes,
                               std::size_t text_bytes, std::string& text) {
  if (encoding == PieceEncoding::kText) {
    if (bytes.size() != text_bytes) {
      throw StoreError("stored piece holds " + std::to_string(bytes.size()) +
                       " bytes of text, its row says " + std::to_string(text_bytes));
    }
    text.append(bytes);
    return;
  }
  RequireDecompressor();
  const std::size_t start = text.size();
  text.resize(start + text_bytes);
  const std::size_t size =
      ZSTD_decompress_usingDDict(decompressor_.get(), text.data() + start, text_bytes,
                                 bytes.data(), bytes.size(), DecompressionDictionary());
  if (ZSTD_isError(size) || size != text_bytes) {
    text.resize(start);
    throw StoreError(std::string("stored piece does not decompress to its ") +
                     std::to_string(text_bytes) + " bytes" +
                     (ZSTD_isError(size) ? std::string(": ") + ZSTD_getErrorName(size) : ""));
  }
}

}  // namespace foid::store
