// Tests for yaml_reader.
#include "common/yaml_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"
#include "test_util.h"

namespace qtree {
namespace {

// The problems a reading recorded (none: an empty list).
std::vector<InputProblem> ProblemsOf(const ProblemList& list) {
  try {
    list.ThrowIfAny();
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

// Every problem of one map at once, each at its own line: a wrong type, a missing key, a key
// never read; the good values read as written, the bad ones fall back.
TEST(MapReader, EveryProblemOfAMapIsReportedAtItsLine) {
  const YAML::Node node = YAML::Load("a: 1.5\nb: oops\nc: 3\nextra: 1\n");
  ProblemList problems("s.yaml");
  MapReader r(node, "table", &problems);
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r.Number("a"), 1.5);
  EXPECT_DOUBLE_EQ(r.Number("b", 7.0), 7.0);  // wrong: the fallback
  EXPECT_EQ(r.Integer("c"), 3);
  EXPECT_DOUBLE_EQ(r.Number("missing", 2.0), 2.0);
  r.Finish();
  const std::vector<InputProblem> p = ProblemsOf(problems);
  ASSERT_EQ(p.size(), 3u);
  for (const InputProblem& q : p) EXPECT_EQ(q.file, "s.yaml");
  EXPECT_EQ(p[0].line, 2);  // b's value
  EXPECT_NE(p[0].message.find("b"), std::string::npos) << p[0].message;
  EXPECT_NE(p[1].message.find("missing"), std::string::npos) << p[1].message;
  EXPECT_EQ(p[2].line, 4);  // the key nobody read
  EXPECT_NE(p[2].message.find("extra"), std::string::npos) << p[2].message;
}

// Optional values keep their default when absent and are refused when present but wrong; a
// list of numbers must have its count; a flag must be a flag.
TEST(MapReader, OptionalValuesKeepTheirDefaultUnlessWrong) {
  const YAML::Node node = YAML::Load("size: [1, 2]\nflag: yes-ish\nrate: 250\n");
  ProblemList problems("o.yaml");
  MapReader r(node, "stpik", &problems);
  EXPECT_DOUBLE_EQ(r.Number("absent", 0.25, true), 0.25);
  EXPECT_DOUBLE_EQ(r.Number("rate", 500.0, true), 250.0);
  EXPECT_EQ(r.Numbers("size", 3).size(), 3u);  // wrong count: a problem, and the fallback's length
  EXPECT_TRUE(r.Bool("flag", true));           // not a flag: a problem, the fallback
  r.Finish();
  const std::vector<InputProblem> p = ProblemsOf(problems);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].line, 1);
  EXPECT_NE(p[0].message.find("size"), std::string::npos) << p[0].message;
  EXPECT_EQ(p[1].line, 2);
  EXPECT_NE(p[1].message.find("flag"), std::string::npos) << p[1].message;
}

// A map that is not a map is one problem at its place, and nothing else is read from it.
TEST(MapReader, AListWhereAMapIsExpectedIsOneProblem) {
  const YAML::Node node = YAML::Load("- 1\n- 2\n");
  ProblemList problems("l.yaml");
  MapReader r(node, "robot", &problems);
  EXPECT_FALSE(r.ok());
  EXPECT_DOUBLE_EQ(r.Number("x", 4.0), 4.0);
  r.Finish();
  const std::vector<InputProblem> p = ProblemsOf(problems);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].message.find("robot"), std::string::npos) << p[0].message;
}

// A file that does not parse names itself and the line of the error.
TEST(LoadYamlFile, ASyntaxErrorNamesTheFileAndItsLine) {
  const std::string path =
      qtree::testing::WriteFile(qtree::testing::TempDir("yaml_reader") + "/bad.yaml", "a: 1\nb: [1, 2\nc: 3\n");
  try {
    LoadYamlFile(path);
    FAIL() << "a syntax error was read";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems()[0].file, path);
    EXPECT_GE(e.problems()[0].line, 2) << e.what();
  }
  EXPECT_THROW(LoadYamlFile(qtree::testing::TempDir("yaml_reader") + "/none.yaml"), InputError);
}

}  // namespace
}  // namespace qtree
