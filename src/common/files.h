// Files: reading whole, writing atomically, content hashes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace qtree {

// The largest input file read (scenes, synthetic problems, plans, caches).
constexpr uintmax_t kMaxInputBytes = 256ull << 20;

// The bytes of a regular file of at most `max_bytes`; InputError naming it when it cannot be
// read, is not a regular file (a folder, a device or a FIFO is never opened: it could block)
// or is larger.
std::string ReadFile(const std::string& path, uintmax_t max_bytes = kMaxInputBytes);

// The same checks without reading: InputError unless `path` is a readable regular file of at
// most `max_bytes`.
void CheckInputFile(const std::string& path, uintmax_t max_bytes = kMaxInputBytes);

// Refuses (InputError) an output path whose folder does not exist, or that names something
// other than a regular file (a device, a FIFO, a folder is never replaced), before any work.
void CheckOutputFolder(const std::string& path);

// Writes a file atomically: `write` fills a temporary file of this process's own beside it,
// which is then renamed into place (readers never see half a file). InputError naming the
// path when it cannot be written; the temporary file is then removed. `suffix` ends the
// temporary file's name (a writer may pick its format by it).
void WriteAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& write,
                     const std::string& suffix = "");

// Writes a text file atomically.
void WriteText(const std::string& path, const std::string& text);

// FNV-1a over bytes, continuing from `h`.
uint64_t Fnv1a(const std::string& bytes, uint64_t h = 1469598103934665603ull);

// A hash as 16 hex digits.
std::string Hex(uint64_t h);

}  // namespace qtree
