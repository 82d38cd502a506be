// McapReader: the conformance files' messages (../shared/data/mcap_conformance), files of
// every layout written by the test writer (chunked or not, "", zstd, lz4, with or without
// summary, CRCs, padding, unknown records), and bad input: cut files at every byte, flipped
// bytes, unknown compression, empty file, wrong magic.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>
#include <memory>
#include <sstream>

#include "common/run_command.h"
#include "common/shared_data.h"
#include "io_test_util.h"
#include "lion/io/mcap_reader.h"
#include "lion/io/mcap_writer.h"
#include "lion/io/recording.h"
#include "mcap_conformance_gen.h"
#include "mcap_test_util.h"

namespace lion {
namespace {

using test::Bytes;
using test::McapTestWriter;
using test::McapWriteOptions;
namespace fs = std::filesystem;

/// A file name in the tests' per-process directory (mcap_test_util.h).
std::string tempPath(const std::string& name) {
  static const test::McapTempDir dir("lion_mcap_test_");
  return dir.path(name);
}

struct Got {
  std::shared_ptr<McapReader> reader;  ///< the messages' channel and schema pointers point into it
  std::vector<McapMessage> messages;
  McapReadReport report;
};

Got readAll(const std::string& path) {
  Got g;
  g.reader = std::make_shared<McapReader>(path);
  McapMessage m;
  while (g.reader->next(m)) g.messages.push_back(m);
  g.report = g.reader->report();
  return g;
}

/// Ten messages on a schema'd channel and a schemaless one, with metadata and an attachment.
McapTestWriter sample(const McapWriteOptions& o) {
  McapTestWriter w(o);
  w.schema(1, "sensor_msgs/msg/Imu", "ros2msg", Bytes{'d', 'e', 'f'});
  w.channel(1, 1, "/imu", "cdr", {{"offered_qos_profiles", "x"}});
  w.channel(2, 0, "/raw", "json");
  for (std::uint32_t i = 0; i < 10; ++i) {
    Bytes data(5 + i * 7);
    for (std::size_t k = 0; k < data.size(); ++k) data[k] = static_cast<std::uint8_t>(i * 31 + k);
    w.message(static_cast<std::uint16_t>(1 + i % 2), i, 1000 + 10 * i, 999 + 10 * i, data);
    if (i == 4) w.metadata("calib", {{"a", "1"}});
  }
  w.attachment("notes.txt", "text/plain", Bytes{'h', 'i'});
  return w;
}

void expectSame(const std::vector<McapMessage>& got, const std::vector<test::WrittenMessage>& want, std::size_t n,
                const std::string& what) {
  ASSERT_EQ(got.size(), n) << what;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(got[i].channel_id, want[i].channel_id) << what << " #" << i;
    EXPECT_EQ(got[i].sequence, want[i].sequence) << what << " #" << i;
    EXPECT_EQ(got[i].log_time, want[i].log_time) << what << " #" << i;
    EXPECT_EQ(got[i].publish_time, want[i].publish_time) << what << " #" << i;
    EXPECT_EQ(got[i].data, want[i].data) << what << " #" << i;
  }
}

std::vector<McapWriteOptions> allLayouts() {
  std::vector<McapWriteOptions> v;
  for (const char* comp : {"-", "", "zstd", "lz4"}) {
    for (bool summary : {true, false}) {
      for (bool crcs : {true, false}) {
        for (std::size_t pad : {std::size_t{0}, std::size_t{5}}) {
          McapWriteOptions o;
          o.chunked = std::string(comp) != "-";
          o.compression = o.chunked ? comp : "";
          o.summary = summary;
          o.crcs = crcs;
          o.padding = pad;
          o.unknown_records = pad != 0;
          v.push_back(o);
        }
      }
    }
  }
  return v;
}

std::string describe(const McapWriteOptions& o) {
  std::ostringstream s;
  s << (o.chunked ? "chunked '" + o.compression + "'" : "unchunked") << (o.summary ? " summary" : " no-summary")
    << (o.crcs ? " crcs" : " no-crcs") << " pad=" << o.padding << (o.unknown_records ? " unknown-records" : "");
  return s.str();
}

TEST(McapReader, EveryLayoutYieldsEveryMessageInFileOrder) {
  for (const McapWriteOptions& o : allLayouts()) {
    McapTestWriter w = sample(o);
    const std::string path = tempPath("layout.mcap");
    test::writeFile(path, w.finish());
    const Got g = readAll(path);
    const std::string what = describe(o);
    expectSame(g.messages, w.messages(), 10, what);
    EXPECT_FALSE(g.report.truncated) << what << ": " << g.report.truncation;
    EXPECT_TRUE(g.report.warnings.empty()) << what << ": " << g.report.warnings.front();
    EXPECT_EQ(g.report.has_summary, true) << what;  // a footer is always there
    EXPECT_EQ(g.report.has_statistics, o.summary) << what;
    if (o.summary) {
      EXPECT_EQ(g.report.statistics.message_count, 10u) << what;
    }
    EXPECT_EQ(g.report.data_crc_checked, o.crcs) << what;
    EXPECT_EQ(g.report.summary_crc_checked, o.crcs) << what;
    EXPECT_EQ(g.report.chunk_crcs_checked, o.chunked && o.crcs ? 4u : 0u) << what;
    EXPECT_EQ(g.report.chunks, o.chunked ? 4u : 0u) << what;
    EXPECT_EQ(g.report.unknown_records, o.unknown_records ? (o.chunked ? 14u : 10u) : 0u) << what;
    EXPECT_EQ(g.report.profile, "ros2");
    ASSERT_EQ(g.report.metadata.size(), 1u) << what;
    EXPECT_EQ(g.report.metadata[0].name, "calib") << what;
    EXPECT_EQ(g.report.metadata[0].values, (std::map<std::string, std::string>{{"a", "1"}})) << what;
    ASSERT_EQ(g.report.attachments.size(), 1u) << what;
    EXPECT_EQ(g.report.attachments[0].name, "notes.txt");
    ASSERT_EQ(g.messages.size(), 10u);
    EXPECT_EQ(g.messages[0].channel->topic, "/imu");
    EXPECT_EQ(g.messages[0].channel->message_encoding, "cdr");
    EXPECT_EQ(g.messages[0].channel->metadata, (std::map<std::string, std::string>{{"offered_qos_profiles", "x"}}))
        << what;
    ASSERT_NE(g.messages[0].schema, nullptr);
    EXPECT_EQ(g.messages[0].schema->name, "sensor_msgs/msg/Imu");
    EXPECT_EQ(g.messages[0].schema->encoding, "ros2msg");
    EXPECT_EQ(g.messages[0].schema->data, (Bytes{'d', 'e', 'f'}));
    EXPECT_EQ(g.messages[1].channel->topic, "/raw");
    EXPECT_EQ(g.messages[1].schema, nullptr);  // schemaless
  }
}

// A file cut at every byte: no crash, no exception; the messages yielded are those whose
// bytes all lie before the cut (a compressed chunk cut in the middle: at least those of the
// complete chunks), in order; the cut is reported unless the file is whole.
TEST(McapReader, CutAtEveryByteYieldsEveryCompleteMessageThenReportsTruncation) {
  for (const char* comp : {"-", "", "zstd", "lz4"}) {
    McapWriteOptions o;
    o.chunked = std::string(comp) != "-";
    o.compression = o.chunked ? comp : "";
    McapTestWriter w = sample(o);
    const Bytes full = w.finish();
    const std::string what = describe(o);
    const std::string path = tempPath("cut.mcap");
    for (std::size_t cut = 8; cut <= full.size(); ++cut) {
      test::writeFile(path, Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(cut)));
      Got g;
      try {
        g = readAll(path);
      } catch (const McapError& e) {
        ADD_FAILURE() << what << ", cut at " << cut << ": " << e.what();
        continue;
      }
      std::size_t complete = 0;
      for (const auto& m : w.messages()) complete += m.complete_at <= cut ? 1 : 0;
      const bool exact = !o.chunked || o.compression.empty();
      if (exact) {
        ASSERT_EQ(g.messages.size(), complete) << what << ", cut at " << cut << ": " << g.report.truncation;
      } else {
        ASSERT_GE(g.messages.size(), complete) << what << ", cut at " << cut;
      }
      expectSame(g.messages, w.messages(), g.messages.size(), what + ", cut at " + std::to_string(cut));
      if (cut == full.size()) {
        EXPECT_FALSE(g.report.truncated) << what;
      } else {
        EXPECT_TRUE(g.report.truncated) << what << ", cut at " << cut;
        EXPECT_NE(g.report.truncation.find("the file ends"), std::string::npos) << g.report.truncation;
        if (cut >= w.dataEndOffset()) {
          EXPECT_EQ(g.messages.size(), 10u) << what << ", cut at " << cut;
        }
      }
    }
  }
}

