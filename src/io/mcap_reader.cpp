// McapReader: a linear scan of an MCAP file's data section (messages in file order),
// with the footer and summary read first when the file has them.
#include "lion/io/mcap_reader.h"

#include <algorithm>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>

#include "mcap_chunk.h"
#include "mcap_records.h"

namespace lion {

using namespace detail;

struct McapReader::Impl {
  std::string path;
  std::ifstream file;
  std::uint64_t size = 0;
  std::uint64_t pos = 0;          ///< offset of the next record
  std::uint64_t data_limit = 0;   ///< where the data section must end (summary or footer, or the file's end)
  std::uint32_t data_crc = 0;     ///< running CRC32 of the bytes before `pos`
  bool header_seen = false, done = false;
  McapReadReport report;
  std::map<std::uint16_t, McapSchema> schemas;
  std::map<std::uint16_t, McapChannel> channels;
  std::deque<McapMessage> pending;  ///< the messages of the last chunk not yet handed out
  std::vector<std::uint8_t> body;   ///< the current record's content
  McapChunkDecoder decoder;         ///< chunk decompression, its buffer reused chunk after chunk
  std::map<std::uint64_t, std::set<std::uint16_t>> chunk_channels;  ///< chunk offset -> channels (Chunk Index)
  std::set<std::uint16_t> wanted;   ///< skipChunksWithout's channels (empty: read every chunk)

  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const {
    throw McapError("mcap '" + path + "': " + what + " (at byte offset " + std::to_string(offset) + ")");
  }
  [[noreturn]] void failRecord(std::uint8_t op, std::uint64_t offset, const std::string& what) const {
    fail(offset, mcapOpName(op) + " record: " + what);
  }

  void readAt(std::uint64_t offset, std::uint8_t* dst, std::size_t n) {
    file.clear();
    file.seekg(static_cast<std::streamoff>(offset));
    file.read(reinterpret_cast<char*>(dst), static_cast<std::streamsize>(n));
    if (!file || static_cast<std::size_t>(file.gcount()) != n) {
      fail(offset, "read of " + std::to_string(n) + " bytes failed (the file changed while read?)");
    }
  }

  void open() {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw McapError("mcap '" + path + "': file not found");
    if (!std::filesystem::is_regular_file(path, ec)) throw McapError("mcap '" + path + "': not a regular file");
    size = std::filesystem::file_size(path, ec);
    if (ec) throw McapError("mcap '" + path + "': cannot get its size: " + ec.message());
    if (size == 0) throw McapError("mcap '" + path + "': empty file (0 bytes), not an MCAP file");
    file.open(path, std::ios::binary);
    if (!file) throw McapError("mcap '" + path + "': cannot be opened for reading");
    std::uint8_t magic[8] = {};
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(size, 8));
    readAt(0, magic, n);
    if (n < 8 || std::memcmp(magic, kMcapMagic, 8) != 0) {
      const bool lfs = n >= 7 && std::memcmp(magic, "version", 7) == 0;
      throw McapError("mcap '" + path + "': not an MCAP file (its first " + std::to_string(n) +
                      " bytes are not the MCAP magic 89 4D 43 41 50 30 0D 0A" +
                      (lfs ? "; it looks like a git-lfs pointer, not the file's content" : "") + ")");
    }
    data_crc = crc32Update(0, magic, 8);
    pos = 8;
    data_limit = size;
    readSummary();
  }

  /// The footer (29 bytes before the closing magic) and the summary section it points to.
  void readSummary() {
    constexpr std::uint64_t kFooterRecord = kMcapRecordPrefix + kMcapFooterContent;
    if (size < 8 + kFooterRecord + 8) return;
    const std::uint64_t footer_off = size - 8 - kFooterRecord;
    std::uint8_t tail[kFooterRecord + 8];
    readAt(footer_off, tail, sizeof tail);
    if (std::memcmp(tail + kFooterRecord, kMcapMagic, 8) != 0) return;  // no closing magic: cut short
    McapCursor prefix(tail, kMcapRecordPrefix);
    if (prefix.u8("opcode") != kOpFooter || prefix.u64("length") != kMcapFooterContent) {
      report.warnings.push_back("closing magic present but no Footer record before it; summary ignored");
      return;
    }
    const McapFooter footer = parseMcapFooter(tail + kMcapRecordPrefix, kMcapFooterContent);
    if (footer.summary_start != 0 && (footer.summary_start < 8 || footer.summary_start > footer_off)) {
      fail(footer_off, "Footer record: summary_start " + std::to_string(footer.summary_start) + " is outside the file");
    }
    if (footer.summary_offset_start != 0 &&
        (footer.summary_offset_start < footer.summary_start || footer.summary_offset_start > footer_off)) {
      fail(footer_off, "Footer record: summary_offset_start " + std::to_string(footer.summary_offset_start) +
                           " is outside the summary section");
    }
    const std::uint64_t start = footer.summary_start != 0 ? footer.summary_start : footer_off;
    std::vector<std::uint8_t> summary(static_cast<std::size_t>(footer_off - start));
    if (!summary.empty()) readAt(start, summary.data(), summary.size());
    if (footer.summary_crc != 0) {
      std::uint32_t crc = crc32Update(0, summary.data(), summary.size());
      crc = crc32Update(crc, tail, kFooterRecord - 4);  // the footer up to its summary_crc field
      if (crc != footer.summary_crc) {
        fail(start, "summary CRC mismatch (footer says " + hex32(footer.summary_crc) + ", computed " + hex32(crc) +
                        "): the summary section or footer is corrupted");
      }
      report.summary_crc_checked = true;
    }
    data_limit = start;
    readSummaryRecords(summary, start);
    report.has_summary = true;
  }

