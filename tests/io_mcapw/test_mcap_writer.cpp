// McapWriter: files of every compression read back by McapReader (messages, statistics,
// CRCs, indexes); byte identity with the MCAP conformance files (../shared) for the layout
// the writer shares with them; every record's fields parsed from the written bytes; cut
// files recovered up to the cut; I/O and usage errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <set>
#include <sstream>

#include "common/run_command.h"
#include "common/shared_data.h"
#include "lion/io/mcap_reader.h"
#include "lion/io/mcap_writer.h"
#include "mcap_chunk.h"
#include "mcap_conformance_gen.h"  // tests/io
#include "mcap_records.h"          // src/io
#include "mcap_test_util.h"        // tests/io

namespace lion {
namespace {

namespace fs = std::filesystem;
using test::Bytes;
using Compression = McapWriterOptions::Compression;

std::string tempPath(const std::string& name) {
  static const test::McapTempDir dir("lion_mcapw_test_");
  return dir.path(name);
}

struct Sent {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;
  Bytes data;
};

std::string describe(Compression c) {
  return c == Compression::kZstd ? "zstd" : c == Compression::kLz4 ? "lz4" : "none";
}

/// Three schemas, four channels (one schemaless, one never written to), `n` messages of
/// 0..299 bytes interleaved over three channels; log times mostly rising, some going back.
struct Sample {
  std::vector<Sent> sent;
  std::map<std::uint16_t, std::uint64_t> per_channel;
  std::uint64_t start = ~0ull, end = 0;
};

Sample writeSample(McapWriter& w, std::size_t n) {
  const std::uint16_t imu = w.addSchema("sensor_msgs/msg/Imu", "ros2msg", "float64 x\nfloat64 y");
  const std::uint16_t pc = w.addSchema("sensor_msgs/msg/PointCloud2", "ros2msg", std::string("a\0b", 3));
  const std::uint16_t unused = w.addSchema("std_msgs/msg/Empty", "ros2msg", "");
  EXPECT_EQ(imu, 1);
  EXPECT_EQ(pc, 2);
  EXPECT_EQ(unused, 3);
  const std::uint16_t ch[3] = {w.addChannel(imu, "/imu", "cdr", {{"offered_qos_profiles", "- history: 3"}}),
                               w.addChannel(pc, "/points", "cdr", {{"a", "1"}, {"b", "2"}}),
                               w.addChannel(0, "/raw", "json")};
  const std::uint16_t idle = w.addChannel(unused, "/idle", "cdr");
  EXPECT_EQ(ch[0], 1);
  EXPECT_EQ(ch[2], 3);
  EXPECT_EQ(idle, 4);
  Sample s;
  for (std::size_t i = 0; i < n; ++i) {
    Sent m;
    m.channel_id = ch[(i * 7 / 3) % 3];
    m.sequence = static_cast<std::uint32_t>(i);
    m.log_time = 1'000'000'000ull + 1000 * i - (i % 11 == 5 ? 2500 : 0);
    m.publish_time = m.log_time - 17;
    m.data.resize((i * 37) % 300);
    for (std::size_t k = 0; k < m.data.size(); ++k) m.data[k] = static_cast<std::uint8_t>((k / 4) ^ (i & 3));
    w.write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
    ++s.per_channel[m.channel_id];
    s.start = std::min(s.start, m.log_time);
    s.end = std::max(s.end, m.log_time);
    s.sent.push_back(std::move(m));
  }
  return s;
}

struct ReadBack {
  std::vector<McapMessage> messages;
  McapReadReport report;
  std::map<std::uint16_t, McapSchema> schemas;
  std::map<std::uint16_t, McapChannel> channels;
};

ReadBack readAll(const std::string& path) {
  McapReader r(path);
  ReadBack b;
  McapMessage m;
  while (r.next(m)) b.messages.push_back(m);
  b.report = r.report();
  b.schemas = r.schemas();
  b.channels = r.channels();
  for (McapMessage& msg : b.messages) msg.channel = nullptr, msg.schema = nullptr;  // the reader is gone
  return b;
}

void expectMessages(const std::vector<McapMessage>& got, const std::vector<Sent>& want, std::size_t n,
                    const std::string& what) {
  ASSERT_GE(want.size(), n) << what;
  ASSERT_EQ(got.size(), n) << what;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(got[i].channel_id, want[i].channel_id) << what << " #" << i;
    ASSERT_EQ(got[i].sequence, want[i].sequence) << what << " #" << i;
    ASSERT_EQ(got[i].log_time, want[i].log_time) << what << " #" << i;
    ASSERT_EQ(got[i].publish_time, want[i].publish_time) << what << " #" << i;
    ASSERT_EQ(got[i].data, want[i].data) << what << " #" << i;
  }
}

const Compression kAll[] = {Compression::kNone, Compression::kZstd, Compression::kLz4};

// ---- read back by McapReader ------------------------------------------------------------

TEST(McapWriter, EveryCompressionReadsBackWithSummaryAndCrcs) {
  for (Compression c : kAll) {
    const std::string what = describe(c);
    const std::string path = tempPath("roundtrip_" + what + ".mcap");
    McapWriterOptions o;
    o.compression = c;
    o.chunk_size = 8 * 1024;
    Sample s;
    {
      McapWriter w(path, o);
      s = writeSample(w, 1500);
      w.close();
    }
    const ReadBack b = readAll(path);
    expectMessages(b.messages, s.sent, s.sent.size(), what);
    const McapReadReport& r = b.report;
    EXPECT_EQ(r.profile, "ros2") << what;
    EXPECT_EQ(r.library, "lion") << what;
    EXPECT_TRUE(r.has_summary) << what;
    ASSERT_TRUE(r.has_statistics) << what;
    EXPECT_FALSE(r.truncated) << what << ": " << r.truncation;
    EXPECT_TRUE(r.warnings.empty()) << what << ": " << (r.warnings.empty() ? "" : r.warnings.front());
    EXPECT_EQ(r.unknown_records, 0u) << what;
    EXPECT_GT(r.chunks, 20u) << what << ": the sample spans many chunks";
    EXPECT_EQ(r.chunk_indexes, r.chunks) << what;
    EXPECT_EQ(r.chunk_crcs_checked, r.chunks) << what;
    EXPECT_TRUE(r.data_crc_checked) << what;
    EXPECT_TRUE(r.summary_crc_checked) << what;
    const McapStatistics& st = r.statistics;
    EXPECT_EQ(st.message_count, s.sent.size()) << what;
    EXPECT_EQ(st.schema_count, 3u) << what;
    EXPECT_EQ(st.channel_count, 4u) << what;
    EXPECT_EQ(st.attachment_count, 0u) << what;
    EXPECT_EQ(st.metadata_count, 0u) << what;
    EXPECT_EQ(st.chunk_count, r.chunks) << what;
    EXPECT_EQ(st.message_start_time, s.start) << what;
    EXPECT_EQ(st.message_end_time, s.end) << what;
    EXPECT_EQ(st.channel_message_counts, s.per_channel) << what;
    // the summary's schemas and channels, the unused ones too
    ASSERT_EQ(b.schemas.size(), 3u) << what;
    EXPECT_EQ(b.schemas.at(2).name, "sensor_msgs/msg/PointCloud2") << what;
    EXPECT_EQ(b.schemas.at(2).data, (std::vector<std::uint8_t>{'a', 0, 'b'})) << what;
    EXPECT_TRUE(b.schemas.at(3).data.empty()) << what;
    ASSERT_EQ(b.channels.size(), 4u) << what;
    EXPECT_EQ(b.channels.at(1).metadata.at("offered_qos_profiles"), "- history: 3") << what;
    EXPECT_EQ(b.channels.at(2).metadata.size(), 2u) << what;
    EXPECT_EQ(b.channels.at(3).schema_id, 0u) << what;
    EXPECT_EQ(b.channels.at(4).topic, "/idle") << what;
  }
  // the sample's bytes repeat: the compressed files are smaller
  const auto size = [](const char* c) { return fs::file_size(tempPath(std::string("roundtrip_") + c + ".mcap")); };
  EXPECT_LT(size("zstd"), size("none") / 2);
  EXPECT_LT(size("lz4"), size("none") * 3 / 4);
}

TEST(McapWriter, EmptyFileAndOneMessagePerChunk) {
  const std::string empty = tempPath("empty.mcap");
  { McapWriter w(empty); }  // closed by the destructor
  ReadBack b = readAll(empty);
  EXPECT_TRUE(b.messages.empty());
  EXPECT_TRUE(b.report.has_summary);
  EXPECT_TRUE(b.report.summary_crc_checked);
  EXPECT_TRUE(b.report.data_crc_checked);
  EXPECT_EQ(b.report.statistics.chunk_count, 0u);
  EXPECT_EQ(b.report.chunks, 0u);

  const std::string tiny = tempPath("tiny_chunks.mcap");
  McapWriterOptions o;
  o.chunk_size = 0;  // every message closes its chunk
  Sample s;
  {
    McapWriter w(tiny, o);
    s = writeSample(w, 40);
  }
  b = readAll(tiny);
  expectMessages(b.messages, s.sent, s.sent.size(), "chunk_size 0");
  EXPECT_EQ(b.report.chunks, 40u);
  EXPECT_EQ(b.report.chunk_indexes, 40u);
  EXPECT_EQ(b.report.statistics.chunk_count, 40u);
}

// ---- byte identity with the conformance files --------------------------------------------

const std::string kConformance = std::string(LION_SHARED_DIR) + "/data/mcap_conformance/data";

test::Json loadJson(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return test::JsonParser(ss.str()).parse();
}

/// The sha256 the conformance file has: its git-lfs pointer's oid, or of its content.
std::string conformanceSha(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  if (std::getline(f, line) && line.rfind("version https://git-lfs", 0) == 0) {
    while (std::getline(f, line)) {
      if (line.rfind("oid sha256:", 0) == 0) return line.substr(11);
    }
    return "";
  }
  const test::CommandResult r = test::runCommand("sha256sum '" + path + "'");
  return r.out.substr(0, 64);
}

std::string sha256(const std::string& path) {
  const test::CommandResult r = test::runCommand("sha256sum '" + path + "'");
  return r.status == 0 ? r.out.substr(0, 64) : "sha256sum failed: " + r.out;
}

// The conformance variants with chunks, message indexes, chunk indexes, statistics, summary
// offsets and the schemas and channels repeated in the summary ("ch-chx-mx-rch-rsh-st-sum";
// NoData has no chunk, so its match is "st-sum") are the layout this writer writes: with the
// JSON's records written through McapWriter (profile and library "", no compression, one
// chunk) the file is the conformance file byte for byte: its sha256 is the official file's,
// and it equals what the generator port (tests/io/mcap_conformance_gen.h) builds.
TEST(McapWriterConformance, ByteIdenticalToTheMatchingVariants) {
  LION_REQUIRE_SHARED_FILE(kConformance);
  for (const char* name : {"OneMessage/OneMessage-ch-chx-mx-rch-rsh-st-sum",
                           "TenMessages/TenMessages-ch-chx-mx-rch-rsh-st-sum",
                           "OneSchemalessMessage/OneSchemalessMessage-ch-chx-mx-rch-st-sum", "NoData/NoData-st-sum"}) {
    const std::string base = kConformance + "/" + name;
    std::set<std::string> features;
    const auto records = test::conformanceRecords(loadJson(base + ".json"), features);
    const std::string path = tempPath("conformance.mcap");
    McapWriterOptions o;
    o.profile = "";
    o.library = "";
    o.compression = Compression::kNone;
    {
      McapWriter w(path, o);
      for (const test::ConfRecord& r : records) {
        if (r.type == test::ConfRecord::Type::kSchema) {
          const std::string data(r.schema.data.begin(), r.schema.data.end());
          ASSERT_EQ(w.addSchema(r.schema.name, r.schema.encoding, data), r.schema.id) << name;
        } else if (r.type == test::ConfRecord::Type::kChannel) {
          const std::map<std::string, std::string> meta(r.channel.metadata.begin(), r.channel.metadata.end());
          ASSERT_EQ(w.addChannel(r.channel.schema_id, r.channel.topic, r.channel.encoding, meta), r.channel.id) << name;
        } else {
          const test::WrittenMessage& m = r.message;
          w.write(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
        }
      }
      w.close();
    }
    const Bytes ours = test::readFile(path);
    const Bytes generated = test::conformanceFile(features, records);
    EXPECT_EQ(ours, generated) << name << ": differs from the conformance generator's file";
    EXPECT_EQ(sha256(path), conformanceSha(base + ".mcap")) << name << ": not the official conformance file";
  }
}

// ---- every record's fields, parsed from the written bytes --------------------------------

struct Record {
  std::uint8_t op = 0;
  std::uint64_t offset = 0;
  const std::uint8_t* content = nullptr;
  std::size_t size = 0;
};

/// The top-level records between the magics (checked).
std::vector<Record> topRecords(const Bytes& f) {
  std::vector<Record> out;
  EXPECT_GE(f.size(), 16u);
  EXPECT_TRUE(std::equal(detail::kMcapMagic, detail::kMcapMagic + 8, f.begin()));
  EXPECT_TRUE(std::equal(detail::kMcapMagic, detail::kMcapMagic + 8, f.end() - 8));
  std::size_t pos = 8;
  while (pos + 8 < f.size()) {
    detail::McapCursor c(f.data() + pos, f.size() - 8 - pos);
    Record r;
    r.offset = pos;
    r.op = c.u8("opcode");
    r.size = c.u64("length");
    r.content = c.take(r.size, "content");
    out.push_back(r);
    pos += detail::kMcapRecordPrefix + r.size;
  }
  EXPECT_EQ(pos, f.size() - 8);
  return out;
}

std::uint64_t le64(const std::uint8_t* p) {
  detail::McapCursor c(p, 8);
  return c.u64("u64");
}

// A zstd file of several chunks, walked record by record: Header; then per chunk a Chunk
// (times, sizes, CRC of the decompressed records) followed by one Message Index per channel
// in it whose entries point at that channel's Message records; each Schema and Channel once
// in the data section, before the first message that uses it; Data End with the CRC of all
// bytes before it; the summary: Schemas, Channels, Statistics, one Chunk Index per chunk
// (pointing at its chunk and Message Indexes); Summary Offsets pointing at each group; the
// Footer with the summary CRC.
TEST(McapWriterLayout, EveryRecordsFieldsMatchWhatWasWritten) {
  const std::string path = tempPath("layout.mcap");
  McapWriterOptions o;
  o.compression = Compression::kZstd;
  o.chunk_size = 2000;
  o.profile = "ros2";
  o.library = "lion-test";
  Sample s;
  {
    McapWriter w(path, o);
    s = writeSample(w, 120);
    w.close();
  }
  const Bytes f = test::readFile(path);
  const std::vector<Record> recs = topRecords(f);
  ASSERT_GT(recs.size(), 5u);
  ASSERT_EQ(recs[0].op, detail::kOpHeader);
  std::string profile, library;
  detail::parseMcapHeader(recs[0].content, recs[0].size, profile, library);
  EXPECT_EQ(profile, "ros2");
  EXPECT_EQ(library, "lion-test");

  std::size_t i = 1, next_message = 0;
  std::set<std::uint16_t> schemas_seen, channels_seen;
  struct ChunkSeen {
    std::uint64_t offset, length, start, end, compressed, uncompressed, index_length;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  std::vector<ChunkSeen> chunks;
  for (; i < recs.size() && recs[i].op == detail::kOpChunk; ++i) {
    const Record& cr = recs[i];
    const detail::McapChunkHeader h = detail::parseMcapChunkHeader(cr.content, cr.size);
    EXPECT_EQ(h.compression, "zstd");
    ASSERT_EQ(h.records_pos + h.records_size, cr.size);
    const auto raw = detail::decompressMcapChunk(h.compression, h.records, h.records_size, h.uncompressed_size, false);
    EXPECT_EQ(raw.size(), h.uncompressed_size);
    EXPECT_EQ(detail::crc32Update(0, raw.data(), raw.size()), h.uncompressed_crc);
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> want_index;
    std::uint64_t lo = ~0ull, hi = 0;
    for (std::size_t pos = 0; pos < raw.size();) {
      detail::McapCursor c(raw.data() + pos, raw.size() - pos);
      const std::uint8_t op = c.u8("opcode");
      const std::uint64_t len = c.u64("length");
      const std::uint8_t* body = c.take(len, "content");
      if (op == detail::kOpSchema) {
        const McapSchema sc = detail::parseMcapSchema(body, len);
        EXPECT_TRUE(schemas_seen.insert(sc.id).second) << "schema " << sc.id << " written twice";
      } else if (op == detail::kOpChannel) {
        const McapChannel ch = detail::parseMcapChannel(body, len);
        EXPECT_TRUE(channels_seen.insert(ch.id).second) << "channel " << ch.id << " written twice";
        if (ch.schema_id != 0) {
          EXPECT_TRUE(schemas_seen.count(ch.schema_id)) << "channel " << ch.id << " before its schema";
        }
      } else {
        ASSERT_EQ(op, detail::kOpMessage);
        const McapMessage m = detail::parseMcapMessage(body, len);
        ASSERT_LT(next_message, s.sent.size());
        const Sent& want = s.sent[next_message++];
        EXPECT_EQ(m.channel_id, want.channel_id);
        EXPECT_EQ(m.sequence, want.sequence);
        EXPECT_EQ(m.log_time, want.log_time);
        EXPECT_EQ(m.publish_time, want.publish_time);
        EXPECT_EQ(m.data, want.data);
        EXPECT_TRUE(channels_seen.count(m.channel_id)) << "message before its channel";
        want_index[m.channel_id].emplace_back(m.log_time, pos);
        lo = std::min(lo, m.log_time);
        hi = std::max(hi, m.log_time);
      }
      pos += detail::kMcapRecordPrefix + len;
    }
    EXPECT_EQ(h.message_start_time, lo);
    EXPECT_EQ(h.message_end_time, hi);
    ChunkSeen seen{cr.offset, detail::kMcapRecordPrefix + cr.size, lo, hi, h.records_size, h.uncompressed_size, 0, {}};
    // its Message Index records, one per channel in the chunk, in channel id order
    std::uint16_t last_id = 0;
    for (; i + 1 < recs.size() && recs[i + 1].op == detail::kOpMessageIndex; ++i) {
      const Record& mr = recs[i + 1];
      detail::McapCursor c(mr.content, mr.size);
      const std::uint16_t id = c.u16("channel_id");
      EXPECT_GT(id, last_id);
      last_id = id;
      const std::uint32_t n = c.u32("records");
      ASSERT_EQ(n % 16, 0u);
      std::vector<std::pair<std::uint64_t, std::uint64_t>> entries;
      for (std::uint32_t k = 0; k < n / 16; ++k) {
        const std::uint64_t t = c.u64("log_time");
        entries.emplace_back(t, c.u64("offset"));
      }
      EXPECT_EQ(c.left(), 0u);
      EXPECT_EQ(entries, want_index[id]) << "channel " << id;
      seen.index_offsets[id] = mr.offset;
      seen.index_length += detail::kMcapRecordPrefix + mr.size;
    }
    EXPECT_EQ(seen.index_offsets.size(), want_index.size());
    chunks.push_back(seen);
  }
  EXPECT_EQ(next_message, s.sent.size());
  EXPECT_GT(chunks.size(), 5u);
  EXPECT_EQ(schemas_seen, (std::set<std::uint16_t>{1, 2}));  // schema 3 and channel 4 carry no message
  EXPECT_EQ(channels_seen, (std::set<std::uint16_t>{1, 2, 3}));

  ASSERT_LT(i, recs.size());
  ASSERT_EQ(recs[i].op, detail::kOpDataEnd);
  EXPECT_EQ(detail::parseMcapDataEnd(recs[i].content, recs[i].size), detail::crc32Update(0, f.data(), recs[i].offset));
  const std::uint64_t summary_start = recs[i].offset + detail::kMcapRecordPrefix + recs[i].size;
  ++i;
  // the summary: groups in order, each group's extent recorded
  std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> groups;
  std::size_t chunk_index_no = 0;
  for (; i < recs.size() && recs[i].op != detail::kOpSummaryOffset; ++i) {
    const Record& r = recs[i];
    auto& g = groups[r.op];
    if (g.second == 0) g.first = r.offset;
    g.second += detail::kMcapRecordPrefix + r.size;
    if (r.op == detail::kOpSchema) {
      const McapSchema sc = detail::parseMcapSchema(r.content, r.size);
      EXPECT_EQ(sc.encoding, "ros2msg");
    } else if (r.op == detail::kOpChannel) {
      EXPECT_FALSE(detail::parseMcapChannel(r.content, r.size).topic.empty());
    } else if (r.op == detail::kOpStatistics) {
      const McapStatistics st = detail::parseMcapStatistics(r.content, r.size);
      EXPECT_EQ(st.message_count, s.sent.size());
      EXPECT_EQ(st.chunk_count, chunks.size());
      EXPECT_EQ(st.channel_message_counts, s.per_channel);
      EXPECT_EQ(st.message_start_time, s.start);
      EXPECT_EQ(st.message_end_time, s.end);
    } else {
      ASSERT_EQ(r.op, detail::kOpChunkIndex);
      ASSERT_LT(chunk_index_no, chunks.size());
      const ChunkSeen& want = chunks[chunk_index_no++];
      detail::McapCursor c(r.content, r.size);
      EXPECT_EQ(c.u64("message_start_time"), want.start);
      EXPECT_EQ(c.u64("message_end_time"), want.end);
      EXPECT_EQ(c.u64("chunk_start_offset"), want.offset);
      EXPECT_EQ(c.u64("chunk_length"), want.length);
      const std::uint32_t n = c.u32("message_index_offsets");
      std::map<std::uint16_t, std::uint64_t> offsets;
      for (std::uint32_t k = 0; k < n / 10; ++k) {
        const std::uint16_t id = c.u16("id");
        offsets[id] = c.u64("offset");
      }
      EXPECT_EQ(offsets, want.index_offsets);
      EXPECT_EQ(c.u64("message_index_length"), want.index_length);
      EXPECT_EQ(c.str("compression"), "zstd");
      EXPECT_EQ(c.u64("compressed_size"), want.compressed);
      EXPECT_EQ(c.u64("uncompressed_size"), want.uncompressed);
      EXPECT_EQ(c.left(), 0u);
    }
  }
  EXPECT_EQ(chunk_index_no, chunks.size());
  EXPECT_EQ(groups[detail::kOpSchema].second > 0 && groups[detail::kOpChannel].second > 0, true);
  ASSERT_EQ(groups.size(), 4u);
  const std::uint64_t summary_offset_start = recs[i].offset;
  std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> offsets;
  for (; i < recs.size() && recs[i].op == detail::kOpSummaryOffset; ++i) {
    detail::McapCursor c(recs[i].content, recs[i].size);
    const std::uint8_t op = c.u8("group_opcode");
    const std::uint64_t start = c.u64("group_start");
    offsets[op] = {start, c.u64("group_length")};
  }
  EXPECT_EQ(offsets, groups);
  ASSERT_EQ(i + 1, recs.size());
  ASSERT_EQ(recs[i].op, detail::kOpFooter);
  const detail::McapFooter footer = detail::parseMcapFooter(recs[i].content, recs[i].size);
  EXPECT_EQ(recs[i].size, detail::kMcapFooterContent);
  EXPECT_EQ(footer.summary_start, summary_start);
  EXPECT_EQ(footer.summary_offset_start, summary_offset_start);
  const std::uint64_t crc_end = recs[i].offset + detail::kMcapRecordPrefix + 16;
  EXPECT_EQ(footer.summary_crc, detail::crc32Update(0, f.data() + summary_start, crc_end - summary_start));
}

// ---- cut files --------------------------------------------------------------------------

/// For each message, the file offset from which all of it is in the file: its record's end
/// inside an uncompressed chunk, the chunk's end for a compressed one.
std::vector<std::uint64_t> completeAt(const Bytes& f) {
  std::vector<std::uint64_t> out;
  for (const Record& r : topRecords(f)) {
    if (r.op != detail::kOpChunk) continue;
    const detail::McapChunkHeader h = detail::parseMcapChunkHeader(r.content, r.size);
    const auto raw = detail::decompressMcapChunk(h.compression, h.records, h.records_size, h.uncompressed_size, false);
    const std::uint64_t records_at = r.offset + detail::kMcapRecordPrefix + h.records_pos;
    const std::uint64_t chunk_end = r.offset + detail::kMcapRecordPrefix + r.size;
    for (std::size_t pos = 0; pos < raw.size();) {
      const std::uint64_t len = le64(raw.data() + pos + 1);
      const std::uint64_t end = pos + detail::kMcapRecordPrefix + len;
      if (raw[pos] == detail::kOpMessage) out.push_back(h.compression.empty() ? records_at + end : chunk_end);
      pos = end;
    }
  }
  return out;
}

// A file cut at many byte counts (inside the header, chunks, message indexes, the summary,
// the footer) reads without an error: a prefix of the messages written, at least every
// message wholly before the cut, and `truncated` reported for a cut before Data End.
TEST(McapWriterTruncation, CutFilesYieldEveryCompleteMessageBeforeTheCut) {
  for (Compression c : kAll) {
    const std::string what = describe(c);
    const std::string path = tempPath("full_" + what + ".mcap");
    McapWriterOptions o;
    o.compression = c;
    o.chunk_size = 3000;
    Sample s;
    {
      McapWriter w(path, o);
      s = writeSample(w, 200);
    }
    const Bytes f = test::readFile(path);
    const std::vector<std::uint64_t> complete = completeAt(f);
    ASSERT_EQ(complete.size(), s.sent.size()) << what;
    std::uint64_t data_end = 0;
    for (const Record& r : topRecords(f)) {
      if (r.op == detail::kOpDataEnd) data_end = r.offset;
    }
    ASSERT_GT(data_end, 0u);
    const std::string cut_path = tempPath("cut.mcap");
    std::size_t cuts = 0;
    for (std::size_t cut = 9; cut < f.size(); cut += 1 + (cut * 7) % 211) {
      test::writeFile(cut_path, Bytes(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(cut)));
      const std::string at = what + ", cut at " + std::to_string(cut) + " of " + std::to_string(f.size());
      ReadBack b;
      try {
        b = readAll(cut_path);
      } catch (const std::exception& e) {
        ADD_FAILURE() << at << ": " << e.what();
        continue;
      }
      std::size_t whole = 0;
      while (whole < complete.size() && complete[whole] <= cut) ++whole;
      EXPECT_GE(b.messages.size(), whole) << at;
      expectMessages(b.messages, s.sent, std::min(b.messages.size(), s.sent.size()), at);
      if (cut <= data_end) {
        EXPECT_TRUE(b.report.truncated) << at;
      }
      ++cuts;
    }
    EXPECT_GT(cuts, 50u) << what;
  }
}

// ---- errors -----------------------------------------------------------------------------

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const McapError& e) {
    return e.what();
  }
  return "(no McapError)";
}

TEST(McapWriterErrors, UnwritablePathsNameTheFile) {
  const std::string missing_dir = tempPath("no_such_dir") + "/out.mcap";
  std::string e = errorOf([&] { McapWriter w(missing_dir); });
  EXPECT_NE(e.find(missing_dir), std::string::npos) << e;
  EXPECT_NE(e.find("cannot create"), std::string::npos) << e;
  const std::string dir = tempPath("a_directory");
  fs::create_directories(dir);
  e = errorOf([&] { McapWriter w(dir); });
  EXPECT_NE(e.find(dir), std::string::npos) << e;
}

// /dev/full accepts the open and fails every write (ENOSPC): close() of a small file throws
// naming it; a chunk larger than the output buffer throws from write(); the destructor after
// a failed write logs and does not throw.
TEST(McapWriterErrors, FullDeviceThrowsNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  const std::uint8_t small[4] = {1, 2, 3, 4};
  std::string e = errorOf([&] {
    McapWriter w("/dev/full");
    const std::uint16_t ch = w.addChannel(0, "/raw", "json");
    w.write(ch, 0, 1, 1, small, sizeof small);
    w.close();
  });
  EXPECT_NE(e.find("/dev/full"), std::string::npos) << e;
  EXPECT_NE(e.find("No space left"), std::string::npos) << e;

  const std::vector<std::uint8_t> big(3 << 20, 7);
  McapWriterOptions o;
  o.compression = Compression::kNone;
  o.chunk_size = 1 << 20;
  auto w = std::make_unique<McapWriter>("/dev/full", o);
  const std::uint16_t ch = w->addChannel(0, "/raw", "json");
  e = errorOf([&] { w->write(ch, 0, 1, 1, big.data(), big.size()); });
  EXPECT_NE(e.find("/dev/full"), std::string::npos) << e;
  e = errorOf([&] { w->write(ch, 1, 2, 2, small, sizeof small); });
  EXPECT_NE(e.find("/dev/full"), std::string::npos) << e;
  EXPECT_NO_THROW(w.reset());
}

TEST(McapWriterErrors, UnknownIdsAndUseAfterClose) {
  const std::string path = tempPath("usage.mcap");
  McapWriter w(path);
  const std::uint8_t b[1] = {0};
  EXPECT_NE(errorOf([&] { w.write(1, 0, 0, 0, b, 1); }).find("channel id 1"), std::string::npos);
  const std::uint16_t s = w.addSchema("S", "ros2msg", "x");
  EXPECT_NE(errorOf([&] { w.addChannel(static_cast<std::uint16_t>(s + 1), "/t", "cdr"); }).find("schema id 2"),
            std::string::npos);
  const std::uint16_t ch = w.addChannel(s, "/t", "cdr");
  EXPECT_NE(errorOf([&] { w.write(0, 0, 0, 0, b, 1); }).find("channel id 0"), std::string::npos);
  EXPECT_NE(errorOf([&] { w.write(static_cast<std::uint16_t>(ch + 1), 0, 0, 0, b, 1); }).find(path), std::string::npos);
  w.write(ch, 0, 5, 5, b, 1);
  w.close();
  EXPECT_NO_THROW(w.close());  // a second close does nothing
  EXPECT_NE(errorOf([&] { w.write(ch, 1, 6, 6, b, 1); }).find("after close"), std::string::npos);
  const ReadBack r = readAll(path);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].log_time, 5u);
  EXPECT_TRUE(r.report.summary_crc_checked);
}

}  // namespace
}  // namespace lion
