// OMG CDR (XCDR1, plain CDR_BE / CDR_LE) reader and little-endian writer.
#include "lion/io/cdr.h"

#include <cstring>

namespace lion {
namespace {

constexpr std::size_t kHeaderSize = 4;

/// Representation identifiers of the encapsulation header (DDS-XTypes 7.6.3.1.2).
std::string encapsulationName(std::uint16_t id) {
  switch (id) {
    case 0x0000: return "CDR_BE";
    case 0x0001: return "CDR_LE";
    case 0x0002: return "PL_CDR_BE";
    case 0x0003: return "PL_CDR_LE";
    case 0x0006: return "CDR2_BE (XCDR2)";
    case 0x0007: return "CDR2_LE (XCDR2)";
    case 0x0008: return "D_CDR2_BE (XCDR2)";
    case 0x0009: return "D_CDR2_LE (XCDR2)";
    case 0x000a: return "PL_CDR2_BE (XCDR2)";
    case 0x000b: return "PL_CDR2_LE (XCDR2)";
    default: return "unknown";
  }
}

std::string hex4(std::uint16_t v) {
  static const char digits[] = "0123456789abcdef";
  std::string s = "0x";
  for (int shift = 12; shift >= 0; shift -= 4) s += digits[(v >> shift) & 0xf];
  return s;
}

template <class U>
void appendLittleEndian(std::vector<std::uint8_t>& buf, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i) buf.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

// ---- CdrReader ----------------------------------------------------------------------

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size) {
  if (size < kHeaderSize || data == nullptr) {
    throw CdrError("CDR message of " + std::to_string(size) + " bytes is shorter than the 4-byte encapsulation header");
  }
  const std::uint16_t id = static_cast<std::uint16_t>((data[0] << 8) | data[1]);
  if (id != 0x0000 && id != 0x0001) {
    throw CdrError("encapsulation " + hex4(id) + " (" + encapsulationName(id) +
                   ") is not plain CDR (CDR_BE 0x0000 / CDR_LE 0x0001)");
  }
  big_endian_ = id == 0x0000;
  data_ = data + kHeaderSize;
  size_ = size - kHeaderSize;
}

namespace {

/// Throws unless n bytes are left at pos.
void need(std::size_t pos, std::size_t size, std::size_t n, const char* what) {
  if (n > size - pos) {
    throw CdrError(std::string("truncated: ") + what + " needs " + std::to_string(n) + " bytes at offset " +
                   std::to_string(pos) + ", " + std::to_string(size - pos) + " left");
  }
}

template <class U>
U readUnsigned(const std::uint8_t* p, bool big_endian) {
  U v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) {
    const std::size_t k = big_endian ? i : sizeof(U) - 1 - i;
    v = static_cast<U>((v << 8) | p[k]);
  }
  return v;
}

/// Skips the padding to sizeof(U), then reads a U in the message's byte order.
template <class U>
U readAligned(const std::uint8_t* data, std::size_t size, std::size_t& pos, bool big_endian, const char* what) {
  const std::size_t pad = (sizeof(U) - pos % sizeof(U)) % sizeof(U);
  need(pos, size, pad + sizeof(U), what);
  pos += pad;
  const U v = readUnsigned<U>(data + pos, big_endian);
  pos += sizeof(U);
  return v;
}

}  // namespace

void CdrReader::align(std::size_t n) {
  if (n <= 1) return;
  const std::size_t pad = (n - pos_ % n) % n;
  need(pos_, size_, pad, "alignment padding");
  pos_ += pad;
}

std::uint16_t CdrReader::u16() { return readAligned<std::uint16_t>(data_, size_, pos_, big_endian_, "uint16"); }
std::uint32_t CdrReader::u32() { return readAligned<std::uint32_t>(data_, size_, pos_, big_endian_, "uint32"); }
std::uint64_t CdrReader::u64() { return readAligned<std::uint64_t>(data_, size_, pos_, big_endian_, "uint64"); }

