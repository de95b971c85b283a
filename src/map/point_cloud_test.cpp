#include "tava/map/point_cloud.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "map/reader_test_support.hpp"
#include "tava/core/error.hpp"

namespace tava {
namespace {

using test_support::append_bytes;
using test_support::Endian;
using test_support::expect_every_prefix_fails_or_is_whole;
using test_support::input_error_message;
using test_support::lzf_compress_reference;
using test_support::ScratchDir;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Exactly representable in float, so every encoding must return them unchanged.
const std::vector<Vec3> kPoints = {
    {0.5, -1.25, 3.0}, {1024.125, 0.0, -0.0078125}, {-7.0, 2.5, 1.0}};

// The last value of the last point is one character, so a prefix that cuts the final line
// break reads the same points and any shorter one is missing a value.
const std::string kAsciiXyz = "0.5 -1.25 3\n1024.125 0 -0.0078125\n-7 2.5 1\n";

std::vector<Vec3> parse_pcd_text(const std::string& bytes) {
  return parse_point_cloud(bytes, "pcd", "cloud.pcd");
}
std::vector<Vec3> parse_ply_text(const std::string& bytes) {
  return parse_point_cloud(bytes, "ply", "cloud.ply");
}

// A PCD v0.7 header: line 1 a comment, 2 VERSION, 3 FIELDS, 4 SIZE, 5 TYPE, 6 COUNT, 7 WIDTH,
// 8 HEIGHT, 9 VIEWPOINT, 10 POINTS, 11 DATA; the data starts on line 12.
struct PcdFields {
  std::string names = "x y z";
  std::string sizes = "4 4 4";
  std::string types = "F F F";
  std::string counts = "1 1 1";
};

std::string pcd_header(const PcdFields& fields, std::size_t points, const std::string& data) {
  const std::string n = std::to_string(points);
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields.names +
         "\nSIZE " + fields.sizes + "\nTYPE " + fields.types + "\nCOUNT " + fields.counts +
         "\nWIDTH " + n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " + data +
         "\n";
}

// The file with the line that starts with `key` replaced (a blank line keeps the numbering).
std::string with_line(const std::string& file, const std::string& key, const std::string& line) {
  const std::size_t start = file.rfind("\n" + key + " ", file.find("\nDATA")) + 1;
  const std::size_t end = file.find('\n', start);
  return file.substr(0, start) + line + file.substr(end);
}

std::string binary_xyz_rows(const std::vector<Vec3>& points) {
  std::string bytes;
  for (const Vec3& point : points) {
    for (int axis = 0; axis < 3; ++axis) {
      append_bytes(bytes, static_cast<float>(point[axis]));
    }
  }
  return bytes;
}

std::string compressed_block(const std::string& columns) {
  const std::string compressed = lzf_compress_reference(columns);
  std::string block;
  append_bytes(block, static_cast<std::uint32_t>(compressed.size()));
  append_bytes(block, static_cast<std::uint32_t>(columns.size()));
  return block + compressed;
}

// x y z as float columns, the layout of binary_compressed data.
std::string xyz_columns(const std::vector<Vec3>& points) {
  std::string columns;
  for (int axis = 0; axis < 3; ++axis) {
    for (const Vec3& point : points) {
      append_bytes(columns, static_cast<float>(point[axis]));
    }
  }
  return columns;
}

struct BadFile {
  const char* what;
  std::string bytes;
  int line;  // 0 where the message names no line
  std::string says;
};

void expect_input_errors(const std::vector<BadFile>& cases, const std::string& format) {
  const std::string source = "cloud." + format;
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.what);
    const std::string message =
        input_error_message([&] { parse_point_cloud(bad.bytes, format, source); });
    const std::string where =
        bad.line > 0 ? source + ":" + std::to_string(bad.line) + ": " : source + ": ";
    EXPECT_EQ(message.rfind(where, 0), 0U) << message;
    EXPECT_NE(message.find(bad.says), std::string::npos) << message;
  }
}

