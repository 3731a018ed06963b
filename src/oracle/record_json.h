// Motion records in the oracle's cache file: JSON with the coordinates as base64 float32.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "motion/relocation.h"

namespace qtree::oracle {

// The record of the move that relocated the last object of `sequence`.
nlohmann::json RecordToJson(const std::vector<std::string>& sequence, const motion::MotionRecord& record);

// Reads one back; false (nothing set) when the JSON is not a well-formed record: sizes that
// disagree, frames out of time order, coordinates that are not finite or addresses beyond `nq`.
bool RecordFromJson(const nlohmann::json& j, int nq, std::vector<std::string>* sequence,
                    motion::MotionRecord* record);

}  // namespace qtree::oracle
