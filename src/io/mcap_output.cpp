// McapOutput: buffered appends through stdio, every error checked (see mcap_output.h).
#include "mcap_output.h"

#include <cerrno>
#include <cstring>

#include "lion/io/mcap_reader.h"
#include "mcap_records.h"

namespace lion::detail {
namespace {
constexpr std::size_t kBufferBytes = 1 << 20;
}

McapOutput::McapOutput(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw McapError("mcap '" + path + "': cannot create the file: " + std::strerror(errno));
  std::setvbuf(file_, nullptr, _IOFBF, kBufferBytes);
}

McapOutput::~McapOutput() {
  if (file_) std::fclose(file_);
}

void McapOutput::fail(const std::string& what, int err) {
  failed_ = true;
  throw McapError("mcap '" + path_ + "': " + what + " at byte offset " + std::to_string(offset_) + ": " +
                  (err != 0 ? std::strerror(err) : "unknown error"));
}

void McapOutput::write(const std::uint8_t* data, std::size_t n) {
  if (!file_ || failed_) {
    throw McapError("mcap '" + path_ + "': not written, " +
                    (failed_ ? "an earlier write failed" : "the file is closed"));
  }
  errno = 0;
  if (n > 0 && std::fwrite(data, 1, n, file_) != n) fail("write of " + std::to_string(n) + " bytes failed", errno);
  crc_ = crc32Update(crc_, data, n);
  offset_ += n;
}

void McapOutput::close() {
  if (!file_) return;
  std::FILE* f = file_;
  file_ = nullptr;
  errno = 0;
  const bool flushed = std::fflush(f) == 0;
  const int flush_err = errno;
  errno = 0;
  const bool closed = std::fclose(f) == 0;
  const int close_err = errno;
  if (failed_) throw McapError("mcap '" + path_ + "': incomplete, an earlier write failed");
  if (!flushed) fail("flush failed", flush_err);
  if (!closed) fail("close failed", close_err);
}

}  // namespace lion::detail