// --- PCD ---------------------------------------------------------------------------------

TEST(PcdAscii, ReadsExactCoordinates) {
  EXPECT_EQ(parse_pcd_text(pcd_header({}, 3, "ascii") + kAsciiXyz), kPoints);
}

TEST(PcdAscii, SkipsOtherFieldsOfEveryTypeAndCount) {
  PcdFields fields{"rgb x label y normal z", "4 4 2 4 4 4", "U F I F F F", "1 1 1 1 3 1"};
  const std::string data =
      "4294967295 0.5 -32768 -1.25 0 0 1 3\n"
      "0 1024.125 32767 0 nan nan nan -0.0078125\n"
      "16711680 -7 0 2.5 1e-3 -2E+2 .5 1\n";
  EXPECT_EQ(parse_pcd_text(pcd_header(fields, 3, "ascii") + data), kPoints);
}

TEST(PcdAscii, DoubleFieldsKeepEveryDigit) {
  const PcdFields fields{"x y z", "8 8 8", "F F F", "1 1 1"};
  const std::vector<Vec3> points =
      parse_pcd_text(pcd_header(fields, 1, "ascii") + "0.1 -123456.78901234567 1e-300\n");
  ASSERT_EQ(points.size(), 1U);
  EXPECT_EQ(points[0], Vec3(0.1, -123456.78901234567, 1e-300));
}

TEST(PcdAscii, SkipsPointsWithoutAReturn) {
  const std::string data = "nan nan nan\n0.5 -1.25 3\ninf 0 0\n0 -nan 0\n";
  EXPECT_EQ(parse_pcd_text(pcd_header({}, 4, "ascii") + data),
            std::vector<Vec3>{Vec3(0.5, -1.25, 3.0)});
}

TEST(PcdAscii, ReadsOlderHeaders) {
  // Version 0.5: COLUMNS for FIELDS, no COUNT, WIDTH, HEIGHT or VIEWPOINT.
  const std::string v05 =
      "VERSION .5\nCOLUMNS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 3\nDATA ascii\n";
  EXPECT_EQ(parse_pcd_text(v05 + kAsciiXyz), kPoints);
  const std::string v06 =
      "VERSION 0.6\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
      "POINTS 3\nDATA ascii\n";
  EXPECT_EQ(parse_pcd_text(v06 + kAsciiXyz), kPoints);
}

TEST(PcdAscii, ToleratesCrLfCommentsBlankLinesAndAPlusSign) {
  const std::string file =
      "# written on Windows\r\nVERSION 0.7\r\n\r\nFIELDS x y z\r\nSIZE 4 4 4\r\n"
      "TYPE F F F\r\nWIDTH 1\r\nPOINTS 1\r\nDATA ascii\r\n+0.5\t-1.25  3\r\n\r\n";
  EXPECT_EQ(parse_pcd_text(file), std::vector<Vec3>{Vec3(0.5, -1.25, 3.0)});
}

TEST(PcdAscii, ReadsOrganizedAndEmptyClouds) {
  const std::string organized =
      with_line(with_line(pcd_header({}, 4, "ascii"), "WIDTH", "WIDTH 2"), "HEIGHT", "HEIGHT 2");
  EXPECT_EQ(parse_pcd_text(organized + kAsciiXyz + "-7 2.5 1\n").size(), 4U);
  EXPECT_TRUE(parse_pcd_text(pcd_header({}, 0, "ascii")).empty());
  EXPECT_TRUE(parse_pcd_text(pcd_header({}, 0, "binary")).empty());
  EXPECT_TRUE(parse_pcd_text(pcd_header({}, 0, "binary_compressed")).empty());
}

