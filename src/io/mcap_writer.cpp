// McapWriter: messages buffered into chunks, each chunk written with its Message Index
// records when it reaches chunk_size; at close() the Data End, summary and footer.
#include "lion/io/mcap_writer.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <limits>
#include <utility>

#include "mcap_chunk.h"
#include "mcap_encode.h"
#include "mcap_output.h"
#include "mcap_records.h"

namespace lion {

using namespace detail;

namespace {

const char* compressionName(McapWriterOptions::Compression c) {
  switch (c) {
    case McapWriterOptions::Compression::kZstd: return "zstd";
    case McapWriterOptions::Compression::kLz4: return "lz4";
    case McapWriterOptions::Compression::kNone: break;
  }
  return "";
}

}  // namespace

struct McapWriter::Impl {
  Impl(const std::string& path, McapWriterOptions o) : options(std::move(o)), out(path) {}

  McapWriterOptions options;
  McapOutput out;
  bool closed = false;
  std::vector<McapSchema> schemas;    ///< id i + 1 at index i
  std::vector<McapChannel> channels;  ///< id i + 1 at index i
  std::vector<bool> schema_written, channel_written;  ///< into the data section
  McapStatistics stats;
  std::vector<McapBytes> chunk_indexes;  ///< Chunk Index contents, in file order

  // The open chunk: its uncompressed records, time range and message index entries.
  McapBytes chunk;
  std::uint64_t chunk_start = 0, chunk_end = 0;
  std::size_t chunk_messages = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index;

  [[noreturn]] void fail(const std::string& what) const { throw McapError("mcap '" + out.path() + "': " + what); }

  void writeRecord(std::uint8_t op, const McapBytes& content) {
    McapBytes b;
    b.reserve(kMcapRecordPrefix + content.size());
    putRecord(b, op, content);
    out.write(b.data(), b.size());
  }

  void start() {
    out.write(kMcapMagic, sizeof kMcapMagic);
    writeRecord(kOpHeader, encodeMcapHeader(options.profile, options.library));
  }

  /// The channel's Schema (once) and Channel (once) into the open chunk.
  void defineChannel(std::uint16_t channel_id) {
    const McapChannel& c = channels[channel_id - 1u];
    if (c.schema_id != 0 && !schema_written[c.schema_id - 1u]) {
      putRecord(chunk, kOpSchema, encodeMcapSchema(schemas[c.schema_id - 1u]));
      schema_written[c.schema_id - 1u] = true;
    }
    putRecord(chunk, kOpChannel, encodeMcapChannel(c));
    channel_written[channel_id - 1u] = true;
  }

  void addMessage(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                  std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
    if (!channel_written[channel_id - 1u]) defineChannel(channel_id);
    chunk_index[channel_id].emplace_back(log_time, chunk.size());
    putU8(chunk, kOpMessage);
    putU64(chunk, 2 + 4 + 8 + 8 + static_cast<std::uint64_t>(size));
    putU16(chunk, channel_id);
    putU32(chunk, sequence);
    putU64(chunk, log_time);
    putU64(chunk, publish_time);
    chunk.insert(chunk.end(), data, data + size);
    chunk_start = chunk_messages == 0 ? log_time : std::min(chunk_start, log_time);
    chunk_end = chunk_messages == 0 ? log_time : std::max(chunk_end, log_time);
    ++chunk_messages;
    stats.message_start_time = stats.message_count == 0 ? log_time : std::min(stats.message_start_time, log_time);
    stats.message_end_time = stats.message_count == 0 ? log_time : std::max(stats.message_end_time, log_time);
    ++stats.message_count;
    ++stats.channel_message_counts[channel_id];
    if (chunk.size() >= options.chunk_size) flushChunk();
  }

  /// The open chunk as a Chunk record, then one Message Index record per channel in it.
  void flushChunk() {
    if (chunk_messages == 0) return;
    McapChunkIndex ci;
    ci.compression = compressionName(options.compression);
    McapBytes records;
    try {
      records = compressMcapChunk(ci.compression, chunk.data(), chunk.size(), options.zstd_level);
    } catch (const McapFormatError& e) {
      fail(std::string("chunk at byte offset ") + std::to_string(out.offset()) + ": " + e.what());
    }
    McapBytes head;
    putU64(head, chunk_start);
    putU64(head, chunk_end);
    putU64(head, chunk.size());
    putU32(head, crc32Update(0, chunk.data(), chunk.size()));
    putStr(head, ci.compression);
    putU64(head, records.size());
    ci.chunk_start_offset = out.offset();
    McapBytes prefix;
    putU8(prefix, kOpChunk);
    putU64(prefix, head.size() + records.size());
    out.write(prefix.data(), prefix.size());
    out.write(head.data(), head.size());
    out.write(records.data(), records.size());
    ci.chunk_length = out.offset() - ci.chunk_start_offset;
    const std::uint64_t index_start = out.offset();
    for (const auto& [id, entries] : chunk_index) {
      ci.message_index_offsets[id] = out.offset();
      writeRecord(kOpMessageIndex, encodeMcapMessageIndex(id, entries));
    }
    ci.message_index_length = out.offset() - index_start;
    ci.message_start_time = chunk_start;
    ci.message_end_time = chunk_end;
    ci.compressed_size = records.size();
    ci.uncompressed_size = chunk.size();
    chunk_indexes.push_back(encodeMcapChunkIndex(ci));
    ++stats.chunk_count;
    chunk.clear();
    chunk_index.clear();
    chunk_messages = 0;
  }

