// McapChunkDecoder: MCAP chunk records through libzstd's and liblz4's streaming decoders,
// into a reused buffer bounded by the chunk's uncompressed_size field.
#include "mcap_chunk.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>

#include "mcap_records.h"

namespace lion::detail {
namespace {

/// The output window over the reused buffer: bounded by the size field plus one byte (to
/// see "more than it says"). The buffer starts at 1 MiB (or what it already holds) and
/// doubles up to the bound, so a size field that lies costs no allocation beyond the data.
struct Output {
  Output(std::vector<std::uint8_t>& b, std::uint64_t size) : buf(b), cap(static_cast<std::size_t>(size) + 1) {
    if (buf.size() < std::min<std::size_t>(cap, 1 << 20)) buf.resize(std::min<std::size_t>(cap, 1 << 20));
  }
  /// Bytes the decoder may write to, from the buffer's start.
  std::size_t limit() const { return std::min(cap, buf.size()); }
  /// Room for more; false at the cap.
  bool grow() {
    if (buf.size() >= cap) return false;
    buf.resize(std::min(cap, 2 * buf.size()));
    return true;
  }
  std::vector<std::uint8_t>& buf;
  std::size_t cap;
  std::size_t produced = 0;
};

std::size_t inflateZstd(ZSTD_DCtx* ctx, const std::uint8_t* data, std::size_t n, Output& out, bool cut) {
  ZSTD_DCtx_reset(ctx, ZSTD_reset_session_only);
  ZSTD_inBuffer in{data, n, 0};
  while (true) {
    if (out.produced == out.limit() && !out.grow()) {
      throw McapFormatError("zstd data decompresses to more than its uncompressed_size field");
    }
    ZSTD_outBuffer o{out.buf.data(), out.limit(), out.produced};
    const std::size_t ret = ZSTD_decompressStream(ctx, &o, &in);
    out.produced = o.pos;
    if (ZSTD_isError(ret)) {
      if (cut) return out.produced;
      throw McapFormatError(std::string("zstd data corrupted (") + ZSTD_getErrorName(ret) + ")");
    }
    if (ret == 0) {  // a frame ended; a chunk holds one, more frames would follow at once
      if (in.pos == in.size) return out.produced;
      continue;
    }
    if (in.pos == in.size && o.pos < o.size) {  // all input used, room left: the stream is cut
      if (cut) return out.produced;
      throw McapFormatError("zstd stream cut short (the chunk ends before the frame does)");
    }
  }
}

std::size_t inflateLz4(LZ4F_dctx* ctx, const std::uint8_t* data, std::size_t n, Output& out, bool cut) {
  LZ4F_resetDecompressionContext(ctx);
  std::size_t in_pos = 0;
  while (true) {
    if (out.produced == out.limit() && !out.grow()) {
      throw McapFormatError("lz4 data decompresses to more than its uncompressed_size field");
    }
    std::size_t dst = out.limit() - out.produced;
    std::size_t src = n - in_pos;
    const std::size_t ret = LZ4F_decompress(ctx, out.buf.data() + out.produced, &dst, data + in_pos, &src, nullptr);
    out.produced += dst;
    in_pos += src;
    if (LZ4F_isError(ret)) {
      if (cut) return out.produced;
      throw McapFormatError(std::string("lz4 data corrupted (") + LZ4F_getErrorName(ret) + ")");
    }
    if (ret == 0) {  // the frame ended
      if (in_pos == n) return out.produced;
      continue;  // another frame
    }
    if (in_pos == n && out.produced < out.limit()) {  // all input used, room left: cut
      if (cut) return out.produced;
      throw McapFormatError("lz4 frame cut short (the chunk ends before the frame does)");
    }
  }
}

}  // namespace

struct McapChunkDecoder::Impl {
  std::vector<std::uint8_t> buf;
  ZSTD_DCtx* zstd = nullptr;
  LZ4F_dctx* lz4 = nullptr;
  ~Impl() {
    if (zstd != nullptr) ZSTD_freeDCtx(zstd);
    if (lz4 != nullptr) LZ4F_freeDecompressionContext(lz4);
  }
  ZSTD_DCtx* zstdContext() {
    if (zstd == nullptr) zstd = ZSTD_createDCtx();
    if (zstd == nullptr) throw McapFormatError("zstd decompressor cannot start");
    return zstd;
  }
  LZ4F_dctx* lz4Context() {
    if (lz4 == nullptr && LZ4F_isError(LZ4F_createDecompressionContext(&lz4, LZ4F_VERSION))) lz4 = nullptr;
    if (lz4 == nullptr) throw McapFormatError("lz4 decompressor cannot start");
    return lz4;
  }
};

McapChunkDecoder::McapChunkDecoder() : impl_(std::make_unique<Impl>()) {}
McapChunkDecoder::~McapChunkDecoder() = default;

McapChunkBytes McapChunkDecoder::decompress(const std::string& compression, const std::uint8_t* data, std::size_t n,
                                            std::uint64_t uncompressed_size, bool cut) {
  if (compression != "" && compression != "zstd" && compression != "lz4") {
    throw McapFormatError("unknown compression '" + compression + "' (this reader knows \"\", \"zstd\" and \"lz4\")");
  }
  if (uncompressed_size > kMaxMcapChunkBytes) {
    throw McapFormatError("uncompressed_size field " + std::to_string(uncompressed_size) + " bytes exceeds the " +
                          std::to_string(kMaxMcapChunkBytes >> 20) + " MiB a chunk may hold");
  }
  if (compression.empty()) {
    if (!cut && n != uncompressed_size) {
      throw McapFormatError("uncompressed chunk holds " + std::to_string(n) + " bytes of records, its uncompressed_size says " +
                            std::to_string(uncompressed_size));
    }
    return {data, static_cast<std::size_t>(std::min<std::uint64_t>(n, uncompressed_size))};
  }
  Output out(impl_->buf, uncompressed_size);
  const std::size_t produced = compression == "zstd" ? inflateZstd(impl_->zstdContext(), data, n, out, cut)
                                                     : inflateLz4(impl_->lz4Context(), data, n, out, cut);
  if (produced > uncompressed_size || (!cut && produced != uncompressed_size)) {
    throw McapFormatError(compression + " data decompresses to " + std::to_string(produced) +
                          " bytes, its uncompressed_size field says " + std::to_string(uncompressed_size));
  }
  return {impl_->buf.data(), produced};
}

std::vector<std::uint8_t> decompressMcapChunk(const std::string& compression, const std::uint8_t* data, std::size_t n,
                                              std::uint64_t uncompressed_size, bool cut) {
  McapChunkDecoder decoder;
  const McapChunkBytes b = decoder.decompress(compression, data, n, uncompressed_size, cut);
  return std::vector<std::uint8_t>(b.data, b.data + b.size);
}

}  // namespace lion::detail
