// The options: validation, files and JSON, all from each struct's one list of fields.
#include "api/options.h"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "common/error.h"
#include "common/files.h"
#include "common/yaml_reader.h"
#include "taskplan/qtree.h"

namespace qtree::api {

namespace {

// Reads each field present in a YAML map; records a problem per wrong value and unknown key.
template <class Options>
class YamlFieldReader {
 public:
  YamlFieldReader(const YAML::Node& map, Options* options, ProblemList* problems)
      : map_(map), options_(options), problems_(problems) {}

  template <class C, class T>
  void operator()(const char* name, T C::*member, const char*) {
    known_.insert(name);
    const YAML::Node value = map_[name];
    if (!value.IsDefined()) return;
    T parsed{};
    if (!Parse(value, &parsed)) {
      int line = 0, column = 0;
      MarkOf(value, &line, &column);
      problems_->Add(line, column, std::string(name) + ": expected " + Expected(parsed));
      return;
    }
    options_->*member = parsed;
  }

  // Records the keys no field has.
  void Unknown() const {
    for (const auto& entry : map_) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
      if (known_.count(key) == 0) {
        int line = 0, column = 0;
        MarkOf(entry.first, &line, &column);
        std::string all;
        for (const std::string& k : known_) all += (all.empty() ? "" : ", ") + k;
        problems_->Add(line, column, "unknown option '" + key.substr(0, 64) + "' (expected one of " + all + ")");
      }
    }
  }

 private:
  static bool Parse(const YAML::Node& n, bool* out) {
    if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false")) return false;
    *out = n.Scalar() == "true";
    return true;
  }
  static bool Parse(const YAML::Node& n, std::string* out) {
    if (!n.IsScalar()) return false;
    *out = n.Scalar();
    return true;
  }
  static bool Parse(const YAML::Node& n, double* out) {
    if (!n.IsScalar()) return false;
    try {
      *out = n.as<double>();
    } catch (const YAML::Exception&) {
      return false;
    }
    return std::isfinite(*out);
  }
  static bool Parse(const YAML::Node& n, int* out) {
    double d = 0.0;
    if (!Parse(n, &d) || d != std::floor(d) || std::fabs(d) > 2e9) return false;
    *out = static_cast<int>(d);
    return true;
  }
  static bool Parse(const YAML::Node& n, uint64_t* out) {
    if (!n.IsScalar() || n.Scalar().empty() || n.Scalar().size() > 19) return false;
    for (char c : n.Scalar()) {
      if (c < '0' || c > '9') return false;
    }
    *out = std::stoull(n.Scalar());
    return true;
  }
  static bool Parse(const YAML::Node& n, std::vector<std::string>* out) {
    if (!n.IsSequence()) return false;
    out->clear();
    for (const auto& item : n) {
      if (!item.IsScalar()) return false;
      out->push_back(item.Scalar());
    }
    return true;
  }
  static const char* Expected(bool) { return "true or false"; }
  static const char* Expected(const std::string&) { return "a string"; }
  static const char* Expected(double) { return "a finite number"; }
  static const char* Expected(int) { return "an integer"; }
  static const char* Expected(uint64_t) { return "a non-negative integer"; }
  static const char* Expected(const std::vector<std::string>&) { return "a list of strings"; }

  YAML::Node map_;
  Options* options_;
  ProblemList* problems_;
  std::set<std::string> known_;
};

// Writes each field into a JSON object.
template <class Options>
struct JsonFieldWriter {
  const Options& options;
  nlohmann::ordered_json* out;
  template <class C, class T>
  void operator()(const char* name, T C::*member, const char*) {
    (*out)[name] = options.*member;
  }
};

// Throws OptionError naming `option` (a field) unless ok.
void Check(bool ok, const char* option, const char* expected) {
  if (!ok) throw OptionError(option, expected);
}

// The policy a name gives, as an option's error when it names none.
taskplan::Policy PolicyOf(const char* option, const std::string& name) {
  try {
    return taskplan::ParsePolicy(name);
  } catch (const InputError&) {
    throw OptionError(option, "expected rnd, lrnd, hlrnd, heg, bheg or search, got '" + name.substr(0, 64) + "'");
  }
}

void CheckFidelity(double adjudicate_band, double reference_step) {
  Check(adjudicate_band >= 0.0 && adjudicate_band <= 1.0, "adjudicate_band", "expected 0 (off) to 1");
  Check(reference_step >= 1e-5 && reference_step <= 0.01, "reference_step", "expected 1e-05 to 0.01 s");
}

}  // namespace