TEST(PcdBinary, ReadsFloatAndDoubleFieldsPastPaddingAndColour) {
  const PcdFields fields{"x y _ z rgb", "4 8 1 4 4", "F F U F U", "1 1 3 1 1"};
  std::string data;
  for (const Vec3& point : kPoints) {
    append_bytes(data, static_cast<float>(point.x()));
    append_bytes(data, point.y());
    data += std::string("\xff\x00\x7f", 3);
    append_bytes(data, static_cast<float>(point.z()));
    append_bytes(data, std::uint32_t{0x00ff8000});
  }
  EXPECT_EQ(parse_pcd_text(pcd_header(fields, 3, "binary") + data), kPoints);
}

TEST(PcdBinary, SkipsNanPoints) {
  std::vector<Vec3> with_gaps = kPoints;
  with_gaps.insert(with_gaps.begin() + 1, Vec3(kNan, kNan, kNan));
  with_gaps.emplace_back(1.0, kNan, 2.0);
  EXPECT_EQ(parse_pcd_text(pcd_header({}, 5, "binary") + binary_xyz_rows(with_gaps)), kPoints);
}

TEST(PcdBinaryCompressed, ReadsColumnsThatLeaveOutPadding) {
  // Padding ("_") occupies binary rows but not compressed columns, as PCL writes them.
  const PcdFields fields{"x _ y z intensity", "4 1 4 4 8", "F U F F F", "1 4 1 1 1"};
  std::vector<Vec3> points(50);
  for (std::size_t i = 0; i < points.size(); ++i) {  // repetitive enough for back references
    points[i] = kPoints[i % 3] * static_cast<double>(1 + i % 2);
  }
  std::string columns = xyz_columns(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    append_bytes(columns, 0.25 * static_cast<double>(i));
  }
  const std::string block = compressed_block(columns);
  ASSERT_LT(block.size(), columns.size());  // the reference compressor found matches
  EXPECT_EQ(parse_pcd_text(pcd_header(fields, points.size(), "binary_compressed") + block), points);
}

TEST(PcdTruncation, EveryPrefixOfEachEncodingFailsOrIsWhole) {
  const std::string ascii = pcd_header({}, 3, "ascii") + kAsciiXyz;
  // Only cutting the final line break leaves the points intact.
  EXPECT_EQ(expect_every_prefix_fails_or_is_whole(ascii, parse_pcd_text, kPoints), 1U);
  const std::string binary = pcd_header({}, 3, "binary") + binary_xyz_rows(kPoints);
  EXPECT_EQ(expect_every_prefix_fails_or_is_whole(binary, parse_pcd_text, kPoints), 0U);
  const std::string compressed =
      pcd_header({}, 3, "binary_compressed") + compressed_block(xyz_columns(kPoints));
  EXPECT_EQ(expect_every_prefix_fails_or_is_whole(compressed, parse_pcd_text, kPoints), 0U);
}

