// Errors for bad input: every problem of a file, each with its place and what was expected.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace qtree {

// One problem found in an input file.
struct InputProblem {
  std::string file;      // path as given by the user
  int line = 0;          // 1-based line, 0 when unknown
  int column = 0;        // 1-based column, 0 when unknown
  std::string message;   // what is wrong and what was expected

  // "file:line:column: message" (line and column omitted when unknown).
  std::string ToString() const;
};

// Thrown for bad configuration or input; carries every problem found in one pass.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputProblem> problems);
  // A single problem without a place in a file (e.g. a bad command-line value).
  explicit InputError(const std::string& message);

  const std::vector<InputProblem>& problems() const { return problems_; }

 private:
  std::vector<InputProblem> problems_;
};

// A bad value of a named option (a field of an options struct, api/options.h). what() names it
// as the command line spells it ("--max-episodes: expected at least 1"); a caller that took it
// another way names it its own way from option() and expected() (a Python keyword, a key of an
// options file at its line).
class OptionError : public InputError {
 public:
  OptionError(std::string option, std::string expected);

  const std::string& option() const { return option_; }      // the field: "max_episodes"
  const std::string& expected() const { return expected_; }  // "expected at least 1"

 private:
  std::string option_, expected_;
};

// The command-line flag of an option ("max_episodes": "--max-episodes").
std::string FlagOf(const std::string& option);

// Collects problems while a file is checked, then throws them all at once.
class ProblemList {
 public:
  explicit ProblemList(std::string file) : file_(std::move(file)) {}

  // Records a problem at a 0-based line and column (as yaml-cpp's Mark gives them).
  void Add(int line0, int column0, const std::string& message);
  // Records a problem with no place.
  void Add(const std::string& message) { Add(-1, -1, message); }

  bool empty() const { return problems_.empty(); }
  const std::string& file() const { return file_; }
  // Throws InputError if any problem was recorded.
  void ThrowIfAny() const;

 private:
  std::string file_;
  std::vector<InputProblem> problems_;
};

// Longest name of an object, camera, scene or synthetic object.
constexpr size_t kMaxNameLength = 64;

// Whether `name` is 1 to kMaxNameLength letters, digits, '_' or '-', starting with a letter
// (such names are safe in MJCF, JSON keys, cache keys and file names).
bool IsValidName(const std::string& name);

// The same rule in words, for messages.
constexpr const char* kNameRule =
    "a name of 1 to 64 letters, digits, '_' or '-', starting with a letter";

// The exit codes of the qtree executable.
enum class ExitCode : int {
  kOk = 0,            // success
  kNoSolution = 1,    // the question has no solution (e.g. no feasible sequence)
  kBadInput = 2,      // bad input or usage
  kLimitReached = 3,  // stopped by --time-limit or --memory-limit (a partial result, if any)
};

}  // namespace qtree