void PlanOptions::Validate() const {
  taskplan::QTreeOptions o;
  o.policy = PolicyOf("policy", policy);
  Check(max_episodes >= 1, "max_episodes", "expected at least 1");
  Check(beta >= 0.0, "beta", "expected a non-negative threshold");
  Check(steady_episodes >= 1, "steady_episodes", "expected at least 1");
  o.seed = seed;
  o.max_episodes = max_episodes;
  o.beta = beta;
  o.steady_episodes = steady_episodes;
  if (o.policy != taskplan::Policy::kSearch) o.Validate();  // the paper's fixed figures (alpha, gamma, ...)
  Check(steady_test == "nodes" || steady_test == "qbar", "steady_test", "expected nodes or qbar");
  Check(rnd_reading == "frontier" || rnd_reading == "walk", "rnd_reading", "expected frontier or walk");
  Check(update_order == "backward" || update_order == "forward", "update_order", "expected backward or forward");
  Check(analysis_batches == "auto" || analysis_batches == "level" || analysis_batches == "prefix" ||
            analysis_batches == "children",
        "analysis_batches", "expected auto, level, children or prefix");
  Check(tree_depth >= 1 && tree_depth <= 64, "tree_depth", "expected 1 to 64");
  Check(!lazy || o.policy != taskplan::Policy::kSearch, "lazy",
        "for the Q-Tree policies (the search proves lazily already: proof)");
  Check(proof == "lazy" || proof == "physics", "proof", "expected lazy or physics");
  Check(oracle_threads >= 1 && oracle_threads <= 64, "oracle_threads", "expected 1 to 64");
  CheckFidelity(adjudicate_band, reference_step);
  Check(robust >= 0 && robust <= 1000, "robust", "expected 0 (none) to 1000 worlds");
  Check(min_success >= 0.0 && min_success <= 1.0, "min_success", "expected a share from 0 (none) to 1");
  Check(min_success == 0.0 || (robust > 0 && o.policy == taskplan::Policy::kSearch && proof == "lazy" && !no_physics),
        "min_success", "needs --robust K and the search's lazy proof on a scene with physics");
  Check(time_limit >= 0.0 && time_limit <= 1e7, "time_limit", "expected 0 (none) to 1e7 s");
  Check(memory_limit == 0.0 || (memory_limit >= 1.0 && memory_limit <= 1e7), "memory_limit",
        "expected 0 (none) or 1 to 1e7 MB");
  Check(!count_optimal || o.policy == taskplan::Policy::kSearch, "count_optimal", "only with the search policy");
}

void BenchOptions::Validate() const {
  PlanOptions search = *this;
  search.count_optimal = false;
  search.Validate();
  Check(runs >= 1 && runs <= 100000, "runs", "expected 1 to 100000");
  Check(threads >= 0 && threads <= 256, "threads", "expected 0 (all cores) to 256");
  Check(!policies.empty(), "policies", "expected at least one policy");
  for (const std::string& p : policies) PolicyOf("policies", p);
}

void RenderOptions::Validate() const {
  Check(fps >= 1 && fps <= 120, "fps", "expected 1 to 120");
  Check(width >= 16 && width <= 4096, "width", "expected 16 to 4096 pixels");
  Check(height >= 16 && height <= 4096, "height", "expected 16 to 4096 pixels");
  Check(threads >= 1 && threads <= 16, "threads", "expected 1 to 16");
}

void FidelityOptions::Validate() const {
  Check(finest >= 1e-5 && finest <= 0.01, "finest", "expected a step of 1e-05 to 0.01 s");
  Check(oracle_threads >= 1 && oracle_threads <= 64, "oracle_threads", "expected 1 to 64");
  CheckFidelity(adjudicate_band, reference_step);
}

void RelocateOptions::Validate() const {
  Check(record_fps >= 0 && record_fps <= 120, "record_fps", "expected 0 to 120");
  CheckFidelity(adjudicate_band, reference_step);
}

template <class Options>
void ReadOptionsText(const std::string& text, const std::string& label, Options* options) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({InputProblem{label, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg}});
  }
  ProblemList problems(label);
  if (!root.IsMap()) {
    int line = 0, column = 0;
    MarkOf(root, &line, &column);
    problems.Add(std::max(line, 0), std::max(column, 0), "expected a map of option names to values");
    problems.ThrowIfAny();
  }
  Options read = *options;
  YamlFieldReader<Options> reader(root, &read, &problems);
  Options::Fields(reader);
  reader.Unknown();
  problems.ThrowIfAny();
  try {
    read.Validate();
  } catch (const OptionError& e) {
    // named as the file names it, at its key when the file gave it
    int line = -1, column = -1;
    for (const auto& entry : root) {
      if (entry.first.IsScalar() && entry.first.Scalar() == e.option()) MarkOf(entry.first, &line, &column);
    }
    throw InputError({InputProblem{label, line + 1, column + 1, e.option() + ": " + e.expected()}});
  } catch (const InputError& e) {
    throw InputError({InputProblem{label, 0, 0, e.what()}});
  }
  *options = read;
}

template <class Options>
void ReadOptionsFile(const std::string& path, Options* options) {
  ReadOptionsText(ReadFile(path), path, options);
}

template <class Options>
std::string OptionsToJson(const Options& options) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  JsonFieldWriter<Options> writer{options, &j};
  Options::Fields(writer);
  return j.dump(2);
}

void TrajectoryOptions::Validate() const {
  if (!(rate > 0.0) || !std::isfinite(rate)) throw InputError("--rate: expected a positive number of samples per second");
}

template void ReadOptionsFile(const std::string&, PlanOptions*);
template void ReadOptionsFile(const std::string&, BenchOptions*);
template void ReadOptionsFile(const std::string&, RenderOptions*);
template void ReadOptionsFile(const std::string&, RelocateOptions*);
template void ReadOptionsFile(const std::string&, FidelityOptions*);
template void ReadOptionsFile(const std::string&, TrajectoryOptions*);
template void ReadOptionsText(const std::string&, const std::string&, PlanOptions*);
template void ReadOptionsText(const std::string&, const std::string&, BenchOptions*);
template void ReadOptionsText(const std::string&, const std::string&, RenderOptions*);
template void ReadOptionsText(const std::string&, const std::string&, RelocateOptions*);
template void ReadOptionsText(const std::string&, const std::string&, FidelityOptions*);
template std::string OptionsToJson(const PlanOptions&);
template std::string OptionsToJson(const BenchOptions&);
template std::string OptionsToJson(const RenderOptions&);
template std::string OptionsToJson(const RelocateOptions&);
template std::string OptionsToJson(const FidelityOptions&);
template std::string OptionsToJson(const TrajectoryOptions&);

}  // namespace qtree::api