TEST(PcdErrors, HeaderProblemsNameTheLine) {
  const std::string good = pcd_header({}, 3, "ascii") + kAsciiXyz;
  const std::string nul_line("FIELDS x y z\0w", 14);
  std::string many_fields = "FIELDS x y z";
  for (int i = 0; i < 5000; ++i) {
    many_fields += " f" + std::to_string(i);
  }
  expect_input_errors(
      {
          {"empty", "", 0, "empty file"},
          {"comments only", "# nothing\n#\n", 2, "without a DATA line"},
          {"unknown key", with_line(good, "VERSION", "VERSON 0.7"), 2,
           "unknown header key 'VERSON'"},
          {"duplicate", with_line(good, "HEIGHT", "WIDTH 3"), 8,
           "WIDTH appears twice (first on line 7)"},
          {"no FIELDS", with_line(good, "FIELDS", ""), 11, "no FIELDS line"},
          {"no SIZE", with_line(good, "SIZE", ""), 11, "no SIZE line"},
          {"no TYPE", with_line(good, "TYPE", ""), 11, "no TYPE line"},
          {"no POINTS or WIDTH", with_line(with_line(good, "POINTS", ""), "WIDTH", ""), 11,
           "no POINTS (or WIDTH) line"},
          {"no DATA", pcd_header({}, 3, "ascii").substr(0, pcd_header({}, 3, "ascii").find("DATA")),
           10, "without a DATA line"},
          {"SIZE count", with_line(good, "SIZE", "SIZE 4 4"), 4, "SIZE has 2 values for 3 FIELDS"},
          {"COUNT count", with_line(good, "COUNT", "COUNT 1 1 1 1"), 6, "COUNT has 4 values"},
          {"SIZE 3", with_line(good, "SIZE", "SIZE 4 3 4"), 4, "SIZE '3' does not fit TYPE F"},
          {"SIZE word", with_line(good, "SIZE", "SIZE 4 four 4"), 4, "SIZE 'four'"},
          {"half float", with_line(good, "SIZE", "SIZE 2 4 4"), 4, "(4 or 8)"},
          {"TYPE X", with_line(good, "TYPE", "TYPE F X F"), 5, "TYPE 'X' is not I, U or F"},
          {"integer x", with_line(good, "TYPE", "TYPE U F F"), 5, "field 'x' must be TYPE F"},
          {"COUNT 2 on y", with_line(good, "COUNT", "COUNT 1 2 1"), 6,
           "field 'y' must have COUNT 1"},
          {"COUNT 0", with_line(good, "COUNT", "COUNT 1 1 0"), 6,
           "COUNT '0' is not a whole number"},
          {"COUNT huge", with_line(good, "COUNT", "COUNT 1 1 99999999999999999999"), 6, "COUNT"},
          {"no z", with_line(good, "FIELDS", "FIELDS x y w"), 3, "FIELDS has no 'z'"},
          {"twice x", with_line(good, "FIELDS", "FIELDS x y x"), 3, "field 'x' appears twice"},
          {"POINTS mismatch", with_line(good, "POINTS", "POINTS 4"), 10,
           "POINTS 4 is not WIDTH x HEIGHT = 3 x 1"},
          {"negative POINTS", with_line(good, "POINTS", "POINTS -3"), 10,
           "'-3' is not a whole number"},
          {"word POINTS", with_line(good, "POINTS", "POINTS three"), 10, "is not a whole number"},
          {"trailing garbage", with_line(good, "WIDTH", "WIDTH 3x"), 7,
           "'3x' is not a whole number"},
          {"two values", with_line(good, "WIDTH", "WIDTH 3 1"), 7, "WIDTH takes one value, not 2"},
          {"huge WIDTH", with_line(good, "WIDTH", "WIDTH 1000000000000"), 7,
           "more than the 4294967296 points"},
          {"huge product",
           with_line(with_line(with_line(good, "WIDTH", "WIDTH 4294967296"), "HEIGHT", "HEIGHT 2"),
                     "POINTS", ""),
           7, "WIDTH x HEIGHT = 8589934592 is more than"},
          {"VERSION", with_line(good, "VERSION", "VERSION 0.8"), 2, "unsupported VERSION '0.8'"},
          {"VIEWPOINT count", with_line(good, "VIEWPOINT", "VIEWPOINT 0 0 0 1"), 9, "7 numbers"},
          {"VIEWPOINT word", with_line(good, "VIEWPOINT", "VIEWPOINT 0 0 0 1 0 0 zero"), 9,
           "'zero' is not a number"},
          {"DATA kind", with_line(good, "DATA", "DATA text"), 11,
           "DATA must be ascii, binary or binary_compressed"},
          {"NUL in header", with_line(good, "FIELDS", nul_line), 3, "NUL byte at column 13"},
          {"long line", "# " + std::string(std::size_t{2} << 20, 'a') + "\n", 1, "longer than"},
          {"many fields", with_line(good, "FIELDS", many_fields), 3,
           "FIELDS must name 1 to 4096 fields, not 5003"},
          {"huge points", pcd_header({"x y z w", "4 4 4 8", "F F F F", "1 1 1 150000"}, 1, "ascii"),
           6, "a point of 1200012 bytes is more than"},
      },
      "pcd");
}

