#pragma once
// Internal to lion_io: MCAP record contents as bytes (https://mcap.dev/spec; little-endian
// integers, strings and byte arrays with a uint32 length, maps with a uint32 byte length),
// and the compression of a chunk's records. The opcodes and CRC32 are in mcap_records.h.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lion/io/mcap_reader.h"

namespace lion::detail {

using McapBytes = std::vector<std::uint8_t>;

void putU8(McapBytes& b, std::uint8_t v);
void putU16(McapBytes& b, std::uint16_t v);
void putU32(McapBytes& b, std::uint32_t v);
void putU64(McapBytes& b, std::uint64_t v);
void putStr(McapBytes& b, const std::string& s);  ///< uint32 length + bytes
void putBytes32(McapBytes& b, const std::uint8_t* data, std::size_t n);  ///< uint32 length + bytes
void putStrMap(McapBytes& b, const std::map<std::string, std::string>& m);  ///< uint32 byte length + pairs (key order)

/// Opcode, uint64 content length and the content.
void putRecord(McapBytes& out, std::uint8_t op, const McapBytes& content);

McapBytes encodeMcapHeader(const std::string& profile, const std::string& library);
McapBytes encodeMcapSchema(const McapSchema& s);
McapBytes encodeMcapChannel(const McapChannel& c);
/// channel_message_counts in channel id order.
McapBytes encodeMcapStatistics(const McapStatistics& s);
/// (log_time, offset of the Message record in the chunk's uncompressed records), in write order.
McapBytes encodeMcapMessageIndex(std::uint16_t channel_id,
                                 const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries);

/// The fields of a Chunk Index record.
struct McapChunkIndex {
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::uint64_t chunk_start_offset = 0, chunk_length = 0;  ///< of the whole Chunk record
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel id -> file offset of its Message Index
  std::uint64_t message_index_length = 0;  ///< bytes of the Message Index records after the chunk
  std::string compression;
  std::uint64_t compressed_size = 0, uncompressed_size = 0;
};
McapBytes encodeMcapChunkIndex(const McapChunkIndex& c);
McapBytes encodeMcapSummaryOffset(std::uint8_t group_opcode, std::uint64_t group_start, std::uint64_t group_length);

/// A chunk's records compressed as the Chunk record's `compression` names them: "" (a copy),
/// "zstd" (one zstd frame, `zstd_level`) or "lz4" (one LZ4 frame). Throws McapFormatError
/// (mcap_records.h) on an unknown name or a compressor error.
McapBytes compressMcapChunk(const std::string& compression, const std::uint8_t* data, std::size_t n, int zstd_level);

}  // namespace lion::detail
