#pragma once
// Internal to lion_io: the file an MCAP writer appends to, with the byte offset reached and
// a running CRC32 of the bytes written since the last restartCrc().
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace lion::detail {

class McapOutput {
 public:
  /// Creates/truncates `path`; throws McapError naming it and the system's reason.
  explicit McapOutput(const std::string& path);
  ~McapOutput();  ///< closes the file without checking (close() reports errors)
  McapOutput(const McapOutput&) = delete;
  McapOutput& operator=(const McapOutput&) = delete;

  /// Appends; throws McapError naming the file, the offset and the reason. After a failed
  /// write every later write and close() throws too.
  void write(const std::uint8_t* data, std::size_t n);
  /// Flushes and closes; throws McapError when that fails (a full disk shows here at last).
  void close();

  std::uint64_t offset() const { return offset_; }
  std::uint32_t crc() const { return crc_; }
  void restartCrc() { crc_ = 0; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what, int err);
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint32_t crc_ = 0;
  bool failed_ = false;
};

}  // namespace lion::detail
