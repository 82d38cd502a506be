#pragma once
/// MCAP output (https://mcap.dev/spec), our own writer on libzstd / liblz4: Header, then
/// the data section in chunks (zstd, lz4 or uncompressed) each followed by its Message
/// Index records, Data End with the data section CRC, then a summary section (Schemas,
/// Channels, Statistics, Chunk Indexes), Summary Offsets and a Footer with the summary
/// CRC: the layout `mcap` CLI and rosbag2 write, readable by our McapReader and by others.
/// A Schema and a Channel record go into the data section once, in the chunk of the first
/// message that uses them (as foxglove's writer does); the summary repeats all of them.
/// Ids are numbered as foxglove's writer numbers them: schemas and channels from 1.
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lion/io/mcap_reader.h"  // McapError

namespace lion {

struct McapWriterOptions {
  std::string profile = "ros2";
  std::string library = "lion";
  enum class Compression { kNone, kZstd, kLz4 } compression = Compression::kZstd;
  std::size_t chunk_size = 4 * 1024 * 1024;  ///< uncompressed bytes per chunk before it is closed
  int zstd_level = 3;
};

class McapWriter {
 public:
  /// Creates/overwrites the file; throws McapError (lion/io/mcap_reader.h) naming it.
  McapWriter(const std::string& path, McapWriterOptions options = {});
  ~McapWriter();  ///< closes when close() was not called (errors are logged, not thrown)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Returns the schema id (1, 2, ...).
  std::uint16_t addSchema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Returns the channel id (1, 2, ...). schema_id 0: schemaless; another id must be one
  /// addSchema() returned (else McapError).
  std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  /// Throws McapError: a channel id addChannel() did not return, after close(), an I/O error.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  /// Flushes the last chunk and writes the summary and footer; throws McapError on an I/O error.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lion
