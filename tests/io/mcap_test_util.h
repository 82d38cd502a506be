#pragma once
// Helpers of the MCAP reader tests: a small MCAP writer (uncompressed, zstd or lz4 chunks,
// with or without summary, CRCs, padding and unknown records), and a tiny JSON parser for
// the conformance files' expected records.
#include <lz4frame.h>
#include <zstd.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mcap_records.h"  // src/io: opcodes, magic, CRC32

namespace lion::test {

using Bytes = std::vector<std::uint8_t>;

/// A per-process directory for test files, in /dev/shm where it exists (the MCAP tests
/// write and read thousands of small files: a cut or flip at every byte), removed when the
/// test program ends.
class McapTempDir {
 public:
  explicit McapTempDir(const std::string& prefix) {
    namespace fs = std::filesystem;
    const fs::path shm = "/dev/shm";
    std::error_code ec;
    dir_ = (fs::is_directory(shm, ec) ? shm : fs::temp_directory_path()) / (prefix + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  ~McapTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  McapTempDir(const McapTempDir&) = delete;
  McapTempDir& operator=(const McapTempDir&) = delete;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

struct McapWriteOptions {
  bool chunked = false;
  std::string compression;          ///< "", "zstd", "lz4" or anything (stored uncompressed under that name)
  std::size_t messages_per_chunk = 3;
  bool summary = true;              ///< summary section (schemas, channels, statistics, chunk indexes)
  bool crcs = true;                 ///< else every CRC field is 0 ("not available")
  std::size_t padding = 0;          ///< extra bytes after the fields of records that have fixed fields
  bool unknown_records = false;     ///< a record of opcode 0x80 after each message / chunk
  std::string profile = "ros2", library = "lion-test";  ///< of the Header record
};

/// One message as written: its bytes, and the file offset at which all its bytes are present
/// (the Message record's end; inside an uncompressed chunk too; a compressed chunk's end).
struct WrittenMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;
  Bytes data;
  std::uint64_t complete_at = 0;
};

class McapTestWriter {
 public:
  explicit McapTestWriter(McapWriteOptions o = {}) : o_(std::move(o)) {
    out_.assign(detail::kMcapMagic, detail::kMcapMagic + 8);
    Bytes h;
    str(h, o_.profile);
    str(h, o_.library);
    pad(h);
    append(out_, detail::kOpHeader, h);
  }

  void schema(std::uint16_t id, const std::string& name, const std::string& enc, const Bytes& data) {
    Bytes b;
    u16(b, id);
    str(b, name);
    str(b, enc);
    u32(b, static_cast<std::uint32_t>(data.size()));
    b.insert(b.end(), data.begin(), data.end());
    summary_schemas_.push_back(b);
    pad(b);
    append(stream(), detail::kOpSchema, b);
    ++schema_count_;
  }

  void channel(std::uint16_t id, std::uint16_t schema_id, const std::string& topic, const std::string& enc,
               const std::map<std::string, std::string>& meta = {}) {
    Bytes b;
    u16(b, id);
    u16(b, schema_id);
    str(b, topic);
    str(b, enc);
    strMap(b, meta);
    summary_channels_.push_back(b);
    pad(b);
    append(stream(), detail::kOpChannel, b);
    ++channel_count_;
  }

  void message(std::uint16_t channel_id, std::uint32_t seq, std::uint64_t log_time, std::uint64_t pub, const Bytes& data) {
    Bytes b;
    u16(b, channel_id);
    u32(b, seq);
    u64(b, log_time);
    u64(b, pub);
    b.insert(b.end(), data.begin(), data.end());
    append(stream(), detail::kOpMessage, b);
    written_.push_back({channel_id, seq, log_time, pub, data, 0});
    if (o_.chunked) {
      chunk_msgs_.push_back({written_.size() - 1, chunk_.size()});  // where its record ends in the chunk
    } else {
      written_.back().complete_at = out_.size();
    }
    if (o_.unknown_records) append(stream(), 0x80, Bytes{1, 2, 3, 4});
    counts_[channel_id]++;
    if (start_ == 0 || log_time < start_) start_ = log_time;
    end_ = std::max(end_, log_time);
    if (o_.chunked && chunk_msgs_.size() >= o_.messages_per_chunk) flushChunk();
  }

  void metadata(const std::string& name, const std::map<std::string, std::string>& m) {
    flushChunk();
    Bytes b;
    str(b, name);
    strMap(b, m);
    pad(b);
    append(out_, detail::kOpMetadata, b);
  }

  void attachment(const std::string& name, const std::string& media, const Bytes& data) {
    flushChunk();
    Bytes b;
    u64(b, 1);
    u64(b, 2);
    str(b, name);
    str(b, media);
    u64(b, data.size());
    b.insert(b.end(), data.begin(), data.end());
    u32(b, o_.crcs ? detail::crc32Update(0, b.data(), b.size()) : 0);
    append(out_, detail::kOpAttachment, b);
  }

  /// The whole file.
  Bytes finish() {
    flushChunk();
    Bytes de;
    u32(de, o_.crcs ? detail::crc32Update(0, out_.data(), out_.size()) : 0);
    pad(de);
    data_end_at_ = out_.size();
    append(out_, detail::kOpDataEnd, de);
    std::uint64_t summary_start = 0;
    if (o_.summary) {
      summary_start = out_.size();
      for (const Bytes& s : summary_schemas_) append(out_, detail::kOpSchema, s);
      for (const Bytes& c : summary_channels_) append(out_, detail::kOpChannel, c);
      Bytes st;
      u64(st, written_.size());
      u16(st, static_cast<std::uint16_t>(schema_count_));
      u32(st, static_cast<std::uint32_t>(channel_count_));
      u32(st, 0);
      u32(st, 0);
      u32(st, static_cast<std::uint32_t>(chunk_indexes_.size()));
      u64(st, start_);
      u64(st, end_);
      u32(st, static_cast<std::uint32_t>(counts_.size() * 10));
      for (const auto& [id, n] : counts_) {
        u16(st, id);
        u64(st, n);
      }
      append(out_, detail::kOpStatistics, st);
      for (const Bytes& ci : chunk_indexes_) append(out_, detail::kOpChunkIndex, ci);
    }
    const std::size_t footer_at = out_.size();
    Bytes f;
    u64(f, summary_start);
    u64(f, 0);
    append(out_, detail::kOpFooter, f);
    out_[footer_at + 1] = 20;  // the length includes the CRC appended below
    const std::uint64_t crc_from = summary_start != 0 ? summary_start : footer_at;
    const std::uint32_t crc = detail::crc32Update(0, out_.data() + crc_from, out_.size() - crc_from);
    u32(out_, o_.crcs ? crc : 0);
    out_.insert(out_.end(), detail::kMcapMagic, detail::kMcapMagic + 8);
    return out_;
  }

  const std::vector<WrittenMessage>& messages() const { return written_; }
  std::uint64_t dataEndOffset() const { return data_end_at_; }
  /// File offsets of the Chunk records written.
  const std::vector<std::uint64_t>& chunkOffsets() const { return chunk_offsets_; }
  /// File offsets just past the Chunk records written.
  const std::vector<std::uint64_t>& chunkEnds() const { return chunk_ends_; }

  static void u16(Bytes& b, std::uint16_t v) { le(b, v, 2); }
  static void u32(Bytes& b, std::uint32_t v) { le(b, v, 4); }
  static void u64(Bytes& b, std::uint64_t v) { le(b, v, 8); }
  static void str(Bytes& b, const std::string& s) {
    u32(b, static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }

 private:
  static void le(Bytes& b, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  static void strMap(Bytes& b, const std::map<std::string, std::string>& m) {
    Bytes inner;
    for (const auto& [k, v] : m) {
      str(inner, k);
      str(inner, v);
    }
    u32(b, static_cast<std::uint32_t>(inner.size()));
    b.insert(b.end(), inner.begin(), inner.end());
  }
  static void append(Bytes& out, std::uint8_t op, const Bytes& content) {
    out.push_back(op);
    u64(out, content.size());
    out.insert(out.end(), content.begin(), content.end());
  }
  void pad(Bytes& b) const { b.insert(b.end(), o_.padding, 0xAB); }
  Bytes& stream() { return o_.chunked ? chunk_ : out_; }

  static Bytes compress(const std::string& compression, const Bytes& raw) {
    if (compression == "zstd") {
      Bytes c(ZSTD_compressBound(raw.size()));
      const std::size_t n = ZSTD_compress(c.data(), c.size(), raw.data(), raw.size(), 3);
      if (ZSTD_isError(n)) throw std::runtime_error("zstd compression failed");
      c.resize(n);
      return c;
    }
    if (compression == "lz4") {
      Bytes c(LZ4F_compressFrameBound(raw.size(), nullptr));
      const std::size_t n = LZ4F_compressFrame(c.data(), c.size(), raw.data(), raw.size(), nullptr);
      if (LZ4F_isError(n)) throw std::runtime_error("lz4 compression failed");
      c.resize(n);
      return c;
    }
    return raw;
  }

  void flushChunk() {
    if (!o_.chunked || chunk_.empty()) return;
    const Bytes records = compress(o_.compression, chunk_);
    Bytes b;
    u64(b, start_);
    u64(b, end_);
    u64(b, chunk_.size());
    u32(b, o_.crcs ? detail::crc32Update(0, chunk_.data(), chunk_.size()) : 0);
    str(b, o_.compression);
    u64(b, records.size());
    const std::uint64_t chunk_at = out_.size();
    const std::uint64_t records_at = chunk_at + 9 + b.size();
    b.insert(b.end(), records.begin(), records.end());
    pad(b);
    append(out_, detail::kOpChunk, b);
    chunk_offsets_.push_back(chunk_at);
    const bool raw = o_.compression.empty();
    for (const auto& [idx, end] : chunk_msgs_) written_[idx].complete_at = raw ? records_at + end : out_.size();
    chunk_ends_.push_back(out_.size());
    Bytes ci;
    u64(ci, start_);
    u64(ci, end_);
    u64(ci, chunk_at);
    u64(ci, out_.size() - chunk_at);
    u32(ci, 0);
    u64(ci, 0);
    str(ci, o_.compression);
    u64(ci, records.size());
    u64(ci, chunk_.size());
    chunk_indexes_.push_back(ci);
    if (o_.unknown_records) append(out_, 0x81, Bytes{9, 9});
    chunk_.clear();
    chunk_msgs_.clear();
  }

  McapWriteOptions o_;
  Bytes out_, chunk_;
  std::vector<std::pair<std::size_t, std::size_t>> chunk_msgs_;  ///< (index in written_, offset in chunk_)
  std::vector<WrittenMessage> written_;
  std::vector<Bytes> summary_schemas_, summary_channels_, chunk_indexes_;
  std::vector<std::uint64_t> chunk_offsets_, chunk_ends_;
  std::map<std::uint16_t, std::uint64_t> counts_;
  std::size_t schema_count_ = 0, channel_count_ = 0;
  std::uint64_t start_ = 0, end_ = 0, data_end_at_ = 0;
};

inline void writeFile(const std::string& path, const Bytes& b) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

inline Bytes readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

/// A JSON value (enough for the conformance files: objects, arrays, strings, numbers, literals).
struct Json {
  enum class Kind { kNull, kString, kNumber, kArray, kObject, kBool } kind = Kind::kNull;
  std::string text;  ///< string value, or the number / literal as written
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;
  const Json* get(const std::string& key) const {
    for (const auto& [k, v] : members) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string& s) : s_(s) {}
  Json parse() {
    Json v = value();
    ws();
    if (i_ != s_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("json: " + why + " at character " + std::to_string(i_));
  }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  char peek() {
    ws();
    if (i_ >= s_.size()) fail("unexpected end");
    return s_[i_];
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') {
        ++i_;
        if (i_ >= s_.size()) fail("cut escape");
        const char e = s_[i_];
        if (e == 'n') out += '\n';
        else if (e == 't') out += '\t';
        else if (e == 'u') {
          out += static_cast<char>(std::stoi(s_.substr(i_ + 1, 4), nullptr, 16));  // ASCII only
          i_ += 4;
        } else out += e;
        ++i_;
      } else {
        out += s_[i_++];
      }
    }
    expect('"');
    return out;
  }
  Json value() {
    Json v;
    const char c = peek();
    if (c == '{') {
      v.kind = Json::Kind::kObject;
      ++i_;
      if (peek() == '}') { ++i_; return v; }
      while (true) {
        std::string k = string();
        expect(':');
        v.members.emplace_back(std::move(k), value());
        if (peek() == ',') { ++i_; continue; }
        expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.kind = Json::Kind::kArray;
      ++i_;
      if (peek() == ']') { ++i_; return v; }
      while (true) {
        v.items.push_back(value());
        if (peek() == ',') { ++i_; continue; }
        expect(']');
        return v;
      }
    }
    if (c == '"') {
      v.kind = Json::Kind::kString;
      v.text = string();
      return v;
    }
    const std::size_t start = i_;
    while (i_ < s_.size() && std::string(",]} \n\r\t").find(s_[i_]) == std::string::npos) ++i_;
    v.text = s_.substr(start, i_ - start);
    if (v.text.empty()) fail("empty value");
    v.kind = (v.text == "true" || v.text == "false") ? Json::Kind::kBool
             : v.text == "null"                      ? Json::Kind::kNull
                                                     : Json::Kind::kNumber;
    return v;
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace lion::test
