// Places of JSON values in their text (for file:line:column in messages), and the input files
// read: regular files of a bounded size only.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "common/error.h"
#include "common/files.h"
#include "common/json_position.h"
#include "test_util.h"

namespace qtree {
namespace {

const char* kPlan = R"({
  "sequence": ["O3", "O5",
               "target"],
  "steps": [
    {"object": "O3", "positions": {"a/b": [1, 2, 3], "O5": "no"}},
    {"object": "O5", "positions": {}}
  ],
  "note": "a \"quoted\" ] } string"
})";

TEST(JsonPosition, PointsAtTheValueAPointerNames) {
  const std::string t = kPlan;
  const TextPosition seq = PositionOfPointer(t, "/sequence");
  EXPECT_EQ(seq.line, 2);
  EXPECT_EQ(seq.column, 15);
  const TextPosition third = PositionOfPointer(t, "/sequence/2");
  EXPECT_EQ(third.line, 3);
  EXPECT_EQ(third.column, 16);
  const TextPosition o5 = PositionOfPointer(t, "/steps/0/positions/O5");
  EXPECT_EQ(o5.line, 5);
  EXPECT_EQ(o5.column, static_cast<int>(t.find("\"no\"") - t.rfind('\n', t.find("\"no\""))));
  // "~1" is "/" in a pointer token
  EXPECT_EQ(PositionOfPointer(t, "/steps/0/positions/a~1b").line, 5);
  EXPECT_EQ(PositionOfPointer(t, "/steps/1").line, 6);
  // after a string holding brackets and quotes
  EXPECT_EQ(PositionOfPointer(t, "/note").line, 8);
  EXPECT_EQ(PositionOfPointer(t, "").line, 1);
}

TEST(JsonPosition, NamesNothingForAMissingValue) {
  const std::string t = kPlan;
  EXPECT_EQ(PositionOfPointer(t, "/nope").line, 0);
  EXPECT_EQ(PositionOfPointer(t, "/sequence/3").line, 0);
  EXPECT_EQ(PositionOfPointer(t, "/sequence/x").line, 0);
  EXPECT_EQ(PositionOfPointer(t, "/sequence/0/deeper").line, 0);
  EXPECT_EQ(PositionOfPointer(t, "no-slash").line, 0);
  // deep nesting costs no recursion
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  EXPECT_EQ(PositionOfPointer(deep, "/0/0/0").column, 4);
  EXPECT_EQ(PositionOfPointer(deep, "/1").line, 0);
}

TEST(JsonPosition, CountsLinesAndColumnsOfAnOffset) {
  const TextPosition p = PositionOfOffset("ab\ncd\n", 4);
  EXPECT_EQ(p.line, 2);
  EXPECT_EQ(p.column, 2);
  EXPECT_EQ(PositionOfOffset("ab", 100).column, 3);  // clamped to the end
  EXPECT_EQ(CleanJsonError("[json.exception.parse_error.101] parse error at line 1, column 1: syntax error \x01"),
            "syntax error ?");
}

TEST(Files, ReadsOnlyRegularFilesOfABoundedSize) {
  const std::string dir = qtree::testing::TempDir("read_file");
  const std::string fifo = dir + "/fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // a FIFO would block a read: refused without opening it
  try {
    ReadFile(fifo);
    ADD_FAILURE() << "a FIFO was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a regular file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadFile(dir), InputError);                // a folder
  EXPECT_THROW(ReadFile(dir + "/missing"), InputError);   // nothing there
  EXPECT_THROW(ReadFile(""), InputError);
  const std::string loop = dir + "/loop";
  std::filesystem::remove(loop);
  std::filesystem::create_symlink(loop, loop);
  EXPECT_THROW(ReadFile(loop), InputError);               // a symlink to itself
  const std::string small = dir + "/small";
  WriteText(small, "0123456789");
  EXPECT_EQ(ReadFile(small), "0123456789");
  try {
    ReadFile(small, 9);
    ADD_FAILURE() << "a file over the limit was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("10 bytes; expected at most 9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace qtree