TEST(PcdErrors, DataProblemsNameTheLineOrByte) {
  const std::string ascii = pcd_header({}, 3, "ascii");
  const std::string binary = pcd_header({}, 2, "binary");
  const std::string compressed = pcd_header({}, 3, "binary_compressed");
  const std::string columns = xyz_columns(kPoints);
  std::string size_block;
  append_bytes(size_block, std::uint32_t{40});
  append_bytes(size_block, std::uint32_t{48});
  // Three literal bytes, then a reference 17 bytes back.
  const std::string bad_reference("\x02\x00\x00\x00\x20\x10", 6);
  std::string bad_reference_block;
  append_bytes(bad_reference_block, static_cast<std::uint32_t>(bad_reference.size()));
  append_bytes(bad_reference_block, std::uint32_t{36});
  std::string bomb;
  append_bytes(bomb, std::uint32_t{1});
  append_bytes(bomb, std::uint32_t{1200});
  expect_input_errors(
      {
          {"bad number", ascii + "0.5 -1.25 3\n1024.125 0 -0.0078125.5\n-7 2.5 1\n", 13,
           "point 2 of 3, field 'z': '-0.0078125.5' is not a float32"},
          {"hex number", ascii + "0x10 0 0\n" + kAsciiXyz, 12, "'0x10' is not a float32"},
          {"too few values", ascii + "0.5 -1.25\n" + kAsciiXyz, 12,
           "point 1 of 3: expected 3 values, found 2"},
          {"too many points", ascii + kAsciiXyz + "1 2 3\n", 15, "data after the 3 points"},
          {"too few points", ascii + "0.5 -1.25 3\n1 2 3\n", 11,
           "DATA ascii: expected 3 points, found 2 (truncated)"},
          {"huge ascii",
           with_line(with_line(ascii, "POINTS", "POINTS 4000000000"), "WIDTH", "WIDTH 4000000000") +
               kAsciiXyz,
           11,
           "4000000000 x 3 values, but only " + std::to_string(kAsciiXyz.size()) +
               " bytes follow (truncated)"},
          {"uint8 out of range",
           pcd_header({"x y z i", "4 4 4 1", "F F F U", "1 1 1 1"}, 1, "ascii") + "1 2 3 256\n", 12,
           "'256' is not a uint8"},
          {"binary in ascii", ascii + binary_xyz_rows(kPoints), 12, "NUL byte"},
          {"binary truncated", binary + binary_xyz_rows(kPoints).substr(0, 20), 11,
           "DATA binary: expected 24 bytes of point data (2 points of 12 bytes), found 20 "
           "(truncated)"},
          {"binary extra", binary + binary_xyz_rows(kPoints), 11,
           "found 36 (extra bytes at the end)"},
          {"huge binary",
           with_line(with_line(binary, "POINTS", "POINTS 4000000000"), "WIDTH",
                     "WIDTH 4000000000") +
               binary_xyz_rows(kPoints),
           11, "expected 48000000000 bytes of point data"},
          {"no size block", compressed + "1234", 11, "expected an 8-byte size block, found 4"},
          {"wrong decompressed size", compressed + size_block, 11,
           "the size block promises 48 bytes of point data, but 3 points need 36"},
          {"compressed truncated", compressed + compressed_block(columns).substr(0, 20), 11,
           "(truncated)"},
          {"reference before start", compressed + bad_reference_block + bad_reference, 11,
           "damaged LZF data at byte offset"},
          {"expansion bomb", pcd_header({}, 100, "binary_compressed") + bomb + "x", 11,
           "1 bytes of LZF data cannot expand to 1200"},
      },
      "pcd");
}

// --- PLY ---------------------------------------------------------------------------------

