// Fuzz target: an oracle cache file, loaded by the synthetic paper_n5 oracle (which must then
// still answer). Never trusted blindly: a cache of other content is ignored.
#include <cstdint>

#include "fuzz_util.h"
#include "taskplan/synthetic_oracle.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const qtree::taskplan::SyntheticOracle proto = qtree::taskplan::SyntheticOracle::FromFile(
      std::string(QTREE_DATA_DIR) + "/scenes/synthetic/paper_n5.yaml");
  const std::string path = qtree::fuzz::WriteInput(data, size, ".json");
  qtree::taskplan::SyntheticOracle oracle(proto);
  oracle.LoadCache(path);
  oracle.Ask({}, "T");
  return 0;
}
