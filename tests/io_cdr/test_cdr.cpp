// CdrReader / CdrWriter against byte vectors assembled by hand from the CDR rules.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cdr_test_util.h"
#include "lion/io/cdr.h"

namespace lion {
namespace {

/// A reader on bytes that outlive the full expression it is used in (CdrReader refuses a
/// temporary vector: it keeps a pointer into it).
CdrReader readerOf(const std::vector<std::uint8_t>& b) { return CdrReader(b); }

using cdr_test::Bytes;

template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const CdrError& e) {
    return e.what();
  }
  return "";
}

TEST(CdrWriter, PadsEachPrimitiveToItsSizeFromTheEndOfTheHeader) {
  CdrWriter w;
  w.u8(0xa1);
  w.u16(0xb2b3);
  w.u8(0xc4);
  w.u32(0xd5d6d7d8);
  w.u8(0xe9);
  w.u64(0x0102030405060708ull);
  w.boolean(true);
  w.f64(1.0);
  const Bytes expected = {0x00, 0x01, 0x00, 0x00,                          // CDR_LE
                          0xa1, 0x00, 0xb3, 0xb2,                          // u8 @0, pad @1, u16 @2
                          0xc4, 0x00, 0x00, 0x00, 0xd8, 0xd7, 0xd6, 0xd5,  // u8 @4, pad 5..7, u32 @8
                          0xe9, 0, 0, 0,                                    // u8 @12, pad 13..15 (8-alignment)
                          0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01,  // u64 @16
                          0x01, 0, 0, 0, 0, 0, 0, 0,                       // bool @24, pad 25..31
                          0, 0, 0, 0, 0, 0, 0xf0, 0x3f};                   // f64 1.0 @32
  EXPECT_EQ(w.data(), expected);
}

TEST(CdrReader, ReadsWhatTheWriterPaddedAndTracksThePosition) {
  const Bytes bytes = {0x00, 0x01, 0x00, 0x00, 0xa1, 0x00, 0xb3, 0xb2, 0xc4, 0x00, 0x00, 0x00,
                       0xd8, 0xd7, 0xd6, 0xd5, 0xe9, 0,    0,    0,
                       0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01};
  CdrReader r(bytes);
  EXPECT_FALSE(r.bigEndian());
  EXPECT_EQ(r.u8(), 0xa1);
  EXPECT_EQ(r.u16(), 0xb2b3);
  EXPECT_EQ(r.position(), 4u);
  EXPECT_EQ(r.u8(), 0xc4);
  EXPECT_EQ(r.u32(), 0xd5d6d7d8u);
  EXPECT_EQ(r.u8(), 0xe9);
  EXPECT_EQ(r.u64(), 0x0102030405060708ull);
  EXPECT_EQ(r.position(), 24u);
  EXPECT_EQ(r.remaining(), 0u);
  EXPECT_NE(errorOf([&] { r.u8(); }).find("truncated"), std::string::npos);
}

TEST(CdrReader, BigEndianEncapsulationSwapsEveryPrimitive) {
  Bytes b = {0x00, 0x00, 0x00, 0x00};  // CDR_BE
  cdr_test::putInt(b, 0xfffe, 2, true);       // i16 -2 @0
  cdr_test::putZeros(b, 2);                   // pad to 4
  cdr_test::putInt(b, 0xfffffff9u, 4, true);  // i32 -7 @4
  cdr_test::putF32(b, 3.5f, true);            // @8
  cdr_test::putZeros(b, 4);                   // pad to 16
  cdr_test::putInt(b, static_cast<std::uint64_t>(-123456789012345ll), 8, true);
  cdr_test::putF64(b, -0.125, true);
  CdrReader r(b);
  EXPECT_TRUE(r.bigEndian());
  EXPECT_EQ(r.i16(), -2);
  EXPECT_EQ(r.i32(), -7);
  EXPECT_EQ(r.f32(), 3.5f);
  EXPECT_EQ(r.i64(), -123456789012345ll);
  EXPECT_EQ(r.f64(), -0.125);
  EXPECT_EQ(r.remaining(), 0u);
}