TEST(PlyAscii, ReadsVerticesPastCommentsOtherElementsAndFaces) {
  const std::string file =
      "ply\nformat ascii 1.0\ncomment made by hand\nobj_info scanner 7\n"
      "element camera 1\nproperty float view_px\nproperty list uchar float calibration\n"
      "element vertex 3\nproperty float x\nproperty uchar red\nproperty float32 y\n"
      "property double z\nproperty list ushort int neighbours\n"
      "element face 2\nproperty list uchar int vertex_indices\nproperty int8 flags\n"
      "end_header\n"
      "0.25 2 1.5 -3\n"
      "0.5 255 -1.25 3 0\n"
      "1024.125 0 0 -0.0078125 2 0 2\n"
      "-7 17 2.5 1 1 1\n"
      "3 0 1 2 -128\n"
      "4 0 1 2 1 127\n";
  EXPECT_EQ(parse_ply_text(file), kPoints);
}

TEST(PlyAscii, SkipsNanVertices) {
  const std::string file =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nend_header\nnan 0 0\n0.5 -1.25 3\n1 inf 1\n";
  EXPECT_EQ(parse_ply_text(file), std::vector<Vec3>{Vec3(0.5, -1.25, 3.0)});
}

// A binary PLY with mixed coordinate types, an extra property and faces with two lists.
std::string binary_ply(Endian endian, const std::vector<Vec3>& points) {
  std::string file = std::string("ply\nformat ") +
                     (endian == Endian::kLittle ? "binary_little_endian" : "binary_big_endian") +
                     " 1.0\nelement vertex " + std::to_string(points.size()) +
                     "\nproperty float x\nproperty ushort intensity\nproperty float64 y\n"
                     "property float32 z\nelement face 2\nproperty list uchar uint vertex_indices\n"
                     "property list int short corners\nend_header\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    append_bytes(file, static_cast<float>(points[i].x()), endian);
    append_bytes(file, static_cast<std::uint16_t>(1000 + i), endian);
    append_bytes(file, points[i].y(), endian);
    append_bytes(file, static_cast<float>(points[i].z()), endian);
  }
  for (std::uint8_t corners = 3; corners <= 4; ++corners) {
    append_bytes(file, corners, endian);
    for (std::uint32_t v = 0; v < corners; ++v) {
      append_bytes(file, v, endian);
    }
    append_bytes(file, std::int32_t{1}, endian);
    append_bytes(file, std::int16_t{-1}, endian);
  }
  return file;
}

TEST(PlyBinary, ReadsBothByteOrders) {
  EXPECT_EQ(parse_ply_text(binary_ply(Endian::kLittle, kPoints)), kPoints);
  EXPECT_EQ(parse_ply_text(binary_ply(Endian::kBig, kPoints)), kPoints);
}

TEST(PlyBinary, ReadsVerticesWithListsAndSkipsNan) {
  std::string file =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty list uchar uchar tags\n"
      "property double x\nproperty double y\nproperty double z\nend_header\n";
  const std::vector<Vec3> points = {Vec3(0.1, 0.2, 0.3), Vec3(kNan, 0, 0), Vec3(-1e300, 5, 6)};
  for (std::size_t i = 0; i < points.size(); ++i) {
    file += static_cast<char>(i);
    file += std::string(i, 'T');
    for (int axis = 0; axis < 3; ++axis) {
      append_bytes(file, points[i][axis]);
    }
  }
  EXPECT_EQ(parse_ply_text(file), (std::vector<Vec3>{points[0], points[2]}));
}

TEST(PlyTruncation, EveryPrefixOfEachEncodingFailsOrIsWhole) {
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
      kAsciiXyz + "3 0 1 2\n";
  EXPECT_EQ(expect_every_prefix_fails_or_is_whole(ascii, parse_ply_text, kPoints), 1U);
  for (const Endian endian : {Endian::kLittle, Endian::kBig}) {
    EXPECT_EQ(
        expect_every_prefix_fails_or_is_whole(binary_ply(endian, kPoints), parse_ply_text, kPoints),
        0U);
  }
}

