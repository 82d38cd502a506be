// MCAP record parsing and CRC32 (see mcap_records.h).
#include "mcap_records.h"

#include <cstdio>
#include <cstring>

#include <zlib.h>

namespace lion::detail {
namespace {

template <class T>
T readLe(const std::uint8_t* p) {
  T v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) v = static_cast<T>(v | (static_cast<T>(p[i]) << (8 * i)));
  return v;
}

}  // namespace

std::string mcapOpName(std::uint8_t op) {
  switch (op) {
    case kOpHeader: return "Header";
    case kOpFooter: return "Footer";
    case kOpSchema: return "Schema";
    case kOpChannel: return "Channel";
    case kOpMessage: return "Message";
    case kOpChunk: return "Chunk";
    case kOpMessageIndex: return "Message Index";
    case kOpChunkIndex: return "Chunk Index";
    case kOpAttachment: return "Attachment";
    case kOpAttachmentIndex: return "Attachment Index";
    case kOpStatistics: return "Statistics";
    case kOpMetadata: return "Metadata";
    case kOpMetadataIndex: return "Metadata Index";
    case kOpSummaryOffset: return "Summary Offset";
    case kOpDataEnd: return "Data End";
    default: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "unknown opcode 0x%02x", op);
      return buf;
    }
  }
}

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

std::uint32_t crc32Update(std::uint32_t crc, const std::uint8_t* data, std::size_t n) {
  if (n == 0) return crc;  // zlib answers 0 (its initial value) for a null buffer
  return static_cast<std::uint32_t>(crc32_z(crc, data, n));
}

void McapCursor::need(std::uint64_t n, const char* field) const {
  if (n > left()) {
    throw McapFormatError(std::string("field '") + field + "' needs " + std::to_string(n) + " bytes, the record has " +
                          std::to_string(left()) + " left");
  }
}
std::uint8_t McapCursor::u8(const char* field) { return *take(1, field); }
std::uint16_t McapCursor::u16(const char* field) { return readLe<std::uint16_t>(take(2, field)); }
std::uint32_t McapCursor::u32(const char* field) { return readLe<std::uint32_t>(take(4, field)); }
std::uint64_t McapCursor::u64(const char* field) { return readLe<std::uint64_t>(take(8, field)); }
const std::uint8_t* McapCursor::take(std::uint64_t n, const char* field) {
  need(n, field);
  const std::uint8_t* at = p_ + pos_;
  pos_ += static_cast<std::size_t>(n);
  return at;
}
std::string McapCursor::str(const char* field) {
  const std::uint32_t n = u32(field);
  const std::uint8_t* at = take(n, field);
  return std::string(reinterpret_cast<const char*>(at), n);
}
std::vector<std::uint8_t> McapCursor::bytes32(const char* field) {
  const std::uint32_t n = u32(field);
  const std::uint8_t* at = take(n, field);
  return std::vector<std::uint8_t>(at, at + n);
}
std::map<std::string, std::string> McapCursor::strMap(const char* field) {
  const std::uint32_t n = u32(field);
  McapCursor inner(take(n, field), n);
  std::map<std::string, std::string> m;
  while (inner.left() > 0) {
    std::string key = inner.str(field);
    m[std::move(key)] = inner.str(field);
  }
  return m;
}

void parseMcapHeader(const std::uint8_t* p, std::size_t n, std::string& profile, std::string& library) {
  McapCursor c(p, n);
  profile = c.str("profile");
  library = c.str("library");
}

McapSchema parseMcapSchema(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapSchema s;
  s.id = c.u16("id");
  s.name = c.str("name");
  s.encoding = c.str("encoding");
  s.data = c.bytes32("data");
  return s;
}

McapChannel parseMcapChannel(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapChannel ch;
  ch.id = c.u16("id");
  ch.schema_id = c.u16("schema_id");
  ch.topic = c.str("topic");
  ch.message_encoding = c.str("message_encoding");
  ch.metadata = c.strMap("metadata");
  return ch;
}

McapMessage parseMcapMessage(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapMessage m;
  m.channel_id = c.u16("channel_id");
  m.sequence = c.u32("sequence");
  m.log_time = c.u64("log_time");
  m.publish_time = c.u64("publish_time");
  const std::size_t rest = c.left();
  const std::uint8_t* data = c.take(rest, "data");
  m.data.assign(data, data + rest);
  return m;
}

McapChunkHeader parseMcapChunkHeader(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapChunkHeader h;
  h.message_start_time = c.u64("message_start_time");
  h.message_end_time = c.u64("message_end_time");
  h.uncompressed_size = c.u64("uncompressed_size");
  h.uncompressed_crc = c.u32("uncompressed_crc");
  h.compression = c.str("compression");
  h.records_size = c.u64("records");
  h.records_pos = c.pos();
  h.records = p + c.pos();
  return h;
}

McapStatistics parseMcapStatistics(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapStatistics s;
  s.message_count = c.u64("message_count");
  s.schema_count = c.u16("schema_count");
  s.channel_count = c.u32("channel_count");
  s.attachment_count = c.u32("attachment_count");
  s.metadata_count = c.u32("metadata_count");
  s.chunk_count = c.u32("chunk_count");
  s.message_start_time = c.u64("message_start_time");
  s.message_end_time = c.u64("message_end_time");
  const std::uint32_t len = c.u32("channel_message_counts");
  McapCursor inner(c.take(len, "channel_message_counts"), len);
  while (inner.left() > 0) {
    const std::uint16_t id = inner.u16("channel_message_counts");
    s.channel_message_counts[id] = inner.u64("channel_message_counts");
  }
  return s;
}

McapChunkIndexInfo parseMcapChunkIndex(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapChunkIndexInfo ci;
  c.u64("message_start_time");
  c.u64("message_end_time");
  ci.chunk_start_offset = c.u64("chunk_start_offset");
  c.u64("chunk_length");
  const std::uint32_t len = c.u32("message_index_offsets");
  McapCursor inner(c.take(len, "message_index_offsets"), len);
  while (inner.left() > 0) {
    ci.channels.insert(inner.u16("message_index_offsets"));
    inner.u64("message_index_offsets");
  }
  return ci;
}

McapMetadata parseMcapMetadata(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapMetadata m;
  m.name = c.str("name");
  m.values = c.strMap("metadata");
  return m;
}

McapAttachmentInfo parseMcapAttachment(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapAttachmentInfo a;
  a.log_time = c.u64("log_time");
  a.create_time = c.u64("create_time");
  a.name = c.str("name");
  a.media_type = c.str("media_type");
  a.data_size = c.u64("data");
  c.take(a.data_size, "data");
  const std::size_t crc_covers = c.pos();
  const std::uint32_t stored = c.u32("crc");
  if (stored != 0) {
    const std::uint32_t computed = crc32Update(0, p, crc_covers);
    if (computed != stored) {
      throw McapFormatError("attachment '" + a.name + "': CRC mismatch (stored " + hex32(stored) + ", computed " +
                            hex32(computed) + ")");
    }
  }
  return a;
}

McapFooter parseMcapFooter(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  McapFooter f;
  f.summary_start = c.u64("summary_start");
  f.summary_offset_start = c.u64("summary_offset_start");
  f.summary_crc = c.u32("summary_crc");
  return f;
}

std::uint32_t parseMcapDataEnd(const std::uint8_t* p, std::size_t n) {
  McapCursor c(p, n);
  return c.u32("data_section_crc");
}

}  // namespace lion::detail