std::uint8_t CdrReader::u8() {
  need(pos_, size_, 1, "uint8");
  return data_[pos_++];
}
std::int8_t CdrReader::i8() { return static_cast<std::int8_t>(u8()); }
std::int16_t CdrReader::i16() { return static_cast<std::int16_t>(u16()); }
std::int32_t CdrReader::i32() { return static_cast<std::int32_t>(u32()); }
std::int64_t CdrReader::i64() { return static_cast<std::int64_t>(u64()); }

float CdrReader::f32() {
  const std::uint32_t bits = u32();
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

double CdrReader::f64() {
  const std::uint64_t bits = u64();
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

bool CdrReader::boolean() {
  const std::size_t at = pos_;
  const std::uint8_t v = u8();
  if (v > 1) throw CdrError("bool at offset " + std::to_string(at) + " has byte value " + std::to_string(v) + ", not 0 or 1");
  return v == 1;
}

std::string CdrReader::string() {
  const std::size_t at = pos_;
  const std::uint32_t length = u32();
  if (length == 0) return std::string();  // some writers encode "" without the NUL
  need(pos_, size_, length, "string");
  if (data_[pos_ + length - 1] != 0) {
    throw CdrError("string at offset " + std::to_string(at) + " of length " + std::to_string(length) +
                   " does not end with a NUL");
  }
  std::string s(reinterpret_cast<const char*>(data_ + pos_), length - 1);
  pos_ += length;
  return s;
}

std::uint32_t CdrReader::sequenceLength(std::size_t min_element_size) {
  const std::size_t at = pos_;
  const std::uint32_t n = u32();
  if (min_element_size > 0 && n > remaining() / min_element_size) {
    throw CdrError("sequence at offset " + std::to_string(at) + " claims " + std::to_string(n) + " elements of at least " +
                   std::to_string(min_element_size) + " bytes, only " + std::to_string(remaining()) + " bytes left");
  }
  return n;
}

void CdrReader::bytes(std::size_t n, std::vector<std::uint8_t>& out) {
  need(pos_, size_, n, "byte array");
  out.assign(data_ + pos_, data_ + pos_ + n);
  pos_ += n;
}

void CdrReader::skip(std::size_t n) {
  need(pos_, size_, n, "skipped bytes");
  pos_ += n;
}

// ---- CdrWriter ----------------------------------------------------------------------

CdrWriter::CdrWriter() : buf_{0x00, 0x01, 0x00, 0x00} {}

void CdrWriter::align(std::size_t n) {
  if (n <= 1) return;
  while ((buf_.size() - kHeaderSize) % n != 0) buf_.push_back(0);
}

void CdrWriter::u8(std::uint8_t v) { buf_.push_back(v); }
void CdrWriter::i8(std::int8_t v) { u8(static_cast<std::uint8_t>(v)); }
void CdrWriter::u16(std::uint16_t v) {
  align(2);
  appendLittleEndian(buf_, v);
}
void CdrWriter::i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
void CdrWriter::u32(std::uint32_t v) {
  align(4);
  appendLittleEndian(buf_, v);
}
void CdrWriter::i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
void CdrWriter::u64(std::uint64_t v) {
  align(8);
  appendLittleEndian(buf_, v);
}
void CdrWriter::i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }

void CdrWriter::f32(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  u32(bits);
}

void CdrWriter::f64(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  u64(bits);
}

void CdrWriter::boolean(bool v) { u8(v ? 1 : 0); }

void CdrWriter::string(const std::string& s) {
  if (s.size() >= 0xffffffffu) throw CdrError("string of " + std::to_string(s.size()) + " bytes does not fit a CDR string");
  u32(static_cast<std::uint32_t>(s.size() + 1));
  buf_.insert(buf_.end(), s.begin(), s.end());
  buf_.push_back(0);
}

void CdrWriter::sequenceLength(std::uint32_t n) { u32(n); }

void CdrWriter::bytes(const std::uint8_t* p, std::size_t n) {
  if (n > 0) buf_.insert(buf_.end(), p, p + n);
}

}  // namespace lion