TEST(PlyErrors, HeaderProblemsNameTheLine) {
  const std::string start = "ply\nformat ascii 1.0\n";
  const std::string xyz =
      "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string data = "end_header\n1 2 3\n";
  expect_input_errors(
      {
          {"empty", "", 0, "empty file"},
          {"not ply", "PLY\n" + xyz + data, 1, "not a PLY file"},
          {"pcd", "VERSION 0.7\n", 1, "not a PLY file"},
          {"no format", "ply\n" + xyz + data, 6, "no format line"},
          {"format twice", start + "format ascii 1.0\n" + xyz + data, 3, "format appears twice"},
          {"unknown format", "ply\nformat binary 1.0\n" + xyz + data, 2, "unknown format 'binary'"},
          {"version", "ply\nformat ascii 2.0\n" + xyz + data, 2, "unsupported PLY version '2.0'"},
          {"unknown keyword", start + "elements vertex 1\n", 3,
           "unknown header keyword 'elements'"},
          {"property first", start + "property float x\n", 3, "property before any element"},
          {"unknown type", start + "element vertex 1\nproperty int64 x\n", 4,
           "unknown property type 'int64'"},
          {"float count", start + "element face 1\nproperty list float int v\n", 4,
           "a list count must have an integer type"},
          {"property arity", start + "element vertex 1\nproperty float\n", 4, "property takes"},
          {"twice property", start + "element vertex 1\nproperty float x\nproperty double x\n", 5,
           "property 'x' appears twice"},
          {"twice element", start + xyz + xyz, 7,
           "element 'vertex' appears twice (first on line 3)"},
          {"negative count", start + "element vertex -1\n", 3, "count '-1' is not a whole number"},
          {"huge count", start + "element vertex 10000000000000\n", 3,
           "is not a whole number up to"},
          {"no properties", start + "element vertex 2\nelement face 0\n", 3,
           "element 'vertex' has no properties"},
          {"no vertex", start + "element face 0\n" + data, 4, "no 'element vertex'"},
          {"no z", start + "element vertex 1\nproperty float x\nproperty float y\n" + data, 3,
           "element vertex has no property 'z'"},
          {"integer x",
           start + "element vertex 1\nproperty int x\nproperty float y\nproperty float z\n" + data,
           4, "property 'x' must be a float or double, not int32"},
          {"list y",
           start +
               "element vertex 1\nproperty float x\nproperty list uchar float y\n"
               "property float z\n" +
               data,
           5, "not a list"},
          {"no end_header", start + xyz, 6, "without end_header"},
          {"NUL", start + std::string("comment \0\n", 10) + xyz + data, 3, "NUL byte"},
      },
      "ply");
}

