// The physics-backed feasibility oracle.
#include "oracle/physics_oracle.h"

#include "oracle/options_key.h"

#include "common/error.h"
#include "common/files.h"
#include "common/interrupt.h"
#include "oracle/record_json.h"
#include "scene/mjcf_composer.h"

#include <atomic>
#include <cstdio>
#include <thread>

namespace qtree::oracle {

namespace {

// An unambiguous key of a prefix: every name length-prefixed.
std::string PrefixKey(const taskplan::Sequence& s) {
  std::string k;
  for (const std::string& x : s) k += std::to_string(x.size()) + ":" + x;
  return k;
}

// The sequence back from its key.
taskplan::Sequence SequenceOfKey(const std::string& k) {
  taskplan::Sequence s;
  size_t at = 0;
  while (at < k.size()) {
    const size_t colon = k.find(':', at);
    const size_t n = std::stoul(k.substr(at, colon - at));
    s.push_back(k.substr(colon + 1, n));
    at = colon + 1 + n;
  }
  return s;
}

}  // namespace

int64_t PhysicsOracle::checks_remembered() const {
  int64_t n = 0;
  for (const Worker& w : workers_) n += w.relocator->check_memo().first;
  return n;
}

int64_t PhysicsOracle::checks_solved() const {
  int64_t n = 0;
  for (const Worker& w : workers_) n += w.relocator->check_memo().second;
  return n;
}

PhysicsOracle::PhysicsOracle(const scene::SceneSpec& scene, motion::RelocationOptions options, int threads)
    : scene_(scene), options_(options), threads_(std::max(1, threads)) {
  workers_.push_back(MakeWorker());
  after_[""] = Kept{workers_.front().world->Save(), 0};
  // a snapshot is mjData's main buffer (its constraint arrays grow with njmax squared: 3.8 MB
  // for scenario 1, 7.9 MB for scenario 3, 69 MB at 60 obstacles) and the state vectors, only
  // the vectors on the kinematic layer (nothing steps the physics after a prefix there); a
  // quarter of the memory limit holds them (1 GB without a limit)
  const mjModel* m = workers_.front().world->model();
  snapshot_bytes_ = sizeof(mjtNum) * static_cast<size_t>(3 * m->nv + m->nq + 6 * m->nbody + m->nu + m->na + 7 * m->nmocap);
  if (options_.physics) snapshot_bytes_ += static_cast<size_t>(workers_.front().world->data()->nbuffer) + sizeof(mjData);
  snapshot_budget_ = MemoryLimit() > 0.0 ? static_cast<size_t>(MemoryLimit() * 1024.0 * 1024.0 / 4.0)
                                         : (size_t{1} << 30);
  // everything the answers depend on: the model composed from the scene (every object, slot
  // and p_t,f, the arm model, the scene's defaults, its meshes) and every option; not the
  // scene file's bytes, so that editing its comments keeps its cache
  const scene::ComposedModel model = scene::ComposeMjcf(scene);
  uint64_t h = Fnv1a(model.xml);
  for (const auto& [name, bytes] : model.files) h = Fnv1a(bytes, Fnv1a(name, h));
  h = Fnv1a(SerializeOptions(options), h);
  if (scene.zone.keep_ways) h = Fnv1a(std::string("placement: keep_ways"), h);  // the slots' order
  h = Fnv1a(scene.Arm().Key(), h);  // the arm's description (its hand's figures among them)
  hash_ = "scene:" + Hex(h);
}

std::vector<std::string> PhysicsOracle::Obstacles() const {
  std::vector<std::string> names;
  for (const scene::ObjectSpec& o : scene_.obstacles) names.push_back(o.name);
  return names;
}

PhysicsOracle::Worker PhysicsOracle::MakeWorker() const {
  return Worker{std::make_unique<sim::World>(scene_), std::make_unique<motion::Relocator>(scene_, options_)};
}

bool PhysicsOracle::Cached(const std::string& key, sim::Snapshot* snapshot) {
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  auto it = after_.find(key);
  if (it == after_.end()) return false;
  it->second.used = ++uses_;
  if (snapshot != nullptr) *snapshot = it->second.snapshot;
  return true;
}

sim::Snapshot PhysicsOracle::SaveAfter(const sim::World& world) const {
  return options_.physics ? world.Save() : world.SaveState();
}

void PhysicsOracle::Store(const std::string& key, sim::Snapshot snapshot, motion::MotionRecord record) {
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  after_.emplace(key, Kept{std::move(snapshot), ++uses_});
  if (!record.empty()) records_.emplace(key, std::move(record));
  // past the budget: drop the least recently used (never the start's)
  while (after_.size() > 2 && after_.size() * snapshot_bytes_ > snapshot_budget_) {
    auto oldest = after_.end();
    for (auto it = after_.begin(); it != after_.end(); ++it) {
      if (!it->first.empty() && (oldest == after_.end() || it->second.used < oldest->second.used)) oldest = it;
    }
    after_.erase(oldest);
  }
}

nlohmann::json PhysicsOracle::MergeExtra(const nlohmann::json& on_disk) const {
  // the file's records, then this oracle's (the same moves: the same records), by key
  ExtraEntries merged;
  merged.Take(on_disk);
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  for (const auto& [key, record] : records_) {
    const taskplan::Sequence sequence = SequenceOfKey(key);
    merged.records[nlohmann::json(sequence).dump()] = RecordToJson(sequence, record);
  }
  for (const auto& [key, m] : margins_) {
    const taskplan::Sequence sequence = SequenceOfKey(key);
    merged.margins[nlohmann::json(sequence).dump()] = MarginsToJson(sequence, m);
  }
  return merged.ToJson();
}

nlohmann::json PhysicsOracle::ExtraOf(const std::vector<taskplan::Sequence>& sequences) const {
  nlohmann::json records = nlohmann::json::array();
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  nlohmann::json margins = nlohmann::json::array();
  for (const taskplan::Sequence& sequence : sequences) {
    auto it = records_.find(PrefixKey(sequence));
    if (it != records_.end()) records.push_back(RecordToJson(sequence, it->second));
    auto m = margins_.find(PrefixKey(sequence));
    if (m != margins_.end()) margins.push_back(MarginsToJson(sequence, m->second));
  }
  if (records.empty() && margins.empty()) return nullptr;
  nlohmann::json out = {{"records", std::move(records)}};
  if (!margins.empty()) out["margins"] = std::move(margins);
  return out;
}

void PhysicsOracle::LoadExtra(const nlohmann::json& extra) {
  if (!extra.is_object()) return;
  if (extra.contains("margins") && extra["margins"].is_array()) {
    std::lock_guard<std::mutex> lock(snapshots_mutex_);
    for (const nlohmann::json& j : extra["margins"]) {
      taskplan::Sequence sequence;
      motion::Margins m;
      if (MarginsFromJson(j, &sequence, &m)) margins_.emplace(PrefixKey(sequence), m);  // a malformed one: unknown
    }
  }
  if (!extra.contains("records") || !extra["records"].is_array()) return;
  const int nq = workers_.front().world->model()->nq;
  int refused = 0;
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  for (const nlohmann::json& j : extra["records"]) {
    taskplan::Sequence sequence;
    motion::MotionRecord record;
    if (!RecordFromJson(j, nq, &sequence, &record)) {
      ++refused;
      continue;
    }
    records_.emplace(PrefixKey(sequence), std::move(record));
  }
  if (refused > 0) std::fprintf(stderr, "warning: %d motion records in the cache are malformed; ignored\n", refused);
}

const motion::Margins* PhysicsOracle::MarginsOf(const taskplan::Sequence& sequence) const {
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  auto it = margins_.find(PrefixKey(sequence));
  return it == margins_.end() ? nullptr : &it->second;
}

int PhysicsOracle::adjudicated() const {
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  int n = 0;
  for (const auto& [key, m] : margins_) n += m.adjudicated;
  return n;
}

motion::Margins PhysicsOracle::WorstHeldMargins() const {
  motion::Margins worst;
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  for (const auto& [key, m] : margins_) {
    if (m.held) worst = motion::WorseOf(worst, m);
  }
  return worst;
}

const motion::MotionRecord* PhysicsOracle::RecordOf(const taskplan::Sequence& sequence) const {
  std::lock_guard<std::mutex> lock(snapshots_mutex_);
  auto it = records_.find(PrefixKey(sequence));
  return it == records_.end() ? nullptr : &it->second;
}

bool PhysicsOracle::Reach(Worker& worker, const taskplan::Sequence& prefix, std::string* why) {
  // the longest cached prefix, then relocate the rest in order
  size_t known = prefix.size();
  sim::Snapshot start;
  while (!Cached(PrefixKey(taskplan::Sequence(prefix.begin(), prefix.begin() + known)), &start)) --known;
  sim::World& world = *worker.world;
  world.Restore(start);
  for (size_t i = known; i < prefix.size(); ++i) {
    ++prefix_relocations_;
    const std::set<std::string> done(prefix.begin(), prefix.begin() + i);
    motion::Relocation r =
        worker.relocator->Relocate(world, prefix[i], motion::FreeDestinations(world, scene_, prefix[i], done));
    if (!r.feasible) {
      *why = prefix[i] + " cannot be relocated after the ones before it (" + motion::StatusName(r.status) + ")";
      return false;
    }
    Store(PrefixKey(taskplan::Sequence(prefix.begin(), prefix.begin() + i + 1)), SaveAfter(world), std::move(r.record));
  }
  return true;
}

PhysicsOracle::Outcome PhysicsOracle::Compute(Worker& worker, const taskplan::Sequence& relocated,
                                              const std::string& object) {
  Outcome out;
  std::string why;
  if (!Reach(worker, relocated, &why)) {
    out.prefix_infeasible = true;
    out.answer.reason = taskplan::kPrefixInfeasible;
    out.relocation.detail = why;
    return out;
  }
  sim::World& world = *worker.world;
  const std::set<std::string> moved(relocated.begin(), relocated.end());
  out.relocation = worker.relocator->Relocate(world, object, motion::FreeDestinations(world, scene_, object, moved), moved);
  const motion::Relocation& r = out.relocation;
  out.recorded = true;
  out.record.seconds = r.timing.total;
  out.record.feasible = r.feasible;
  out.record.refused_at = r.refused_at;
  out.record.grip = r.grip;
  out.answer.feasible = r.feasible;
  out.answer.reason = motion::StatusName(r.status);
  out.answer.blockers = r.blockers;
  if (r.margins.any()) {
    taskplan::Sequence asked = relocated;
    asked.push_back(object);
    std::lock_guard<std::mutex> lock(snapshots_mutex_);
    margins_[PrefixKey(asked)] = r.margins;
  }
  if (r.feasible) {
    taskplan::Sequence next = relocated;
    next.push_back(object);
    Store(PrefixKey(next), SaveAfter(world), out.relocation.record);
  }
  return out;
}

std::string PhysicsOracle::CallRecord::OutcomeName() const {
  if (feasible) return "feasible";
  switch (refused_at) {
    case motion::Stage::kCheck: return "refused_in_check";
    case motion::Stage::kPhysics: return "refused_in_physics";
    case motion::Stage::kNone:
    case motion::Stage::kPlanning: break;
  }
  return "refused_in_planning";
}

void PhysicsOracle::Keep(const Outcome& outcome) {
  last_ = outcome.relocation;
  last_prefix_infeasible_ = outcome.prefix_infeasible;
  if (outcome.recorded) calls_.push_back(outcome.record);
}

taskplan::Answer PhysicsOracle::DoAsk(const taskplan::Sequence& relocated, const std::string& object) {
  Outcome out = Compute(workers_.front(), relocated, object);
  Keep(out);
  return out.answer;
}

std::vector<taskplan::Answer> PhysicsOracle::DoAskMany(const std::vector<taskplan::Question>& questions) {
  const size_t n = questions.size();
  const size_t threads = std::min<size_t>(threads_, n);
  std::vector<Outcome> outcomes(n);
  if (threads <= 1) {
    for (size_t i = 0; i < n; ++i) outcomes[i] = Compute(workers_.front(), questions[i].relocated, questions[i].object);
  } else {
    while (workers_.size() < threads) workers_.push_back(MakeWorker());
    // every question writes only its own slot; the worlds start from the same snapshots, so
    // the answers do not depend on which thread computed them
    std::atomic<size_t> next{0};
    std::vector<std::exception_ptr> failed(threads);
    std::vector<std::thread> pool;
    for (size_t t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        try {
          for (size_t i; (i = next.fetch_add(1)) < n;) {
            outcomes[i] = Compute(workers_[t], questions[i].relocated, questions[i].object);
          }
        } catch (...) {
          failed[t] = std::current_exception();
          next = n;  // the others stop at their next question
        }
      });
    }
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : failed) {
      if (e) std::rethrow_exception(e);
    }
  }
  std::vector<taskplan::Answer> answers;
  for (const Outcome& o : outcomes) {
    Keep(o);
    answers.push_back(o.answer);
  }
  return answers;
}

}  // namespace qtree::oracle
