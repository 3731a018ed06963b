// Errors for bad input.
#include "common/error.h"

#include <sstream>

namespace qtree {

std::string InputProblem::ToString() const {
  std::ostringstream out;
  if (!file.empty()) out << file << ":";
  if (line > 0) out << line << ":";
  if (column > 0) out << column << ":";
  if (!file.empty() || line > 0) out << " ";
  out << message;
  return out.str();
}

namespace {
std::string Join(const std::vector<InputProblem>& problems) {
  std::string text;
  for (const InputProblem& p : problems) {
    if (!text.empty()) text += "\n";
    text += p.ToString();
  }
  return text;
}
}  // namespace

InputError::InputError(std::vector<InputProblem> problems)
    : std::runtime_error(Join(problems)), problems_(std::move(problems)) {}

InputError::InputError(const std::string& message)
    : InputError(std::vector<InputProblem>{InputProblem{"", 0, 0, message}}) {}

std::string FlagOf(const std::string& option) {
  std::string flag = "--" + option;
  for (char& c : flag) {
    if (c == '_') c = '-';
  }
  return flag;
}

OptionError::OptionError(std::string option, std::string expected)
    : InputError(FlagOf(option) + ": " + expected), option_(std::move(option)), expected_(std::move(expected)) {}

void ProblemList::Add(int line0, int column0, const std::string& message) {
  const InputProblem p{file_, line0 + 1, column0 + 1, message};
  for (const InputProblem& q : problems_) {
    if (q.line == p.line && q.column == p.column && q.message == p.message) return;  // said already
  }
  problems_.push_back(p);
}

void ProblemList::ThrowIfAny() const {
  if (!problems_.empty()) throw InputError(problems_);
}

bool IsValidName(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength) return false;
  auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); };
  if (!letter(name[0])) return false;
  for (char c : name) {
    if (!letter(c) && !(c >= '0' && c <= '9') && c != '_' && c != '-') return false;
  }
  return true;
}

}  // namespace qtree
