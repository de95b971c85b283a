#include "tava/io/line_reader.hpp"

#include <gtest/gtest.h>

#include "tava/core/error.hpp"

namespace tava {
namespace {

TEST(LineReader, NumbersLinesAndSkipsCommentsAndBlanks) {
  const std::string text = "# header\r\n\nFIELDS x y z\nDATA ascii\n1 2 3";
  LineReader reader(text, "cloud.pcd");
  const auto first = reader.next_content('#');
  ASSERT_TRUE(first);
  EXPECT_EQ(first->text, "FIELDS x y z");
  EXPECT_EQ(first->number, 3);
  EXPECT_EQ(reader.next()->text, "DATA ascii");
  std::vector<std::string_view> words;
  split_words(reader.next()->text, words);
  EXPECT_EQ(words, (std::vector<std::string_view>{"1", "2", "3"}));
  EXPECT_FALSE(reader.next());
}

TEST(LineReader, RefusesNulBytesAndOverlongLines) {
  const std::string with_nul("ok\nbad\0line\n", 12);
  LineReader reader(with_nul, "a.ply");
  reader.next();
  try {
    reader.next();
    FAIL() << "a NUL byte must be refused";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(std::string(error.what()).rfind("a.ply:2:", 0), 0U);
  }
  const std::string long_line(100, 'x');
  LineReader short_reader(long_line, "b.ply", 10);
  EXPECT_THROW(short_reader.next(), InputError);
}

TEST(LineReader, RequireTextRoomRefusesHostileCounts) {
  const std::string text = "POINTS 1000000000000\n1 2 3\n";
  LineReader reader(text, "c.pcd");
  reader.next();
  EXPECT_THROW(require_text_room(reader, 1000000000000ULL, 3, 1, "POINTS"), InputError);
  EXPECT_NO_THROW(require_text_room(reader, 1, 3, 1, "POINTS"));
}

}  // namespace
}  // namespace tava