TEST(McapReader, TruncationMessageSaysWhereAndWhat) {
  McapWriteOptions o;
  o.chunked = true;
  o.compression = "";
  McapTestWriter w = sample(o);
  const Bytes full = w.finish();
  const std::uint64_t second_chunk = w.chunkOffsets().at(1);
  const std::string path = tempPath("cut_chunk.mcap");
  test::writeFile(path, Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(second_chunk + 40)));
  const Got g = readAll(path);
  EXPECT_EQ(g.messages.size(), 3u);  // the first chunk's
  EXPECT_TRUE(g.report.truncated);
  EXPECT_NE(g.report.truncation.find("inside a Chunk record at byte offset " + std::to_string(second_chunk)),
            std::string::npos)
      << g.report.truncation;
}

/// The file with one byte xor-ed.
std::string flipped(const Bytes& b, std::size_t at, const std::string& name) {
  Bytes c = b;
  c.at(at) ^= 0x5A;
  const std::string path = tempPath(name);
  test::writeFile(path, c);
  return path;
}

/// The McapError's message of reading the whole file, or "" when it reads.
std::string errorOf(const std::string& path) {
  try {
    readAll(path);
  } catch (const McapError& e) {
    return e.what();
  }
  return "";
}

TEST(McapReader, FlippedByteInAChunkIsACrcErrorNamingFileAndOffset) {
  for (const char* comp : {"", "zstd", "lz4"}) {
    McapWriteOptions o;
    o.chunked = true;
    o.compression = comp;
    McapTestWriter w = sample(o);
    const Bytes full = w.finish();
    const std::uint64_t chunk = w.chunkOffsets().at(1);
    // a byte of the chunk's records (the last one: a Message record's data)
    const std::uint64_t at = w.chunkEnds().at(1) - 1;
    const std::string path = flipped(full, static_cast<std::size_t>(at), "flip_chunk.mcap");
    const std::string err = errorOf(path);
    SCOPED_TRACE(std::string("compression '") + comp + "': " + err);
    EXPECT_NE(err.find(path), std::string::npos);
    EXPECT_NE(err.find("Chunk record"), std::string::npos);
    EXPECT_NE(err.find("offset " + std::to_string(chunk)), std::string::npos);
    if (std::string(comp).empty()) {
      EXPECT_NE(err.find("CRC mismatch"), std::string::npos);
    }
  }
}

