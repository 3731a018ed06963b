// Checked reading of YAML input: typed values, unknown and missing keys, all problems at once.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/error.h"

namespace qtree {

// Parses a YAML file; a syntax error or an unreadable file throws InputError with its place.
YAML::Node LoadYamlFile(const std::string& path);

// Reads the keys of one YAML map, recording every problem in a ProblemList.
// Call Finish() after the last read to report keys that were never asked for.
class MapReader {
 public:
  // `what` names the map in messages ("table", "obstacle 'O1'").
  MapReader(const YAML::Node& node, std::string what, ProblemList* problems);

  bool ok() const { return ok_; }
  bool Has(const std::string& key) const;
  const YAML::Node& node() const { return node_; }

  // Required values: record a problem and return the fallback when absent or wrong.
  double Number(const std::string& key, double fallback = 0.0);
  int Integer(const std::string& key, int fallback = 0);
  std::string String(const std::string& key, const std::string& fallback = "");
  std::vector<double> Numbers(const std::string& key, size_t count);
  // Optional values: the default when absent, a problem when present but wrong.
  double Number(const std::string& key, double fallback, bool optional);
  int Integer(const std::string& key, int fallback, bool optional);
  std::string String(const std::string& key, const std::string& fallback, bool optional);
  std::vector<double> Numbers(const std::string& key, std::vector<double> fallback, bool optional);
  bool Bool(const std::string& key, bool fallback);
  // A sub-node, marked as used; an undefined node when absent (recorded if required).
  YAML::Node Child(const std::string& key, bool required);

  // Records a problem at a key's place (or the map's place when the key is absent).
  void Problem(const std::string& key, const std::string& message);
  // Records a problem at a node's place.
  void ProblemAt(const YAML::Node& node, const std::string& message);

  // Records one problem per key that was present but never read.
  void Finish();

 private:
  std::optional<double> ReadNumber(const YAML::Node& value, const std::string& key);

  YAML::Node node_;
  std::string what_;
  ProblemList* problems_;
  std::set<std::string> used_;
  bool ok_ = true;
};

// Place of a node, 0-based line and column as yaml-cpp gives them (-1 when unknown).
inline void MarkOf(const YAML::Node& node, int* line, int* column) {
  const YAML::Mark mark = node.Mark();
  *line = mark.line;
  *column = mark.column;
}

}  // namespace qtree
