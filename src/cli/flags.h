// Command-line flags made from an options struct's fields (api/options.h): one flag per field,
// named after it (max_episodes: --max-episodes), with its help and default; `--options FILE`
// reads the same fields from YAML or JSON, and flags given on the command line override it.
#pragma once

#include <CLI/CLI.hpp>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "api/options.h"
#include "common/error.h"

namespace qtree::cli {

using qtree::FlagOf;  // the flag of a field ("max_episodes": "--max-episodes")

// The flags of one command over an options struct it fills; fields in `skip` get none.
template <class Options>
class Flags {
 public:
  Flags(CLI::App* cmd, std::set<std::string> skip = {}) : skip_(std::move(skip)) {
    Adder adder{this, cmd};
    Options::Fields(adder);
    cmd->add_option("--options", file_, "read these options from a YAML or JSON file (flags given override it)");
  }

  // The options: the file's (when --options is given) with the flags given over them. Throws
  // InputError for a bad file or value.
  Options Get() const {
    Options out = parsed_;
    if (!file_.empty()) {
      out = Options();
      api::ReadOptionsFile(file_, &out);
      Overrider o{this, &out};
      Options::Fields(o);
    }
    out.Validate();
    return out;
  }
  Options& parsed() { return parsed_; }

 private:
  struct Adder {
    Flags* self;
    CLI::App* cmd;
    template <class C, class T>
    void operator()(const char* name, T C::*member, const char* help) {
      if (self->skip_.count(name) > 0) return;
      T& value = self->parsed_.*member;
      CLI::Option* o = nullptr;
      if constexpr (std::is_same_v<T, bool>) {
        // the kinematic layer alone: --no-physics, or --kinematic
        o = cmd->add_flag(std::string(name) == "no_physics" ? FlagOf(name) + ",--kinematic" : FlagOf(name), value, help);
      } else {
        o = cmd->add_option(FlagOf(name), value, help)->capture_default_str();
      }
      self->given_[name] = o;
    }
  };
  struct Overrider {
    const Flags* self;
    Options* out;
    template <class C, class T>
    void operator()(const char* name, T C::*member, const char*) {
      auto it = self->given_.find(name);
      if (it != self->given_.end() && it->second->count() > 0) out->*member = self->parsed_.*member;
    }
  };

  std::set<std::string> skip_;
  Options parsed_;
  std::string file_;
  std::map<std::string, CLI::Option*> given_;
};

}  // namespace qtree::cli
