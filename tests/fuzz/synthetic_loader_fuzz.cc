// Fuzz target: a synthetic oracle file, loaded and, when valid, planned on by the search.
#include <cstdint>

#include "common/error.h"
#include "fuzz_util.h"
#include "taskplan/blocker_search.h"
#include "taskplan/synthetic_oracle.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = qtree::fuzz::WriteInput(data, size, ".yaml");
  try {
    qtree::taskplan::SyntheticOracle oracle = qtree::taskplan::SyntheticOracle::FromFile(path);
    qtree::taskplan::SearchOptions options;
    options.max_calls = 2000;
    options.max_states = 20000;
    qtree::taskplan::BlockerSearch(&oracle, options);
  } catch (const qtree::InputError&) {
  }
  return 0;
}
