// The feasibility oracle's counting and caching.
#include "taskplan/oracle.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace qtree::taskplan {

namespace {
using nlohmann::json;
constexpr const char* kCacheFormat = "qtree-oracle-cache";
}  // namespace

std::string FeasibilityOracle::Key(const Sequence& relocated, const std::string& object) {
  std::string key;
  for (const std::string& s : relocated) key += s + ",";
  return key + "|" + object;
}

Answer FeasibilityOracle::Ask(const Sequence& relocated, const std::string& object) {
  const std::string key = Key(relocated, object);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    asked_[key] = true;
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
  }
  Answer answer = DoAsk(relocated, object);
  std::lock_guard<std::mutex> lock(mutex_);
  ++computed_calls_;
  cache_.emplace(key, answer);
  return answer;
}

int FeasibilityOracle::computed_calls() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return computed_calls_;
}

int FeasibilityOracle::distinct_queries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(asked_.size());
}

void FeasibilityOracle::ResetCounts() {
  std::lock_guard<std::mutex> lock(mutex_);
  asked_.clear();
  computed_calls_ = 0;
}

int FeasibilityOracle::LoadCache(const std::string& path) {
  std::ifstream in(path);
  if (!in) return 0;
  std::map<std::string, Answer> loaded;
  try {
    const json j = json::parse(in);
    if (j.at("format") != kCacheFormat || j.at("version") != kCacheVersion) {
      std::fprintf(stderr, "warning: %s: oracle cache of another format version; rebuilding it\n",
                   path.c_str());
      return 0;
    }
    if (j.at("content_hash") != ContentHash()) {
      std::fprintf(stderr, "warning: %s: oracle cache is for other content; rebuilding it\n",
                   path.c_str());
      return 0;
    }
    for (const json& e : j.at("answers")) {
      Answer a;
      a.feasible = e.at("feasible").get<bool>();
      a.reason = e.at("reason").get<std::string>();
      a.blockers = e.at("blockers").get<std::vector<std::vector<std::string>>>();
      loaded[Key(e.at("sequence").get<Sequence>(), e.at("object").get<std::string>())] = a;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: %s: oracle cache is corrupt (%s); rebuilding it\n",
                 path.c_str(), e.what());
    return 0;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [k, a] : loaded) cache_[k] = a;
  return static_cast<int>(loaded.size());
}

void FeasibilityOracle::SaveCache(const std::string& path) const {
  json j;
  j["format"] = kCacheFormat;
  j["version"] = kCacheVersion;
  j["content_hash"] = ContentHash();
  j["answers"] = json::array();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [key, a] : cache_) {
      const size_t bar = key.rfind('|');
      Sequence seq;
      std::string part;
      for (size_t i = 0; i < bar; ++i) {
        if (key[i] == ',') {
          seq.push_back(part);
          part.clear();
        } else {
          part += key[i];
        }
      }
      j["answers"].push_back({{"sequence", seq},
                              {"object", key.substr(bar + 1)},
                              {"feasible", a.feasible},
                              {"reason", a.reason},
                              {"blockers", a.blockers}});
    }
  }
  const std::string tmp = path + ".tmp";
  std::ofstream out(tmp);
  out << j.dump() << "\n";
  out.close();
  if (out) std::filesystem::rename(tmp, path);
}

}  // namespace qtree::taskplan
