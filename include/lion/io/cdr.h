#pragma once
/// OMG CDR (XCDR1) as ROS 2 serializes messages: a 4-byte encapsulation header
/// (0x00 0x00 big endian, 0x00 0x01 little endian, then 2 option bytes), then the fields,
/// each primitive aligned to its size (8 bytes at most) counted from the end of the header.
/// Strings: uint32 length including the terminating NUL, the bytes, the NUL. Sequences:
/// uint32 element count, the elements. Fixed arrays: the elements only.
///
/// CdrReader checks every length against the bytes left before it allocates, so a
/// corrupted message throws CdrError and never reads out of bounds or allocates gigabytes.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace lion {

class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CdrReader {
 public:
  /// Reads the encapsulation header; throws CdrError for fewer than 4 bytes or an
  /// encapsulation other than CDR_BE / CDR_LE (e.g. PL_CDR, XCDR2), naming it.
  CdrReader(const std::uint8_t* data, std::size_t size);
  explicit CdrReader(const std::vector<std::uint8_t>& bytes) : CdrReader(bytes.data(), bytes.size()) {}
  /// The reader keeps a pointer into the bytes: a temporary would dangle.
  explicit CdrReader(std::vector<std::uint8_t>&&) = delete;

  bool bigEndian() const { return big_endian_; }
  std::uint8_t u8();
  std::int8_t i8();
  std::uint16_t u16();
  std::int16_t i16();
  std::uint32_t u32();
  std::int32_t i32();
  std::uint64_t u64();
  std::int64_t i64();
  float f32();
  double f64();
  bool boolean();
  std::string string();
  /// A sequence length, checked against the bytes left for elements of at least
  /// min_element_size bytes each.
  std::uint32_t sequenceLength(std::size_t min_element_size);
  /// n raw bytes (uint8 arrays / sequences: no alignment, no byte swap).
  void bytes(std::size_t n, std::vector<std::uint8_t>& out);
  void skip(std::size_t n);
  /// Moves to the next multiple of n (1, 2, 4, 8) from the origin.
  void align(std::size_t n);
  std::size_t position() const { return pos_; }      ///< from the origin (after the header)
  std::size_t remaining() const { return size_ - pos_; }

 private:
  const std::uint8_t* data_ = nullptr;  ///< origin: first byte after the header
  std::size_t size_ = 0, pos_ = 0;
  bool big_endian_ = false;
};

/// Little-endian CDR, as ROS 2 writes by default.
class CdrWriter {
 public:
  CdrWriter();  ///< writes the CDR_LE encapsulation header
  void u8(std::uint8_t v);
  void i8(std::int8_t v);
  void u16(std::uint16_t v);
  void i16(std::int16_t v);
  void u32(std::uint32_t v);
  void i32(std::int32_t v);
  void u64(std::uint64_t v);
  void i64(std::int64_t v);
  void f32(float v);
  void f64(double v);
  void boolean(bool v);
  void string(const std::string& s);
  void sequenceLength(std::uint32_t n);
  void bytes(const std::uint8_t* p, std::size_t n);
  void align(std::size_t n);
  const std::vector<std::uint8_t>& data() const { return buf_; }
  std::vector<std::uint8_t> take() { return std::move(buf_); }

 private:
  std::vector<std::uint8_t> buf_;
};

}  // namespace lion
