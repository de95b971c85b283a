#include "tava/io/csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tava/core/error.hpp"
#include "tava/io/line_reader.hpp"

namespace tava {
namespace {

// The message of the InputError that `parse` throws, or a test failure.
template <typename Parse>
std::string error_of(Parse parse) {
  try {
    parse();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

std::string parse_error(const std::string& text) {
  return error_of([&] { parse_csv(text, "t.csv"); });
}

TEST(Csv, ReadsHeaderRowsAndLines) {
  const CsvTable table = parse_csv(
      "# made by hand\n"
      "subject,time_s,errors\r\n"
      "s1, 12.5 ,0\r\n"
      "\n"
      "s2,7,3\n"
      "\n\n",
      "t.csv");
  EXPECT_EQ(table.source(), "t.csv");
  EXPECT_EQ(table.header(), (std::vector<std::string>{"subject", "time_s", "errors"}));
  EXPECT_EQ(table.header_line(), 2);
  ASSERT_EQ(table.row_count(), 2U);
  EXPECT_EQ(table.column_count(), 3U);
  EXPECT_EQ(table.line(0), 3);
  EXPECT_EQ(table.line(1), 5);
  EXPECT_EQ(table.text(0, 0), "s1");
  EXPECT_DOUBLE_EQ(table.number(0, table.column("time_s")), 12.5);  // spaces around dropped
  EXPECT_EQ(table.integer(1, table.column("errors")), 3);
  EXPECT_EQ(table.find_column("nope"), std::nullopt);
}

TEST(Csv, QuotedFields) {
  const CsvTable table = parse_csv(
      "name,note\n"
      "\"a, b\",\"say \"\"hi\"\"\"\n"
      " \"x\" ,\"\"\n"
      "plain,\n",
      "q.csv");
  ASSERT_EQ(table.row_count(), 3U);
  EXPECT_EQ(table.text(0, 0), "a, b");
  EXPECT_EQ(table.text(0, 1), "say \"hi\"");
  EXPECT_EQ(table.text(1, 0), "x");
  EXPECT_EQ(table.text(1, 1), "");
  EXPECT_EQ(table.text(2, 1), "");  // a trailing comma is one more, empty field
}

TEST(Csv, ByteOrderMarkAndHeaderOnly) {
  const CsvTable table = parse_csv("\xEF\xBB\xBFid,value\n", "b.csv");
  EXPECT_EQ(table.header()[0], "id");
  EXPECT_EQ(table.row_count(), 0U);
}

TEST(Csv, MissingColumnNamesItAndListsThePresentOnes) {
  const CsvTable table = parse_csv("subject,errors\ns1,0\n", "trials.csv");
  EXPECT_EQ(error_of([&] { table.column("time_s"); }),
            "trials.csv:1: missing column 'time_s'; the header has: subject, errors");
}

TEST(Csv, NumbersAreStrict) {
  const CsvTable table =
      parse_csv("time_s,errors\nabc,1.5\nnan,-2\n1e999,+4\n,7\n3.0x,9\n", "trials.csv");
  const std::size_t time = table.column("time_s");
  const std::size_t errors = table.column("errors");
  EXPECT_EQ(error_of([&] { table.number(0, time); }),
            "trials.csv:2: column 'time_s': not a number: 'abc'");
  EXPECT_EQ(error_of([&] { table.number(1, time); }),
            "trials.csv:3: column 'time_s': not a finite number: 'nan'");
  EXPECT_EQ(error_of([&] { table.number(2, time); }),
            "trials.csv:4: column 'time_s': not a number: '1e999'");  // out of range
  EXPECT_EQ(error_of([&] { table.number(3, time); }),
            "trials.csv:5: column 'time_s': not a number: ''");
  EXPECT_EQ(error_of([&] { table.number(4, time); }),
            "trials.csv:6: column 'time_s': not a number: '3.0x'");
  EXPECT_EQ(error_of([&] { table.integer(0, errors); }),
            "trials.csv:2: column 'errors': not an integer: '1.5'");
  EXPECT_EQ(table.integer(1, errors), -2);
  EXPECT_EQ(table.integer(2, errors), 4);
}

TEST(Csv, FailHelpersNameTheLineAndColumn) {
  const CsvTable table = parse_csv("a,b\n1,2\n", "f.csv");
  EXPECT_EQ(error_of([&] { table.fail(0, 1, "must be positive"); }),
            "f.csv:2: column 'b': must be positive");
  EXPECT_EQ(error_of([&] { table.fail_row(0, "duplicate"); }), "f.csv:2: duplicate");
}

TEST(Csv, MalformedTextIsRefusedWithItsLine) {
  EXPECT_EQ(parse_error(""), "t.csv:1: empty file: no header row");
  EXPECT_EQ(parse_error("# only a comment\n\n"), "t.csv:1: empty file: no header row");
  EXPECT_EQ(parse_error("a,b\n1,2\n3\n"), "t.csv:3: row has 1 field, the header has 2");
  EXPECT_EQ(parse_error("a,b\n1,2,3\n"), "t.csv:2: row has more than 2 fields, the header has 2");
  EXPECT_EQ(parse_error("a,,c\n"), "t.csv:1: header field 2 is empty: every column needs a name");
  EXPECT_EQ(parse_error("a,b,a\n"), "t.csv:1: column 'a' appears twice in the header");
  EXPECT_EQ(parse_error("a,b\n\"1,2\n"),
            "t.csv:2: column 'a': unterminated quoted field (a quoted field may not span lines)");
  EXPECT_EQ(parse_error("a,b\n\"1\"x,2\n"), "t.csv:2: column 'a': text after the closing quote");
  EXPECT_EQ(parse_error("a,b\n1,2\"3\n"),
            "t.csv:2: column 'b': '\"' inside an unquoted field '2\"3' (quote the whole field)");
  // A comment after the header is a record like any other, here a ragged one.
  EXPECT_EQ(parse_error("a,b\n# note\n"), "t.csv:2: row has 1 field, the header has 2");
}

TEST(Csv, HostileBytesAreRefused) {
  EXPECT_NE(parse_error(std::string("a,b\n1,\0\n", 8)).find("t.csv:2: NUL byte"),
            std::string::npos);
  const std::string long_line = "a\n" + std::string(kMaxTextLineBytes + 1, '1') + "\n";
  EXPECT_NE(parse_error(long_line).find("t.csv:2: line is longer than"), std::string::npos);
}

TEST(Csv, FieldsRoundTripThroughTheWriter) {
  EXPECT_EQ(csv_field("s01"), "s01");
  EXPECT_EQ(csv_field("a, b"), "\"a, b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field(" x"), "\" x\"");
  EXPECT_EQ(csv_field(""), "\"\"");
  const std::vector<std::string> names = {"plain", "a, b", "say \"hi\"", " padded ", ""};
  std::string text = "name\n";
  for (const std::string& name : names) text += csv_field(name) + "\n";
  const CsvTable table = parse_csv(text, "w.csv");
  ASSERT_EQ(table.row_count(), names.size());
  for (std::size_t row = 0; row < names.size(); ++row) EXPECT_EQ(table.text(row, 0), names[row]);
}

TEST(Csv, ReadsFilesWithACap) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "tava_csv_test_read.csv";
  std::ofstream(path) << "x,y\n1,2\n";
  const CsvTable table = read_csv(path.string());
  EXPECT_EQ(table.source(), path.string());
  EXPECT_DOUBLE_EQ(table.number(0, 1), 2.0);
  EXPECT_NE(error_of([&] { read_csv(path.string(), 4); }).find("larger than 4 bytes"),
            std::string::npos);
  std::filesystem::remove(path);
  EXPECT_NE(error_of([&] { read_csv(path.string()); }).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace tava