  void readSummaryRecords(const std::vector<std::uint8_t>& s, std::uint64_t base) {
    std::size_t at = 0;
    while (at < s.size()) {
      const std::uint64_t offset = base + at;
      if (s.size() - at < kMcapRecordPrefix) fail(offset, "summary section ends inside a record prefix");
      McapCursor prefix(s.data() + at, kMcapRecordPrefix);
      const std::uint8_t op = prefix.u8("opcode");
      const std::uint64_t len = prefix.u64("length");
      if (len > s.size() - at - kMcapRecordPrefix) failRecord(op, offset, "overruns the summary section");
      const std::uint8_t* p = s.data() + at + kMcapRecordPrefix;
      try {
        switch (op) {
          case kOpSchema: addSchema(parseMcapSchema(p, len), offset); break;
          case kOpChannel: addChannel(parseMcapChannel(p, len), offset); break;
          case kOpStatistics:
            report.statistics = parseMcapStatistics(p, len);
            report.has_statistics = true;
            break;
          case kOpChunkIndex: {
            McapChunkIndexInfo ci = parseMcapChunkIndex(p, len);
            chunk_channels[ci.chunk_start_offset] = std::move(ci.channels);
            ++report.chunk_indexes;
            break;
          }
          default: break;  // indexes and summary offsets: the linear scan does not need them
        }
      } catch (const McapFormatError& e) {
        failRecord(op, offset, e.what());
      }
      at += kMcapRecordPrefix + static_cast<std::size_t>(len);
    }
  }

  void addSchema(McapSchema s, std::uint64_t offset) {
    if (s.id == 0) fail(offset, "Schema record: id 0 is reserved (it means \"no schema\")");
    auto [it, added] = schemas.emplace(s.id, s);
    if (!added && (it->second.name != s.name || it->second.encoding != s.encoding || it->second.data != s.data)) {
      fail(offset, "Schema record: schema id " + std::to_string(s.id) + " redefined with different content");
    }
  }

  void addChannel(McapChannel c, std::uint64_t offset) {
    auto [it, added] = channels.emplace(c.id, c);
    if (!added && (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
                   it->second.message_encoding != c.message_encoding || it->second.metadata != c.metadata)) {
      fail(offset, "Channel record: channel id " + std::to_string(c.id) + " redefined with different content");
    }
  }

  void addMessage(McapMessage m, std::uint64_t offset) {
    auto ch = channels.find(m.channel_id);
    if (ch == channels.end()) {
      fail(offset, "Message record on channel id " + std::to_string(m.channel_id) + ", which no Channel record defines");
    }
    m.channel = &ch->second;
    if (ch->second.schema_id != 0) {
      auto sc = schemas.find(ch->second.schema_id);
      if (sc == schemas.end()) {
        fail(offset, "channel " + std::to_string(m.channel_id) + " (" + ch->second.topic + ") names schema id " +
                         std::to_string(ch->second.schema_id) + ", which no Schema record defines");
      }
      m.schema = &sc->second;
    }
    m.offset = offset;
    pending.push_back(std::move(m));
  }

  void truncate(const std::string& why) {
    report.truncated = true;
    report.truncation = why;
    done = true;
  }

