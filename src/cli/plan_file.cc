// Reading a plan file (qtree plan --out, or by hand) for rendering.
#include "cli/plan_file.h"

#include <algorithm>
#include <stdexcept>

#include "common/error.h"
#include "common/files.h"

namespace qtree::cli {

namespace {
constexpr int kMaxPlanDepth = 16;
}  // namespace

taskplan::Sequence ReadPlanFile(const std::string& path, const scene::SceneSpec& s, const std::string& scene_label,
                                nlohmann::ordered_json* out) {
  using nlohmann::ordered_json;
  const std::string text = ReadFile(path);
  ordered_json& plan = *out;
  try {
    // a plan is shallow: refuse deep nesting before it costs a deep recursion
    plan = ordered_json::parse(text, [](int depth, ordered_json::parse_event_t, ordered_json&) {
      if (depth > kMaxPlanDepth) throw std::runtime_error("nested deeper than " + std::to_string(kMaxPlanDepth));
      return true;
    });
  } catch (const std::exception& e) {
    throw InputError({InputProblem{path, 0, 0, std::string("not a JSON plan: ") + e.what()}});
  }
  if (!plan.contains("sequence") || !plan["sequence"].is_array() || plan["sequence"].empty()) {
    throw InputError({InputProblem{path, 0, 0, "expected a non-empty \"sequence\" of object names"}});
  }
  taskplan::Sequence sequence;
  std::vector<InputProblem> problems;
  for (const auto& x : plan["sequence"]) {
    if (!x.is_string() || s.Find(x.get<std::string>()) == nullptr) {
      const std::string what = x.is_string() ? "\"" + x.get<std::string>().substr(0, 64) + "\"" : std::string("a ") + x.type_name();
      problems.push_back({path, 0, 0, "\"sequence\" names " + what + ", not an object of " + scene_label});
    } else if (std::find(sequence.begin(), sequence.end(), x.get<std::string>()) != sequence.end()) {
      problems.push_back({path, 0, 0, "\"sequence\" names " + x.get<std::string>() + " twice"});
    } else {
      sequence.push_back(x.get<std::string>());
    }
  }
  // the recorded steps, when given: one per relocation, each with positions of 3 numbers
  if (plan.contains("steps")) {
    const ordered_json& steps = plan["steps"];
    if (!steps.is_array() || steps.size() > plan["sequence"].size()) {
      problems.push_back({path, 0, 0, "\"steps\": expected a list with one entry per relocation"});
    } else {
      for (size_t k = 0; k < steps.size(); ++k) {
        const std::string at = "\"steps\"[" + std::to_string(k) + "].positions";
        if (!steps[k].is_object() || !steps[k].contains("positions") || !steps[k]["positions"].is_object()) {
          problems.push_back({path, 0, 0, at + ": expected a map from object name to [x, y, z]"});
          continue;
        }
        for (const auto& [name, p] : steps[k]["positions"].items()) {
          const bool ok = p.is_array() && p.size() == 3 &&
                          std::all_of(p.begin(), p.end(), [](const ordered_json& v) { return v.is_number(); });
          if (!ok) problems.push_back({path, 0, 0, at + "." + name.substr(0, 64) + ": expected [x, y, z] in m"});
        }
      }
    }
  }
  if (!problems.empty()) throw InputError(problems);
  return sequence;
}

}  // namespace qtree::cli
