// Where a value sits in a JSON text, for messages that name file:line:column (nlohmann's JSON
// values do not keep their place in the text).
#pragma once

#include <cstddef>
#include <string>

namespace qtree {

// A 1-based line and column; 0 and 0 when unknown.
struct TextPosition {
  int line = 0;
  int column = 0;
};

// The line and column of byte `offset` of `text` (clamped to its end).
TextPosition PositionOfOffset(const std::string& text, size_t offset);

// The place of the value that the JSON pointer `pointer` ("/steps/0/positions", RFC 6901)
// names in `text`, which must be valid JSON; {0, 0} when the pointer names nothing. Scans
// without recursion, so any nesting is safe.
TextPosition PositionOfPointer(const std::string& text, const std::string& pointer);

// nlohmann's parse-error message without its "[json.exception...]" prefix and its own place,
// and with the bytes it quotes kept printable.
std::string CleanJsonError(const std::string& what);

}  // namespace qtree