// Every byte of a file flipped in turn (with CRCs: none may go unnoticed; without: any
// outcome but a crash or another exception): the reader either reads the file or throws
// McapError naming it.
TEST(McapReader, EveryFlippedByteIsReadOrAMcapErrorNeverACrash) {
  for (bool crcs : {true, false}) {
    for (const char* comp : {"-", "", "zstd", "lz4"}) {
      McapWriteOptions o;
      o.chunked = std::string(comp) != "-";
      o.compression = o.chunked ? comp : "";
      o.crcs = crcs;
      const Bytes full = sample(o).finish();
      const std::string what = describe(o);
      std::size_t errors = 0;
      for (std::size_t at = 0; at < full.size(); ++at) {
        const std::string path = flipped(full, at, "flip_every.mcap");
        try {
          const Got g = readAll(path);
          // CRCs cover every byte but the Data End record's own and the footer's CRC field
          // and closing magic (a flip there breaks the footer: the file reads as cut)
          if (crcs && !g.report.truncated) {
            ADD_FAILURE() << what << ": flip at byte " << at << " of " << full.size() << " went unnoticed";
          }
        } catch (const McapError& e) {
          ++errors;
          EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        } catch (const std::exception& e) {
          ADD_FAILURE() << what << ": flip at byte " << at << ": not a McapError: " << e.what();
        }
      }
      if (crcs) {
        EXPECT_GT(errors, full.size() / 2) << what;
      }
    }
  }
}

