// Checked reading of YAML input.
#include "common/yaml_reader.h"

#include <map>

#include <cmath>

#include "common/files.h"

namespace qtree {

YAML::Node LoadYamlFile(const std::string& path) {
  const std::string text = ReadFile(path);
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({InputProblem{path, e.mark.line + 1, e.mark.column + 1,
                                   "YAML syntax error: " + e.msg}});
  }
}

MapReader::MapReader(const YAML::Node& node, std::string what, ProblemList* problems)
    : node_(node), what_(std::move(what)), problems_(problems) {
  if (!node_.IsMap()) {
    ok_ = false;
    if (node_.Mark().is_null()) {
      problems_->Add(0, 0, what_ + ": expected a map of keys");  // an empty document: its first line
    } else {
      ProblemAt(node_, what_ + ": expected a map of keys");
    }
    return;
  }
  // YAML forbids a key twice in one map; yaml-cpp would take one of them silently
  std::map<std::string, int> first_line;
  for (const auto& entry : node_) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
    const int line = entry.first.Mark().line + 1;
    auto [it, fresh] = first_line.emplace(key, line);
    if (!fresh) {
      ProblemAt(entry.first, what_ + "." + key.substr(0, 64) + ": given twice (first on line " +
                                 std::to_string(it->second) + ")");
    }
  }
}

bool MapReader::Has(const std::string& key) const { return ok_ && node_[key].IsDefined(); }

void MapReader::ProblemAt(const YAML::Node& node, const std::string& message) {
  int line, column;
  MarkOf(node, &line, &column);
  problems_->Add(line, column, message);
}

void MapReader::Problem(const std::string& key, const std::string& message) {
  if (Has(key)) {
    ProblemAt(node_[key], what_ + "." + key + ": " + message);
  } else {
    ProblemAt(node_, what_ + "." + key + ": " + message);
  }
}

YAML::Node MapReader::Child(const std::string& key, bool required) {
  if (!ok_) return YAML::Node(YAML::NodeType::Undefined);
  used_.insert(key);
  YAML::Node child = node_[key];
  if (!child.IsDefined() && required) Problem(key, "missing required key");
  return child;
}

std::optional<double> MapReader::ReadNumber(const YAML::Node& value, const std::string& key) {
  double x;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, x)) {
    ProblemAt(value, what_ + "." + key + ": expected a number");
    return std::nullopt;
  }
  if (!std::isfinite(x)) {
    ProblemAt(value, what_ + "." + key + ": expected a finite number, got " + value.Scalar());
    return std::nullopt;
  }
  return x;
}

double MapReader::Number(const std::string& key, double fallback) {
  return Number(key, fallback, false);
}

double MapReader::Number(const std::string& key, double fallback, bool optional) {
  YAML::Node value = Child(key, !optional);
  if (!value.IsDefined()) return fallback;
  return ReadNumber(value, key).value_or(fallback);
}

int MapReader::Integer(const std::string& key, int fallback) {
  return Integer(key, fallback, false);
}

int MapReader::Integer(const std::string& key, int fallback, bool optional) {
  YAML::Node value = Child(key, !optional);
  if (!value.IsDefined()) return fallback;
  int x;
  if (!value.IsScalar() || !YAML::convert<int>::decode(value, x)) {
    ProblemAt(value, what_ + "." + key + ": expected an integer");
    return fallback;
  }
  return x;
}

std::string MapReader::String(const std::string& key, const std::string& fallback) {
  return String(key, fallback, false);
}

std::string MapReader::String(const std::string& key, const std::string& fallback,
                              bool optional) {
  YAML::Node value = Child(key, !optional);
  if (!value.IsDefined()) return fallback;
  if (!value.IsScalar() || value.Scalar().empty()) {
    ProblemAt(value, what_ + "." + key + ": expected a non-empty string");
    return fallback;
  }
  return value.Scalar();
}

bool MapReader::Bool(const std::string& key, bool fallback) {
  YAML::Node value = Child(key, false);
  if (!value.IsDefined()) return fallback;
  bool x;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, x)) {
    ProblemAt(value, what_ + "." + key + ": expected true or false");
    return fallback;
  }
  return x;
}

std::vector<double> MapReader::Numbers(const std::string& key, size_t count) {
  return Numbers(key, std::vector<double>(count, 0.0), false);
}

std::vector<double> MapReader::Numbers(const std::string& key, std::vector<double> fallback,
                                       bool optional) {
  YAML::Node value = Child(key, !optional);
  if (!value.IsDefined()) return fallback;
  const size_t count = fallback.size();
  if (!value.IsSequence() || value.size() != count) {
    ProblemAt(value, what_ + "." + key + ": expected a list of " + std::to_string(count) +
                         " numbers");
    return fallback;
  }
  std::vector<double> out(count);
  bool good = true;
  for (size_t i = 0; i < count; ++i) {
    std::optional<double> x = ReadNumber(value[i], key);
    if (x) out[i] = *x; else good = false;
  }
  return good ? out : fallback;
}

void MapReader::Finish() {
  if (!ok_) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>("");
    if (used_.count(key) == 0) {
      ProblemAt(entry.first, what_ + ": unknown key '" + key + "'");
    }
  }
}

}  // namespace qtree