TEST(CdrWriter, SignedAndFloatValuesRoundTrip) {
  CdrWriter w;
  w.i8(-5);
  w.i16(-300);
  w.i32(std::numeric_limits<std::int32_t>::min());
  w.i64(std::numeric_limits<std::int64_t>::min());
  w.f32(-1.5e-20f);
  w.f64(std::numeric_limits<double>::infinity());
  w.string("frame");
  CdrReader r(w.data());
  EXPECT_EQ(r.i8(), -5);
  EXPECT_EQ(r.i16(), -300);
  EXPECT_EQ(r.i32(), std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(r.i64(), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(r.f32(), -1.5e-20f);
  EXPECT_TRUE(std::isinf(r.f64()));
  EXPECT_EQ(r.string(), "frame");
  EXPECT_EQ(r.remaining(), 0u);
}

TEST(CdrReader, RejectsEncapsulationsOtherThanPlainCdrNamingThem) {
  EXPECT_NE(errorOf([] { readerOf(Bytes{0x00, 0x01, 0x00}); }).find("shorter than the 4-byte"), std::string::npos);
  EXPECT_NE(errorOf([] { readerOf(Bytes{}); }).find("0 bytes"), std::string::npos);
  const std::string pl = errorOf([] { readerOf(Bytes{0x00, 0x03, 0x00, 0x00}); });
  EXPECT_NE(pl.find("0x0003"), std::string::npos) << pl;
  EXPECT_NE(pl.find("PL_CDR_LE"), std::string::npos) << pl;
  const std::string x2 = errorOf([] { readerOf(Bytes{0x00, 0x07, 0x00, 0x00}); });
  EXPECT_NE(x2.find("0x0007"), std::string::npos) << x2;
  EXPECT_NE(x2.find("XCDR2"), std::string::npos) << x2;
  EXPECT_NE(errorOf([] { readerOf(Bytes{0x00, 0x0b, 0x00, 0x00}); }).find("PL_CDR2_LE"), std::string::npos);
  EXPECT_NE(errorOf([] { readerOf(Bytes{0x12, 0x34, 0x00, 0x00}); }).find("0x1234"), std::string::npos);
  EXPECT_EQ(errorOf([] { readerOf(Bytes{0x00, 0x00, 0x00, 0x00}); }), "");
  EXPECT_EQ(errorOf([] { readerOf(Bytes{0x00, 0x01, 0x00, 0x03}); }), "");  // option bytes ignored
}

TEST(CdrWriter, StringIsLengthWithNulThenTheBytesThenNul) {
  CdrWriter w;
  w.u8(1);
  w.string("ab");
  w.string("");
  const Bytes expected = {0x00, 0x01, 0x00, 0x00, 0x01, 0, 0, 0,  // u8 @0, pad to 4
                          3, 0, 0, 0, 'a', 'b', 0,                // length 3 @4, "ab\0" @8
                          0,                                      // pad to 12
                          1, 0, 0, 0, 0};                         // "" as length 1 + NUL
  EXPECT_EQ(w.data(), expected);
}

TEST(CdrReader, StringsEmptyAsLengthZeroOrOneMissingNulAndOverrunRejected) {
  Bytes b = {0x00, 0x01, 0x00, 0x00};
  cdr_test::putU32(b, 0);  // "" without NUL (accepted)
  cdr_test::putU32(b, 1);  // "" as rosbag2 writes it
  b.push_back(0);
  cdr_test::putZeros(b, 3);
  cdr_test::putU32(b, 4);
  cdr_test::putText(b, "imu");
  b.push_back(0);
  CdrReader r(b);
  EXPECT_EQ(r.string(), "");
  EXPECT_EQ(r.string(), "");
  EXPECT_EQ(r.string(), "imu");
  EXPECT_EQ(r.remaining(), 0u);

  Bytes no_nul = {0x00, 0x01, 0x00, 0x00, 3, 0, 0, 0, 'a', 'b', 'c'};
  EXPECT_NE(errorOf([&] { CdrReader(no_nul).string(); }).find("NUL"), std::string::npos);
  Bytes overrun = {0x00, 0x01, 0x00, 0x00, 0xff, 0xff, 0xff, 0xff, 'a', 0};
  EXPECT_NE(errorOf([&] { CdrReader(overrun).string(); }).find("truncated"), std::string::npos);
}

TEST(CdrReader, SequenceLengthsThatCannotFitTheBytesLeftAreRejected) {
  Bytes b = {0x00, 0x01, 0x00, 0x00};
  cdr_test::putU32(b, 3);
  cdr_test::putZeros(b, 12);
  EXPECT_EQ(CdrReader(b).sequenceLength(4), 3u);
  const std::string e = errorOf([&] { CdrReader(b).sequenceLength(5); });  // 3 x 5 > 12 bytes
  EXPECT_NE(e.find("claims 3 elements"), std::string::npos) << e;
  Bytes absurd = {0x00, 0x01, 0x00, 0x00, 0xff, 0xff, 0xff, 0xff, 0, 0};
  EXPECT_NE(errorOf([&] { CdrReader(absurd).sequenceLength(1); }).find("4294967295"), std::string::npos);
  std::vector<std::uint8_t> out;
  CdrReader r(absurd);
  r.u32();
  EXPECT_NE(errorOf([&] { r.bytes(3, out); }).find("truncated"), std::string::npos);
  EXPECT_TRUE(out.empty());
}

TEST(CdrReader, BoolOtherThanZeroOrOneIsRejected) {
  EXPECT_TRUE(readerOf(Bytes{0, 1, 0, 0, 1}).boolean());
  EXPECT_FALSE(readerOf(Bytes{0, 1, 0, 0, 0}).boolean());
  EXPECT_NE(errorOf([] { readerOf(Bytes{0, 1, 0, 0, 2}).boolean(); }).find("not 0 or 1"), std::string::npos);
}

TEST(CdrReader, AlignmentPaddingBeyondTheEndIsTruncation) {
  const Bytes b = {0, 1, 0, 0, 7, 0, 0};  // u8 then 2 bytes: a u32 needs padding 1..3 and 4 bytes
  CdrReader r(b);
  EXPECT_EQ(r.u8(), 7);
  EXPECT_NE(errorOf([&] { r.u32(); }).find("truncated"), std::string::npos);
  EXPECT_EQ(r.position(), 1u);  // a failed read moves nothing
  r.align(2);
  EXPECT_EQ(r.position(), 2u);
  EXPECT_NE(errorOf([&] { r.align(8); }).find("truncated"), std::string::npos);
  r.skip(1);
  EXPECT_EQ(r.remaining(), 0u);
  EXPECT_NE(errorOf([&] { r.skip(1); }).find("truncated"), std::string::npos);
}

}  // namespace
}  // namespace lion
