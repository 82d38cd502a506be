#pragma once
/// MCAP input (https://mcap.dev/spec), our own reader on libzstd and liblz4: every message
/// of the file in file order, with its channel and schema. Chunked and unchunked files,
/// chunks uncompressed, "zstd" or "lz4" (LZ4 frame format); with or without a summary and
/// indexes. CRCs are checked where the file has them (chunk records, data section,
/// summary, attachments). Record opcodes it does not know are skipped, as the spec asks;
/// records longer than their fields (padding) are read by their length.
///
/// A file cut short (a recording ended by a power loss: no footer, a record cut in the
/// middle) is read linearly up to the cut: every complete message before it is yielded,
/// then next() returns false with McapReadReport::truncated set. A file that is corrupted
/// (a CRC mismatch, a record that overruns its chunk, an unknown compression, not an MCAP
/// file) throws McapError naming the file, the byte offset and the problem.
///
/// Not yet a MessageSource: `lion run` / `lion info` do not read MCAP yet (issue 19).
#include <cstdint>
#include <map>
#include <set>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace lion {

/// An MCAP file that cannot be read: names the file, the byte offset and the problem.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct McapSchema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::vector<std::uint8_t> data;
};

struct McapChannel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  ///< 0: no schema
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

/// One message, with the channel and schema it was written on.
struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      ///< [ns]
  std::uint64_t publish_time = 0;  ///< [ns]
  std::vector<std::uint8_t> data;
  const McapChannel* channel = nullptr;  ///< owned by the reader, valid while it lives
  const McapSchema* schema = nullptr;    ///< nullptr for a schemaless channel (schema id 0)
  std::uint64_t offset = 0;  ///< file offset of the Message record, or of the chunk holding it
};

struct McapStatistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct McapMetadata {
  std::string name;
  std::map<std::string, std::string> values;
};

/// An attachment met in the data section (its data is checked against its CRC, not kept).
struct McapAttachmentInfo {
  std::string name, media_type;
  std::uint64_t log_time = 0, create_time = 0;
  std::uint64_t data_size = 0;
  std::uint64_t offset = 0;  ///< of the Attachment record
};

/// What was read and checked, and where a cut file ends.
struct McapReadReport {
  std::string profile, library;      ///< of the Header record
  bool has_summary = false;          ///< a valid footer was found and its summary section read
  bool has_statistics = false;       ///< the summary holds a Statistics record
  McapStatistics statistics;
  std::size_t chunk_indexes = 0;     ///< Chunk Index records in the summary
  std::size_t messages = 0;          ///< yielded so far
  std::size_t chunks = 0;            ///< chunks read so far
  std::size_t chunks_skipped = 0;    ///< stepped over unread (skipChunksWithout)
  std::size_t chunk_crcs_checked = 0;
  bool data_crc_checked = false;     ///< the Data End record's CRC was present and matched
  bool summary_crc_checked = false;  ///< the footer's summary CRC was present and matched
  std::size_t unknown_records = 0;   ///< records of opcodes this reader does not know, skipped
  std::vector<McapMetadata> metadata;
  std::vector<McapAttachmentInfo> attachments;
  bool truncated = false;            ///< the file is cut short (see truncation)
  std::string truncation;            ///< where it ends and what was lost; "" when not truncated
  std::vector<std::string> warnings; ///< problems that did not stop the reading
};

class McapReader {
 public:
  /// Opens the file, checks its magic, and reads its footer and summary when present.
  /// Throws McapError: missing or empty file, wrong magic, a summary CRC mismatch.
  explicit McapReader(const std::string& path);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  /// The next message in file order; false at the end of the data section, or at the cut
  /// of a truncated file (report().truncated). Throws McapError on a corrupted file.
  bool next(McapMessage& out);

  /// Steps over, unread, every chunk the summary's Chunk Index lists with channels all
  /// known and none of `channels` (no decompression, no CRC; the data section's CRC and the
  /// Statistics message count are then not checked). Messages of other channels still come
  /// out of the chunks read. An empty set (the default) reads every chunk. Before next().
  void skipChunksWithout(const std::set<std::uint16_t>& channels);

  const McapReadReport& report() const;
  /// Schemas and channels known so far (from the summary, and the data section read so far).
  const std::map<std::uint16_t, McapSchema>& schemas() const;
  const std::map<std::uint16_t, McapChannel>& channels() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lion
