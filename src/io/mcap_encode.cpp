// MCAP record contents as bytes and chunk compression (see mcap_encode.h).
#include "mcap_encode.h"

#include <lz4frame.h>
#include <zstd.h>

#include "mcap_records.h"

namespace lion::detail {
namespace {

void putLe(McapBytes& b, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint32_t len32(std::size_t n, const char* what) {
  if (n > 0xFFFFFFFFull) throw McapFormatError(std::string(what) + " is longer than 4 GiB, more than MCAP can hold");
  return static_cast<std::uint32_t>(n);
}

}  // namespace

void putU8(McapBytes& b, std::uint8_t v) { b.push_back(v); }
void putU16(McapBytes& b, std::uint16_t v) { putLe(b, v, 2); }
void putU32(McapBytes& b, std::uint32_t v) { putLe(b, v, 4); }
void putU64(McapBytes& b, std::uint64_t v) { putLe(b, v, 8); }
void putStr(McapBytes& b, const std::string& s) {
  putU32(b, len32(s.size(), "a string"));
  b.insert(b.end(), s.begin(), s.end());
}
void putBytes32(McapBytes& b, const std::uint8_t* data, std::size_t n) {
  putU32(b, len32(n, "a byte array"));
  b.insert(b.end(), data, data + n);
}
void putStrMap(McapBytes& b, const std::map<std::string, std::string>& m) {
  McapBytes inner;
  for (const auto& [k, v] : m) {
    putStr(inner, k);
    putStr(inner, v);
  }
  putBytes32(b, inner.data(), inner.size());
}

void putRecord(McapBytes& out, std::uint8_t op, const McapBytes& content) {
  putU8(out, op);
  putU64(out, content.size());
  out.insert(out.end(), content.begin(), content.end());
}

McapBytes encodeMcapHeader(const std::string& profile, const std::string& library) {
  McapBytes b;
  putStr(b, profile);
  putStr(b, library);
  return b;
}

McapBytes encodeMcapSchema(const McapSchema& s) {
  McapBytes b;
  putU16(b, s.id);
  putStr(b, s.name);
  putStr(b, s.encoding);
  putBytes32(b, s.data.data(), s.data.size());
  return b;
}

McapBytes encodeMcapChannel(const McapChannel& c) {
  McapBytes b;
  putU16(b, c.id);
  putU16(b, c.schema_id);
  putStr(b, c.topic);
  putStr(b, c.message_encoding);
  putStrMap(b, c.metadata);
  return b;
}

McapBytes encodeMcapStatistics(const McapStatistics& s) {
  McapBytes b;
  putU64(b, s.message_count);
  putU16(b, s.schema_count);
  putU32(b, s.channel_count);
  putU32(b, s.attachment_count);
  putU32(b, s.metadata_count);
  putU32(b, s.chunk_count);
  putU64(b, s.message_start_time);
  putU64(b, s.message_end_time);
  putU32(b, len32(s.channel_message_counts.size() * 10, "channel_message_counts"));
  for (const auto& [id, n] : s.channel_message_counts) {
    putU16(b, id);
    putU64(b, n);
  }
  return b;
}

McapBytes encodeMcapMessageIndex(std::uint16_t channel_id,
                                 const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries) {
  McapBytes b;
  putU16(b, channel_id);
  putU32(b, len32(entries.size() * 16, "a Message Index"));
  for (const auto& [t, off] : entries) {
    putU64(b, t);
    putU64(b, off);
  }
  return b;
}

McapBytes encodeMcapChunkIndex(const McapChunkIndex& c) {
  McapBytes b;
  putU64(b, c.message_start_time);
  putU64(b, c.message_end_time);
  putU64(b, c.chunk_start_offset);
  putU64(b, c.chunk_length);
  putU32(b, len32(c.message_index_offsets.size() * 10, "message_index_offsets"));
  for (const auto& [id, off] : c.message_index_offsets) {
    putU16(b, id);
    putU64(b, off);
  }
  putU64(b, c.message_index_length);
  putStr(b, c.compression);
  putU64(b, c.compressed_size);
  putU64(b, c.uncompressed_size);
  return b;
}

McapBytes encodeMcapSummaryOffset(std::uint8_t group_opcode, std::uint64_t group_start, std::uint64_t group_length) {
  McapBytes b;
  putU8(b, group_opcode);
  putU64(b, group_start);
  putU64(b, group_length);
  return b;
}

McapBytes compressMcapChunk(const std::string& compression, const std::uint8_t* data, std::size_t n, int zstd_level) {
  if (compression.empty()) return McapBytes(data, data + n);
  if (compression == "zstd") {
    McapBytes out(ZSTD_compressBound(n));
    const std::size_t got = ZSTD_compress(out.data(), out.size(), data, n, zstd_level);
    if (ZSTD_isError(got)) throw McapFormatError(std::string("zstd compression failed: ") + ZSTD_getErrorName(got));
    out.resize(got);
    return out;
  }
  if (compression == "lz4") {
    LZ4F_preferences_t prefs{};
    prefs.frameInfo.contentSize = n;  // lets readers size their buffer from the frame header
    McapBytes out(LZ4F_compressFrameBound(n, &prefs));
    const std::size_t got = LZ4F_compressFrame(out.data(), out.size(), data, n, &prefs);
    if (LZ4F_isError(got)) throw McapFormatError(std::string("lz4 compression failed: ") + LZ4F_getErrorName(got));
    out.resize(got);
    return out;
  }
  throw McapFormatError("unknown chunk compression '" + compression + "' (known: \"\", \"zstd\", \"lz4\")");
}

}  // namespace lion::detail