  /// The records of a chunk's decompressed bytes. `cut`: the chunk's end is missing, a
  /// record cut at its end ends the chunk (else it is corruption).
  void readChunkRecords(McapChunkBytes r, std::uint64_t chunk_offset, bool cut) {
    std::size_t at = 0;
    while (at < r.size) {
      const auto where = [&] {
        return "chunk at byte offset " + std::to_string(chunk_offset) + ", record at byte " + std::to_string(at) +
               " of its records";
      };
      if (r.size - at < kMcapRecordPrefix) {
        if (cut) return;
        fail(chunk_offset, where() + ": ends inside the record prefix (the chunk is corrupted)");
      }
      McapCursor prefix(r.data + at, kMcapRecordPrefix);
      const std::uint8_t op = prefix.u8("opcode");
      const std::uint64_t len = prefix.u64("length");
      if (len > r.size - at - kMcapRecordPrefix) {
        if (cut) return;
        fail(chunk_offset, where() + " (" + mcapOpName(op) + ", " + std::to_string(len) +
                               " bytes) overruns the chunk (the chunk is corrupted)");
      }
      const std::uint8_t* p = r.data + at + kMcapRecordPrefix;
      try {
        switch (op) {
          case kOpSchema: addSchema(parseMcapSchema(p, len), chunk_offset); break;
          case kOpChannel: addChannel(parseMcapChannel(p, len), chunk_offset); break;
          case kOpMessage: addMessage(parseMcapMessage(p, len), chunk_offset); break;
          default: ++report.unknown_records; break;  // a chunk holds only those three
        }
      } catch (const McapFormatError& e) {
        fail(chunk_offset, where() + " (" + mcapOpName(op) + "): " + e.what());
      }
      at += kMcapRecordPrefix + static_cast<std::size_t>(len);
    }
  }

