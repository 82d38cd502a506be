#pragma once
// Internal to lion_io: MCAP record layouts (https://mcap.dev/spec), a bounds-checked
// little-endian cursor over a record's bytes, and CRC32 (IEEE, as zlib computes it).
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "lion/io/mcap_reader.h"

namespace lion::detail {

/// The 8 bytes that open and close an MCAP file: 0x89 "MCAP" '0' "\r\n".
constexpr std::uint8_t kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::size_t kMcapRecordPrefix = 9;  ///< opcode (1) + content length (8)
constexpr std::size_t kMcapFooterContent = 20;  ///< summary_start, summary_offset_start, summary_crc

enum McapOp : std::uint8_t {
  kOpHeader = 0x01,
  kOpFooter = 0x02,
  kOpSchema = 0x03,
  kOpChannel = 0x04,
  kOpMessage = 0x05,
  kOpChunk = 0x06,
  kOpMessageIndex = 0x07,
  kOpChunkIndex = 0x08,
  kOpAttachment = 0x09,
  kOpAttachmentIndex = 0x0A,
  kOpStatistics = 0x0B,
  kOpMetadata = 0x0C,
  kOpMetadataIndex = 0x0D,
  kOpSummaryOffset = 0x0E,
  kOpDataEnd = 0x0F,
};

/// "Schema", "Chunk", ... or "unknown opcode 0x42".
std::string mcapOpName(std::uint8_t op);

/// A record's fields do not fit its length (the caller adds file and offset).
class McapFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// CRC32 (IEEE 802.3 polynomial, reflected, as zlib's crc32()); `crc` is the running value
/// (0 to start).
std::uint32_t crc32Update(std::uint32_t crc, const std::uint8_t* data, std::size_t n);

/// Reads a record's fields in order; every read is checked against the record's end.
class McapCursor {
 public:
  McapCursor(const std::uint8_t* data, std::size_t n) : p_(data), n_(n) {}
  std::uint8_t u8(const char* field);
  std::uint16_t u16(const char* field);
  std::uint32_t u32(const char* field);
  std::uint64_t u64(const char* field);
  std::string str(const char* field);  ///< uint32 length + bytes
  std::vector<std::uint8_t> bytes32(const char* field);  ///< uint32 length + bytes
  std::map<std::string, std::string> strMap(const char* field);  ///< uint32 byte length + pairs
  /// n bytes in place (pointer into the record); advances.
  const std::uint8_t* take(std::uint64_t n, const char* field);
  std::size_t left() const { return n_ - pos_; }
  std::size_t pos() const { return pos_; }

 private:
  void need(std::uint64_t n, const char* field) const;
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
};

struct McapChunkHeader {
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  const std::uint8_t* records = nullptr;  ///< into the record's bytes
  std::uint64_t records_size = 0;         ///< as stored (compressed)
  std::size_t records_pos = 0;            ///< offset of the records in the record's content
};

/// What a Chunk Index record (summary section) says of one chunk.
struct McapChunkIndexInfo {
  std::uint64_t chunk_start_offset = 0;
  std::set<std::uint16_t> channels;  ///< the channels with a Message Index: those the chunk holds
};

struct McapFooter {
  std::uint64_t summary_start = 0, summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

// Parsers of one record's content (the bytes after opcode and length). Extra bytes after
// the known fields are ignored (padding, fields of a later spec version).
void parseMcapHeader(const std::uint8_t* p, std::size_t n, std::string& profile, std::string& library);
McapSchema parseMcapSchema(const std::uint8_t* p, std::size_t n);
McapChannel parseMcapChannel(const std::uint8_t* p, std::size_t n);
/// Everything after the fixed fields is the message's data.
McapMessage parseMcapMessage(const std::uint8_t* p, std::size_t n);
/// Reads the fields before the records; `records_size` is what the chunk claims, which the
/// caller checks against the bytes it has (a file cut inside the chunk has fewer).
McapChunkHeader parseMcapChunkHeader(const std::uint8_t* p, std::size_t n);
McapStatistics parseMcapStatistics(const std::uint8_t* p, std::size_t n);
McapChunkIndexInfo parseMcapChunkIndex(const std::uint8_t* p, std::size_t n);
McapMetadata parseMcapMetadata(const std::uint8_t* p, std::size_t n);
/// Checks the attachment's CRC (when not 0); throws McapFormatError on a mismatch.
McapAttachmentInfo parseMcapAttachment(const std::uint8_t* p, std::size_t n);
McapFooter parseMcapFooter(const std::uint8_t* p, std::size_t n);
std::uint32_t parseMcapDataEnd(const std::uint8_t* p, std::size_t n);

/// "0x1234abcd"
std::string hex32(std::uint32_t v);

}  // namespace lion::detail
