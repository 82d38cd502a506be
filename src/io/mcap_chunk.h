#pragma once
// Internal to lion_io: the records of an MCAP chunk, decompressed ("" / "zstd" / "lz4" as
// an LZ4 frame) and sized as its header says.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lion::detail {

/// A chunk claiming more than this uncompressed is refused (no allocation beyond it).
constexpr std::uint64_t kMaxMcapChunkBytes = 2ull << 30;

/// Bytes of decompressed records, owned by whoever made them.
struct McapChunkBytes {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// Decompresses chunk after chunk into one output buffer and keeps its zstd / lz4 contexts,
/// so a file's chunks cost no allocation after the first (and zstd decodes a chunk in one
/// pass, straight into the buffer, once the buffer holds a whole chunk).
class McapChunkDecoder {
 public:
  McapChunkDecoder();
  ~McapChunkDecoder();
  McapChunkDecoder(const McapChunkDecoder&) = delete;
  McapChunkDecoder& operator=(const McapChunkDecoder&) = delete;

  /// Decompresses a chunk's records. Whole chunk (`cut` false): the stream must end and
  /// yield exactly `uncompressed_size` bytes. A chunk cut by the end of the file (`cut`
  /// true): the bytes that decompress from what is there (at most `uncompressed_size`), no
  /// error for the missing end. Throws McapFormatError: unknown compression (naming it), a
  /// size above kMaxMcapChunkBytes, a corrupted stream, a size mismatch. The bytes returned
  /// are valid until the next call (for an uncompressed chunk they are `data` itself).
  McapChunkBytes decompress(const std::string& compression, const std::uint8_t* data, std::size_t n,
                            std::uint64_t uncompressed_size, bool cut);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// McapChunkDecoder::decompress into a vector of its own (one chunk, no state kept).
std::vector<std::uint8_t> decompressMcapChunk(const std::string& compression, const std::uint8_t* data, std::size_t n,
                                              std::uint64_t uncompressed_size, bool cut);

}  // namespace lion::detail