  void readChunk(std::uint64_t offset, std::size_t available, bool cut) {
    McapChunkHeader h;
    try {
      h = parseMcapChunkHeader(body.data(), available);
    } catch (const McapFormatError& e) {
      if (cut) return;
      failRecord(kOpChunk, offset, e.what());
    }
    const std::size_t have = available - h.records_pos;
    if (h.records_size > have && !cut) {
      failRecord(kOpChunk, offset, "records field of " + std::to_string(h.records_size) + " bytes overruns the record");
    }
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(h.records_size, have));
    McapChunkBytes records;
    try {
      records = decoder.decompress(h.compression, h.records, n, h.uncompressed_size, cut);
    } catch (const McapFormatError& e) {
      failRecord(kOpChunk, offset, e.what());
    }
    if (!cut && h.uncompressed_crc != 0) {
      const std::uint32_t crc = crc32Update(0, records.data, records.size);
      if (crc != h.uncompressed_crc) {
        failRecord(kOpChunk, offset, "CRC mismatch of its uncompressed records (stored " + hex32(h.uncompressed_crc) +
                                         ", computed " + hex32(crc) + "): the chunk is corrupted");
      }
      ++report.chunk_crcs_checked;
    }
    ++report.chunks;
    readChunkRecords(records, offset, cut);
  }

  /// Whether the chunk at `offset` holds, by its Chunk Index, no wanted channel (and only
  /// channels the summary defines).
  bool skippable(std::uint64_t offset) const {
    if (wanted.empty()) return false;
    const auto it = chunk_channels.find(offset);
    if (it == chunk_channels.end()) return false;
    for (const std::uint16_t id : it->second) {
      if (wanted.count(id) != 0 || channels.count(id) == 0) return false;
    }
    return true;
  }

  void endOfData(std::uint64_t offset) {
    done = true;
    if (report.has_statistics && report.chunks_skipped == 0 && report.statistics.message_count != report.messages + pending.size()) {
      report.warnings.push_back("the Statistics record counts " + std::to_string(report.statistics.message_count) +
                                " messages, the data section holds " + std::to_string(report.messages + pending.size()));
    }
    if (!report.has_summary) {
      truncate("the file ends after its data section (byte offset " + std::to_string(offset) +
               ") without a valid footer: the summary is missing or cut; every message was read");
    }
  }

  /// Reads the record at `pos` (messages go to `pending`); sets `done` at the end.
  void readRecord() {
    const std::uint64_t offset = pos;
    if (offset == data_limit) {
      if (!report.has_summary) {
        truncate("the file ends at byte " + std::to_string(size) +
                 ", after a complete record, without Data End record or footer; every message before was read");
      } else {  // the spec requires one; a summary after the last record means it was lost
        fail(offset, "no Data End record before the summary section (corrupted?)");
      }
      return;
    }
    const std::uint64_t room = data_limit - offset;
    if (room < kMcapRecordPrefix) {
      if (report.has_summary) fail(offset, "the data section ends inside a record prefix");
      truncate("the file ends at byte " + std::to_string(size) + ", inside the prefix of a record at byte offset " +
               std::to_string(offset) + "; every message before it was read");
      return;
    }
    std::uint8_t pre[kMcapRecordPrefix];
    readAt(offset, pre, sizeof pre);
    McapCursor prefix(pre, sizeof pre);
    const std::uint8_t op = prefix.u8("opcode");
    const std::uint64_t len = prefix.u64("length");
    if (!header_seen && op != kOpHeader) fail(offset, "the first record is " + mcapOpName(op) + ", not a Header");
    const bool cut = len > room - kMcapRecordPrefix;
    if (cut && report.has_summary) failRecord(op, offset, std::to_string(len) + " bytes overrun the data section");
    if (op == kOpChunk && !cut && skippable(offset)) {
      pos = offset + kMcapRecordPrefix + len;
      ++report.chunks_skipped;
      return;
    }
    const std::size_t available = static_cast<std::size_t>(cut ? room - kMcapRecordPrefix : len);
    body.resize(available);
    if (available > 0) readAt(offset + kMcapRecordPrefix, body.data(), available);
    pos = offset + kMcapRecordPrefix + available;
    if (cut) {
      std::string what = "the file ends at byte " + std::to_string(size) + ", inside a " + mcapOpName(op) +
                         " record at byte offset " + std::to_string(offset) + " (" + std::to_string(available) +
                         " of its " + std::to_string(len) + " bytes)";
      if (op == kOpChunk) {
        const std::size_t before = pending.size();
        readChunk(offset, available, true);
        what += "; " + std::to_string(pending.size() - before) + " complete messages recovered from the chunk's start";
      }
      truncate(what + "; every complete message before the cut was read");
      return;
    }
    if (op == kOpDataEnd) {
      std::uint32_t stored = 0;
      try {
        stored = parseMcapDataEnd(body.data(), body.size());
      } catch (const McapFormatError& e) {
        failRecord(op, offset, e.what());
      }
      if (stored != 0 && report.chunks_skipped == 0) {  // skipped chunks are not in data_crc
        if (stored != data_crc) {
          failRecord(op, offset, "data section CRC mismatch (stored " + hex32(stored) + ", computed " + hex32(data_crc) +
                                     "): the data section is corrupted");
        }
        report.data_crc_checked = true;
      }
      endOfData(offset);
      return;
    }
    data_crc = crc32Update(data_crc, pre, sizeof pre);
    data_crc = crc32Update(data_crc, body.data(), body.size());
    try {
      switch (op) {
        case kOpHeader:
          if (!header_seen) parseMcapHeader(body.data(), body.size(), report.profile, report.library);
          header_seen = true;
          break;
        case kOpSchema: addSchema(parseMcapSchema(body.data(), body.size()), offset); break;
        case kOpChannel: addChannel(parseMcapChannel(body.data(), body.size()), offset); break;
        case kOpMessage: addMessage(parseMcapMessage(body.data(), body.size()), offset); break;
        case kOpChunk: readChunk(offset, body.size(), false); break;
        case kOpAttachment: {
          McapAttachmentInfo a = parseMcapAttachment(body.data(), body.size());
          a.offset = offset;
          report.attachments.push_back(std::move(a));
          break;
        }
        case kOpMetadata: report.metadata.push_back(parseMcapMetadata(body.data(), body.size())); break;
        case kOpFooter: endOfData(offset); break;  // no Data End record: a footer ends the data
        case kOpMessageIndex: case kOpChunkIndex: case kOpAttachmentIndex: case kOpStatistics:
        case kOpMetadataIndex: case kOpSummaryOffset:
          break;  // indexes: the linear scan does not need them
        default: ++report.unknown_records; break;  // the spec: readers skip unknown opcodes
      }
    } catch (const McapFormatError& e) {
      failRecord(op, offset, e.what());
    }
  }
};

McapReader::McapReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->open();
}

McapReader::~McapReader() = default;

bool McapReader::next(McapMessage& out) {
  Impl& d = *impl_;
  while (d.pending.empty()) {
    if (d.done) return false;
    d.readRecord();
  }
  out = std::move(d.pending.front());
  d.pending.pop_front();
  ++d.report.messages;
  return true;
}

void McapReader::skipChunksWithout(const std::set<std::uint16_t>& channels) { impl_->wanted = channels; }

const McapReadReport& McapReader::report() const { return impl_->report; }
const std::map<std::uint16_t, McapSchema>& McapReader::schemas() const { return impl_->schemas; }
const std::map<std::uint16_t, McapChannel>& McapReader::channels() const { return impl_->channels; }
const std::string& McapReader::path() const { return impl_->path; }

}  // namespace lion