TEST(PlyErrors, DataProblemsNameTheLineOrByte) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string binary_header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list int int v\nend_header\n";
  const std::string vertex = binary_xyz_rows({Vec3(1, 2, 3)});
  std::string negative_list = vertex;
  append_bytes(negative_list, std::int32_t{-1});
  std::string long_list = vertex;
  append_bytes(long_list, std::int32_t{1000});
  const std::string face_at = std::to_string(binary_header.size() + vertex.size());
  std::string whole = vertex;
  append_bytes(whole, std::int32_t{1});
  append_bytes(whole, std::int32_t{0});
  expect_input_errors(
      {
          {"bad number", header + "1 2 3\n1 2 x\n3 0 1 0\n", 11,
           "element 'vertex', instance 2 of 2: property 'z': 'x' is not a float32"},
          {"too few", header + "1 2 3\n1 2\n3 0 1 0\n", 11,
           "too few values (property 'z' is missing)"},
          {"too many", header + "1 2 3 4\n1 2 3\n3 0 1 2\n", 10, "1 values too many"},
          {"long list", header + "1 2 3\n1 2 3\n4 0 1 0\n", 12,
           "list 'vertex_indices' announces '4'"},
          {"negative list", header + "1 2 3\n1 2 3\n-1\n", 12, "'-1' is not a uint8"},
          {"missing face", header + "1 2 3\n1 2 3\n", 7, "element 'face': 1 instances need"},
          {"missing face line", header + "1 2 3\n1 2 3\n\n\n", 7,
           "element 'face': expected 1 instances, found 0 (truncated)"},
          {"after last", header + "1 2 3\n1 2 3\n0\n0\n", 13, "data after the last element"},
          {"huge ascii",
           "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
           "property float y\nproperty float z\nend_header\n1 2 3\n",
           3, "4000000000 x 3 values, but only 6 bytes follow"},
          {"huge binary",
           "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
           "property float x\nproperty float y\nproperty float z\nend_header\n" +
               vertex,
           3, "4000000000 instances of at least 12 bytes from byte offset 124, but only 12 bytes"},
          {"negative binary list", binary_header + negative_list, 7,
           "element 'face', instance 1 of 1 at byte offset " + face_at +
               ": list 'v' announces -1 items, but only 0 bytes follow"},
          {"long binary list", binary_header + long_list, 7, "list 'v' announces 1000 items"},
          {"binary trailing", binary_header + whole + "\n", 9,
           "1 bytes after the last element, from byte offset " +
               std::to_string(binary_header.size() + whole.size())},
          {"binary truncated vertex", binary_header + vertex.substr(0, 5), 3,
           "only 5 bytes follow (truncated)"},
      },
      "ply");
}

// --- Reading files and rasterizing -------------------------------------------------------

TEST(PointCloudRead, PicksTheFormatByExtension) {
  const ScratchDir dir;
  EXPECT_EQ(read_point_cloud(dir.write("scan.PCD", pcd_header({}, 3, "ascii") + kAsciiXyz)),
            kPoints);
  EXPECT_EQ(read_point_cloud(dir.write("mesh.ply", binary_ply(Endian::kLittle, kPoints))), kPoints);
  const std::string xyz = dir.write("scan.xyz", kAsciiXyz);
  EXPECT_NE(input_error_message([&] { read_point_cloud(xyz); }).find("unknown point-cloud format"),
            std::string::npos);
  EXPECT_NE(
      input_error_message([&] { read_point_cloud(dir.path("missing.pcd")); }).find("cannot open"),
      std::string::npos);
  EXPECT_NE(input_error_message([&] {
              parse_point_cloud("", "las", "x.las");
            }).find("unknown point-cloud format 'las'"),
            std::string::npos);
}

TEST(PointCloudRasterize, FillsTheVoxelHoldingEachPointOnce) {
  VoxelMap map(make_grid_geometry(Vec3::Zero(), Vec3(1.0, 1.0, 1.0), 0.25));
  const ObjectId id = map.add_object({"scan", {1, 2, 3}, false});
  const std::vector<Vec3> points = {Vec3(0.1, 0.1, 0.1),   Vec3(0.2, 0.2, 0.2),  // one voxel
                                    Vec3(1.0, 1.0, 1.0),   // the max corner: the last voxel
                                    Vec3(0.5, 0.25, 0.0),  // on faces: the voxel above them
                                    Vec3(-0.01, 0.5, 0.5), Vec3(0.5, 0.5, 1.01),
                                    Vec3(kNan, 0.5, 0.5)};  // outside
  EXPECT_EQ(rasterize_points(points, id, map), 3U);
  EXPECT_EQ(map.occupied_count(), 3U);
  EXPECT_EQ(map.object_at(Index3(0, 0, 0)), id);
  EXPECT_EQ(map.object_at(Index3(3, 3, 3)), id);
  EXPECT_EQ(map.object_at(Index3(2, 1, 0)), id);
  EXPECT_EQ(rasterize_points(points, id, map), 0U);  // nothing new the second time
}

}  // namespace
}  // namespace tava