TEST(McapReader, FlippedByteInUnchunkedDataIsADataSectionCrcError) {
  McapTestWriter w = sample({});
  const Bytes full = w.finish();
  const std::string path = flipped(full, static_cast<std::size_t>(w.messages()[3].complete_at - 1), "flip_data.mcap");
  McapReader r(path);
  McapMessage m;
  std::size_t n = 0;
  try {
    while (r.next(m)) ++n;
    FAIL() << "no error";
  } catch (const McapError& e) {
    const std::string err = e.what();
    EXPECT_NE(err.find(path), std::string::npos) << err;
    EXPECT_NE(err.find("data section CRC mismatch"), std::string::npos) << err;
    EXPECT_NE(err.find("offset " + std::to_string(w.dataEndOffset())), std::string::npos) << err;
  }
  EXPECT_EQ(n, 10u);  // the CRC covers the whole data section: it is checked at its end
}

TEST(McapReader, FlippedByteInSummaryIsASummaryCrcErrorAtOpen) {
  McapTestWriter w = sample({});
  const Bytes full = w.finish();
  const std::string path = flipped(full, static_cast<std::size_t>(w.dataEndOffset() + 20), "flip_summary.mcap");
  try {
    McapReader r(path);
    FAIL() << "no error";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("summary CRC mismatch"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(McapReader, UnknownCompressionIsAClearError) {
  McapWriteOptions o;
  o.chunked = true;
  o.compression = "brotli";
  McapTestWriter w = sample(o);
  const std::string path = tempPath("brotli.mcap");
  test::writeFile(path, w.finish());
  const std::string err = errorOf(path);
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_NE(err.find("unknown compression 'brotli'"), std::string::npos) << err;
  EXPECT_NE(err.find("offset " + std::to_string(w.chunkOffsets().at(0))), std::string::npos) << err;
}

TEST(McapReader, EmptyFileAndWrongMagicAndMissingFileAreClearErrors) {
  const std::string empty = tempPath("empty.mcap");
  test::writeFile(empty, {});
  const std::string e1 = errorOf(empty);
  EXPECT_NE(e1.find(empty), std::string::npos) << e1;
  EXPECT_NE(e1.find("empty file"), std::string::npos) << e1;

  Bytes b = sample({}).finish();
  b[4] = 'X';  // "MCXP"
  const std::string bad = tempPath("magic.mcap");
  test::writeFile(bad, b);
  const std::string e2 = errorOf(bad);
  EXPECT_NE(e2.find(bad), std::string::npos) << e2;
  EXPECT_NE(e2.find("not an MCAP file"), std::string::npos) << e2;

  const std::string shortf = tempPath("short.mcap");
  test::writeFile(shortf, Bytes{0x89, 'M', 'C'});
  EXPECT_NE(errorOf(shortf).find("not an MCAP file"), std::string::npos);

  const std::string missing = tempPath("no_such.mcap");
  EXPECT_NE(errorOf(missing).find("file not found"), std::string::npos);
}

TEST(McapReader, MessageOnAnUndefinedChannelIsAnError) {
  McapTestWriter w;
  w.message(7, 0, 1, 1, Bytes{1});
  const std::string path = tempPath("nochannel.mcap");
  test::writeFile(path, w.finish());
  EXPECT_NE(errorOf(path).find("channel id 7, which no Channel record defines"), std::string::npos) << errorOf(path);
}

// skipChunksWithout: chunks whose Chunk Index lists only other channels are stepped over
// unread; every message of the wanted channel still comes out, in order.
TEST(McapReader, ChunksWithoutAWantedChannelAreSkippedUnread) {
  const std::string path = tempPath("skip.mcap");
  McapWriterOptions o;
  o.chunk_size = 300;  // a few messages per chunk
  std::vector<std::pair<std::uint16_t, Bytes>> written;
  {
    McapWriter w(path, o);
    const std::uint16_t s = w.addSchema("std_msgs/msg/String", "ros2msg", "string data");
    const std::uint16_t a = w.addChannel(s, "/a", "cdr"), b = w.addChannel(s, "/b", "cdr");
    std::uint64_t t = 1000;
    const auto put = [&](std::uint16_t ch, int n) {
      for (int i = 0; i < n; ++i, ++t) {
        Bytes d(40, static_cast<std::uint8_t>(t));
        w.write(ch, static_cast<std::uint32_t>(t), t, t, d.data(), d.size());
        written.emplace_back(ch, d);
      }
    };
    put(a, 60);
    put(b, 30);  // chunks of /b alone
    put(a, 60);
    w.close();
  }
  const auto readChannel = [&](const std::set<std::uint16_t>& wanted, std::uint16_t channel, McapReadReport& report) {
    McapReader r(path);
    r.skipChunksWithout(wanted);
    std::vector<Bytes> got;
    McapMessage m;
    while (r.next(m)) {
      if (m.channel_id == channel) got.push_back(m.data);
    }
    report = r.report();
    return got;
  };
  std::vector<Bytes> want_b;
  for (const auto& [ch, d] : written) {
    if (ch == 2) want_b.push_back(d);
  }
  McapReadReport all, skipped;
  EXPECT_EQ(readChannel({}, 2, all), want_b);
  EXPECT_EQ(all.chunks_skipped, 0u);
  EXPECT_TRUE(all.data_crc_checked);
  EXPECT_EQ(readChannel({2}, 2, skipped), want_b);
  EXPECT_GT(skipped.chunks_skipped, all.chunks / 2) << "chunks read " << skipped.chunks << " of " << all.chunks;
  EXPECT_EQ(skipped.chunks + skipped.chunks_skipped, all.chunks);
  EXPECT_FALSE(skipped.data_crc_checked);  // the skipped chunks' bytes were not read
  EXPECT_TRUE(skipped.warnings.empty()) << skipped.warnings.front();
  // Through the RecordingReader: selecting /b yields exactly its messages.
  const auto rec = openRecording(path);
  std::size_t b_topic = rec->topics().size();
  for (std::size_t i = 0; i < rec->topics().size(); ++i) {
    if (rec->topics()[i].name == "/b") b_topic = i;
  }
  ASSERT_LT(b_topic, rec->topics().size());
  rec->selectTopics({b_topic});
  std::vector<Bytes> got;
  RecordedMessage m;
  while (rec->next(m)) {
    EXPECT_EQ(m.topic, b_topic);
    got.push_back(m.data);
  }
  EXPECT_EQ(got, want_b);
}

// ---- the conformance files ------------------------------------------------------------

const std::string kConformance = std::string(LION_SHARED_DIR) + "/data/mcap_conformance/data";

/// The Message records of a conformance .json, in order.
std::vector<test::WrittenMessage> expectedMessages(const std::string& json_path) {
  std::ifstream f(json_path);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  const test::Json root = test::JsonParser(text).parse();
  std::vector<test::WrittenMessage> out;
  for (const test::Json& rec : root.get("records")->items) {
    if (rec.get("type")->text != "Message") continue;
    test::WrittenMessage m;
    for (const test::Json& field : rec.get("fields")->items) {
      const std::string& name = field.items.at(0).text;
      const test::Json& v = field.items.at(1);
      if (name == "channel_id") m.channel_id = static_cast<std::uint16_t>(std::stoul(v.text));
      if (name == "sequence") m.sequence = static_cast<std::uint32_t>(std::stoul(v.text));
      if (name == "log_time") m.log_time = std::stoull(v.text);
      if (name == "publish_time") m.publish_time = std::stoull(v.text);
      if (name == "data") {
        for (const test::Json& b : v.items) m.data.push_back(static_cast<std::uint8_t>(std::stoul(b.text)));
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

/// A file holding the Schema, Channel and Message records of a conformance .json, in its
/// order, written by the test writer in layout `o`; the messages it wrote.
std::vector<test::WrittenMessage> rebuildFromJson(const std::string& json_path, const McapWriteOptions& o,
                                                  const std::string& out_path) {
  std::ifstream f(json_path);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  const test::Json root = test::JsonParser(text).parse();
  McapTestWriter w(o);
  for (const test::Json& rec : root.get("records")->items) {
    std::map<std::string, const test::Json*> fields;
    for (const test::Json& field : rec.get("fields")->items) fields[field.items.at(0).text] = &field.items.at(1);
    const auto num = [&](const char* k) { return std::stoull(fields.at(k)->text); };
    const auto bytes = [&](const char* k) {
      Bytes b;
      for (const test::Json& x : fields.at(k)->items) b.push_back(static_cast<std::uint8_t>(std::stoul(x.text)));
      return b;
    };
    const std::string& type = rec.get("type")->text;
    if (type == "DataEnd") break;  // the summary's copies follow
    if (type == "Schema") {
      w.schema(static_cast<std::uint16_t>(num("id")), fields.at("name")->text, fields.at("encoding")->text, bytes("data"));
    } else if (type == "Channel") {
      std::map<std::string, std::string> meta;
      for (const auto& [k, v] : fields.at("metadata")->members) meta[k] = v.text;
      w.channel(static_cast<std::uint16_t>(num("id")), static_cast<std::uint16_t>(num("schema_id")),
                fields.at("topic")->text, fields.at("message_encoding")->text, meta);
    } else if (type == "Message") {
      w.message(static_cast<std::uint16_t>(num("channel_id")), static_cast<std::uint32_t>(num("sequence")),
                num("log_time"), num("publish_time"), bytes("data"));
    }
  }
  test::writeFile(out_path, w.finish());
  return w.messages();
}

bool isLfsPointer(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char head[8] = {};
  f.read(head, 7);
  return std::string(head) == "version";
}

/// The git-lfs pointer's oid (sha256 of the content) and size; empty oid when `path` holds content.
std::pair<std::string, std::uint64_t> lfsPointer(const std::string& path) {
  if (!isLfsPointer(path)) return {"", 0};
  std::ifstream f(path);
  std::string line, oid;
  std::uint64_t size = 0;
  while (std::getline(f, line)) {
    if (line.rfind("oid sha256:", 0) == 0) oid = line.substr(11);
    if (line.rfind("size ", 0) == 0) size = std::stoull(line.substr(5));
  }
  return {oid, size};
}

test::Json loadJson(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return test::JsonParser(ss.str()).parse();
}

// Acceptance of issue 19 item 2: for every .mcap of the four folders the reader yields
// exactly the Message records of the matching .json (channel, sequence, log and publish
// time, data), in order, and reports no truncation. Where ../shared holds a git-lfs pointer
// instead of the file's content, the file is rebuilt from its .json with the port of the
// conformance generator (mcap_conformance_gen.h) and must have the pointer's sha256 and
// size, i.e. be the conformance file byte for byte; then that file is read.
TEST(McapConformance, MessagesOfEveryFileMatchItsJson) {
  LION_REQUIRE_SHARED_FILE(kConformance);
  const std::string rebuilt_dir = tempPath("conformance");
  fs::create_directories(rebuilt_dir);
  std::size_t files = 0, rebuilt = 0;
  std::map<std::string, std::string> want_sha;  // rebuilt file name -> oid
  for (const char* dir : {"NoData", "OneMessage", "TenMessages", "OneSchemalessMessage"}) {
    for (const auto& entry : fs::directory_iterator(kConformance + "/" + dir)) {
      if (entry.path().extension() != ".mcap") continue;
      ++files;
      std::string path = entry.path().string();
      std::string json = path;
      json.replace(json.size() - 5, 5, ".json");
      ASSERT_TRUE(fs::exists(json)) << json;
      const auto want = expectedMessages(json);
      const auto [oid, size] = lfsPointer(path);
      if (!oid.empty()) {
        std::set<std::string> features;
        const auto records = test::conformanceRecords(loadJson(json), features);
        const Bytes content = test::conformanceFile(features, records);
        EXPECT_EQ(content.size(), size) << path << ": the rebuilt file is not the conformance file";
        const std::string name = entry.path().filename().string();
        path = rebuilt_dir + "/" + name;
        test::writeFile(path, content);
        want_sha[name] = oid;
        ++rebuilt;
      }
      const Got g = readAll(path);
      expectSame(g.messages, want, want.size(), path);
      EXPECT_FALSE(g.report.truncated) << path << ": " << g.report.truncation;
      EXPECT_TRUE(g.report.warnings.empty()) << path << ": " << g.report.warnings.front();
      EXPECT_TRUE(g.report.data_crc_checked) << path;
      EXPECT_TRUE(g.report.summary_crc_checked) << path;
      for (const McapMessage& m : g.messages) {
        EXPECT_EQ(m.channel->topic, "example") << path;
        if (std::string(dir) == "OneSchemalessMessage") {
          EXPECT_EQ(m.schema, nullptr) << path;
        } else {
          ASSERT_NE(m.schema, nullptr) << path;
          EXPECT_EQ(m.schema->name, "Example") << path;
        }
      }
    }
  }
  EXPECT_GT(files, 300u);
  if (rebuilt > 0) {
    const test::CommandResult r = test::runCommand("cd '" + rebuilt_dir + "' && sha256sum *.mcap");
    ASSERT_EQ(r.status, 0) << r.out;
    std::map<std::string, std::string> got;
    std::istringstream lines(r.out);
    std::string sha, name;
    while (lines >> sha >> name) got[name] = sha;
    std::size_t identical = 0;
    for (const auto& [file, oid] : want_sha) {
      EXPECT_EQ(got[file], oid) << file << ": the rebuilt file is not the conformance file";
      identical += got[file] == oid ? 1 : 0;
    }
    std::cout << "[ INFO     ] " << files << " conformance files; " << rebuilt
              << " were git-lfs pointers, rebuilt from their .json: " << identical
              << " byte-identical to the conformance file (sha256)\n";
  }
}

// The JSON's messages written by the test writer in every layout read back exactly: the
// same expectations, on files whose content is here.
TEST(McapConformance, JsonMessagesInEveryLayoutReadBack) {
  LION_REQUIRE_SHARED_FILE(kConformance);
  for (const char* name : {"NoData/NoData", "OneMessage/OneMessage", "TenMessages/TenMessages",
                           "OneSchemalessMessage/OneSchemalessMessage"}) {
    const auto want = expectedMessages(kConformance + "/" + name + ".json");
    for (const McapWriteOptions& o : allLayouts()) {
      const std::string path = tempPath("conformance_layout.mcap");
      rebuildFromJson(kConformance + "/" + name + ".json", o, path);
      const Got g = readAll(path);
      expectSame(g.messages, want, want.size(), std::string(name) + ", " + describe(o));
    }
  }
}

}  // namespace
}  // namespace lion
