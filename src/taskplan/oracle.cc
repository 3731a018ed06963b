// The feasibility oracle's counting and caching.
#include "taskplan/oracle.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "common/error.h"
#include "common/files.h"
#include "common/interrupt.h"

namespace qtree::taskplan {

namespace {
using nlohmann::json;
constexpr const char* kCacheFormat = "qtree-oracle-cache";
}  // namespace

std::string FeasibilityOracle::Key(const Sequence& relocated, const std::string& object) {
  std::string key;
  for (const std::string& s : relocated) key += std::to_string(s.size()) + ":" + s;
  return key + "|" + std::to_string(object.size()) + ":" + object;
}

bool FeasibilityOracle::FeasibleForSet(const ObjectSet&, int) const {
  throw std::logic_error("FeasibleForSet on an oracle whose answers depend on the order");
}

Answer FeasibilityOracle::Ask(const Sequence& relocated, const std::string& object) {
  ThrowIfInterrupted();
  return AskMany({Question{relocated, object}}).front();
}

std::vector<Answer> FeasibilityOracle::AskMany(const std::vector<Question>& questions) {
  ThrowIfInterrupted();
  std::vector<Answer> out(questions.size());
  std::vector<Question> todo;         // distinct, not cached, in first-asked order
  std::map<std::string, size_t> slot;  // key -> index in todo
  std::vector<std::pair<size_t, size_t>> pending;  // (answer index, todo index)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t i = 0; i < questions.size(); ++i) {
      const std::string key = Key(questions[i].relocated, questions[i].object);
      asked_[key] = true;
      auto it = cache_.find(key);
      if (it != cache_.end()) {
        out[i] = it->second.answer;
        continue;
      }
      auto [at, fresh] = slot.emplace(key, todo.size());
      if (fresh) todo.push_back(questions[i]);
      pending.emplace_back(i, at->second);
    }
  }
  if (todo.empty()) return out;
  const std::vector<Answer> computed = DoAskMany(todo);
  std::lock_guard<std::mutex> lock(mutex_);
  for (size_t t = 0; t < todo.size(); ++t) {
    auto [it, fresh] = cache_.emplace(Key(todo[t].relocated, todo[t].object), Entry{todo[t], computed[t]});
    if (fresh) ++computed_calls_;
  }
  for (const auto& [i, t] : pending) out[i] = computed[t];
  return out;
}

std::vector<Answer> FeasibilityOracle::DoAskMany(const std::vector<Question>& questions) {
  std::vector<Answer> out;
  out.reserve(questions.size());
  for (const Question& q : questions) out.push_back(DoAsk(q.relocated, q.object));
  return out;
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

bool FeasibilityOracle::ReadCacheFile(const std::string& path, std::map<std::string, Entry>* loaded,
                                      bool warn, json* extra) const {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  CheckInputFile(path);  // a regular file of a sane size, or InputError
  std::ifstream in(path);
  if (!in) return false;
  auto warning = [&](const std::string& what) {
    if (warn) std::fprintf(stderr, "warning: %s: oracle cache %s; rebuilding it\n", path.c_str(), what.c_str());
    return false;
  };
  try {
    const json j = json::parse(in);
    if (j.at("format") != kCacheFormat || j.at("version") != kCacheVersion) {
      return warning("of another format version");
    }
    if (j.at("content_hash") != ContentHash()) return warning("is for other content");
    for (const json& e : j.at("answers")) {
      Entry entry;
      entry.question.relocated = e.at("sequence").get<Sequence>();
      entry.question.object = e.at("object").get<std::string>();
      entry.answer.feasible = e.at("feasible").get<bool>();
      entry.answer.reason = e.at("reason").get<std::string>();
      entry.answer.blockers = e.at("blockers").get<std::vector<std::vector<std::string>>>();
      (*loaded)[Key(entry.question.relocated, entry.question.object)] = entry;
    }
    if (extra != nullptr && j.contains("extra")) *extra = j.at("extra");
  } catch (const std::exception& e) {
    loaded->clear();
    return warning(std::string("is corrupt (") + e.what() + ")");
  }
  return true;
}

int FeasibilityOracle::LoadCache(const std::string& path) {
  std::map<std::string, Entry> loaded;
  json extra;
  if (!ReadCacheFile(path, &loaded, true, &extra)) return 0;
  if (!extra.is_null()) LoadExtra(extra);
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [k, entry] : loaded) cache_[k] = entry;
  return static_cast<int>(loaded.size());
}

void FeasibilityOracle::SaveCache(const std::string& path) const {
  // processes sharing the file take turns (an advisory lock beside it) and each adds its
  // answers to what the file holds, so that none is lost
  const std::string lock_path = path + ".lock";
  const int lock_fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT, 0644);
  if (lock_fd >= 0) ::flock(lock_fd, LOCK_EX);
  std::map<std::string, Entry> merged;
  json on_disk;
  ReadCacheFile(path, &merged, false, &on_disk);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [key, e] : cache_) merged[key] = e;
  }
  json j;
  j["format"] = kCacheFormat;
  j["version"] = kCacheVersion;
  j["content_hash"] = ContentHash();
  j["answers"] = json::array();
  for (const auto& [key, e] : merged) {
    j["answers"].push_back({{"sequence", e.question.relocated},
                            {"object", e.question.object},
                            {"feasible", e.answer.feasible},
                            {"reason", e.answer.reason},
                            {"blockers", e.answer.blockers}});
  }
  if (json extra = MergeExtra(on_disk); !extra.is_null()) j["extra"] = std::move(extra);
  // written atomically: readers never see half
  try {
    WriteText(path, j.dump() + "\n");
  } catch (const InputError&) {
    std::fprintf(stderr, "warning: %s: cannot write the oracle cache\n", path.c_str());
  }
  if (lock_fd >= 0) {
    ::flock(lock_fd, LOCK_UN);
    ::close(lock_fd);
  }
}

std::vector<std::pair<Question, Answer>> FeasibilityOracle::Answered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::pair<Question, Answer>> out;
  for (const auto& [key, entry] : cache_) {
    if (asked_.count(key) > 0) out.push_back({entry.question, entry.answer});
  }
  return out;
}

void FeasibilityOracle::ExtraEntries::Take(const nlohmann::json& extra) {
  if (!extra.is_object()) return;
  for (auto [key, into] : {std::pair{"records", &records}, std::pair{"margins", &margins}}) {
    if (!extra.contains(key) || !extra[key].is_array()) continue;
    for (const nlohmann::json& r : extra[key]) {
      if (r.is_object() && r.contains("sequence") && r["sequence"].is_array()) (*into)[r["sequence"].dump()] = r;
    }
  }
}

nlohmann::json FeasibilityOracle::ExtraEntries::ToJson() const {
  if (records.empty() && margins.empty()) return nullptr;
  nlohmann::json out = {{"records", nlohmann::json::array()}};
  for (const auto& [key, r] : records) out["records"].push_back(r);
  if (!margins.empty()) {
    out["margins"] = nlohmann::json::array();
    for (const auto& [key, m] : margins) out["margins"].push_back(m);
  }
  return out;
}

}  // namespace qtree::taskplan
