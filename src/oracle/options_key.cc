// The relocation options written out for the cache key.
#include "oracle/options_key.h"

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <type_traits>

namespace qtree::oracle {

namespace {

using nlohmann::ordered_json;

// Writes each field a struct's Fields() lists into a JSON object, nested structs as objects.
struct KeyWriter {
  ordered_json* j;
  template <class S, class T>
  void operator()(const char* name, T S::*member, const char* /*help*/) {
    (*j)[name] = Value(static_cast<const S*>(object)->*member);
  }
  const void* object;

  template <class T>
  static ordered_json Value(const T& x) {
    if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      return {x.x(), x.y(), x.z()};
    } else if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string> && !std::is_same_v<T, std::set<std::string>>) {
      return Of(x);
    } else {
      return x;
    }
  }
  template <class S>
  static ordered_json Of(const S& s) {
    ordered_json out = ordered_json::object();
    KeyWriter w{&out, &s};
    S::Fields(w);
    return out;
  }
};

}  // namespace

std::string SerializeOptions(const motion::RelocationOptions& o) {
  ordered_json j;
  j["answers_revision"] = motion::kAnswersRevision;
  const ordered_json fields = KeyWriter::Of(o);
  for (const auto& [name, value] : fields.items()) {
    if (name == "record_fps") continue;  // recording frames changes no answer
    // absent when off: the keys of caches made before adjudication stay
    if ((name == "adjudicate_band" || name == "reference_timestep") && !(o.adjudicate_band > 0.0)) continue;
    j[name] = value;
  }
  return j.dump();
}

}  // namespace qtree::oracle