  /// Writes the records of one summary group; returns its (start, length).
  template <class F>
  std::pair<std::uint64_t, std::uint64_t> group(F write) {
    const std::uint64_t at = out.offset();
    write();
    return {at, out.offset() - at};
  }

  void finish() {
    flushChunk();
    McapBytes data_end;
    putU32(data_end, out.crc());  // everything from the magic up to this record
    writeRecord(kOpDataEnd, data_end);
    const std::uint64_t summary_start = out.offset();
    out.restartCrc();
    stats.schema_count = static_cast<std::uint16_t>(schemas.size());
    stats.channel_count = static_cast<std::uint32_t>(channels.size());
    std::vector<std::pair<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>>> groups;
    groups.emplace_back(kOpSchema, group([&] {
      for (const McapSchema& s : schemas) writeRecord(kOpSchema, encodeMcapSchema(s));
    }));
    groups.emplace_back(kOpChannel, group([&] {
      for (const McapChannel& c : channels) writeRecord(kOpChannel, encodeMcapChannel(c));
    }));
    groups.emplace_back(kOpStatistics, group([&] { writeRecord(kOpStatistics, encodeMcapStatistics(stats)); }));
    groups.emplace_back(kOpChunkIndex, group([&] {
      for (const McapBytes& ci : chunk_indexes) writeRecord(kOpChunkIndex, ci);
    }));
    const std::uint64_t summary_offset_start = out.offset();
    for (const auto& [op, g] : groups) {
      if (g.second > 0) writeRecord(kOpSummaryOffset, encodeMcapSummaryOffset(op, g.first, g.second));
    }
    McapBytes footer;
    putU8(footer, kOpFooter);
    putU64(footer, kMcapFooterContent);
    putU64(footer, summary_start);
    putU64(footer, summary_offset_start);
    out.write(footer.data(), footer.size());
    McapBytes crc;
    putU32(crc, out.crc());  // the summary, the summary offsets and the footer up to this field
    out.write(crc.data(), crc.size());
    out.write(kMcapMagic, sizeof kMcapMagic);
    out.close();
  }
};

McapWriter::McapWriter(const std::string& path, McapWriterOptions options)
    : impl_(std::make_unique<Impl>(path, std::move(options))) {
  impl_->start();
}

McapWriter::~McapWriter() {
  if (!impl_ || impl_->closed) return;
  try {
    close();
  } catch (const std::exception& e) {
    spdlog::error("McapWriter: closing on destruction failed: {}", e.what());
  }
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding, const std::string& data) {
  Impl& m = *impl_;
  if (m.closed) m.fail("addSchema('" + name + "') after close()");
  if (m.schemas.size() >= std::numeric_limits<std::uint16_t>::max()) m.fail("more than 65535 schemas");
  McapSchema s;
  s.id = static_cast<std::uint16_t>(m.schemas.size() + 1);
  s.name = name;
  s.encoding = encoding;
  s.data.assign(data.begin(), data.end());
  m.schemas.push_back(std::move(s));
  m.schema_written.push_back(false);
  return m.schemas.back().id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  Impl& m = *impl_;
  if (m.closed) m.fail("addChannel('" + topic + "') after close()");
  if (schema_id > m.schemas.size()) {
    m.fail("channel '" + topic + "': schema id " + std::to_string(schema_id) + " was not returned by addSchema()");
  }
  if (m.channels.size() >= std::numeric_limits<std::uint16_t>::max()) m.fail("more than 65535 channels");
  McapChannel c;
  c.id = static_cast<std::uint16_t>(m.channels.size() + 1);
  c.schema_id = schema_id;
  c.topic = topic;
  c.message_encoding = message_encoding;
  c.metadata = metadata;
  m.channels.push_back(std::move(c));
  m.channel_written.push_back(false);
  return m.channels.back().id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  Impl& m = *impl_;
  if (m.closed) m.fail("write() after close()");
  if (channel_id == 0 || channel_id > m.channels.size()) {
    m.fail("write(): channel id " + std::to_string(channel_id) + " was not returned by addChannel()");
  }
  if (size > kMaxMcapChunkBytes) {
    m.fail("write(): a message of " + std::to_string(size) + " bytes is larger than a chunk may be");
  }
  m.addMessage(channel_id, sequence, log_time_ns, publish_time_ns, data, size);
}

void McapWriter::close() {
  Impl& m = *impl_;
  if (m.closed) return;
  m.closed = true;  // a failed close leaves an incomplete file; it is not written again
  m.finish();
}

}  // namespace lion
