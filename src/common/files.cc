// Files.
#include "common/files.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/format.h"

namespace qtree {

namespace fs = std::filesystem;

void CheckInputFile(const std::string& path, uintmax_t max_bytes) {
  if (path.empty()) throw InputError("an input path is empty");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    throw InputError({InputProblem{path, 0, 0, "cannot open file for reading (" +
                                                    (ec ? ec.message() : std::string("no such file")) + ")"}});
  }
  if (!fs::is_regular_file(st)) {
    throw InputError({InputProblem{path, 0, 0, "expected a regular file (a folder, a device or a FIFO is not read)"}});
  }
  const uintmax_t size = fs::file_size(path, ec);
  if (ec || size > max_bytes) {
    throw InputError({InputProblem{path, 0, 0, ec ? "cannot read its size (" + ec.message() + ")"
                                                  : Format("%ju bytes; expected at most %ju", size, max_bytes)}});
  }
}

std::string ReadFile(const std::string& path, uintmax_t max_bytes) {
  CheckInputFile(path, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({InputProblem{path, 0, 0, "cannot open file for reading"}});
  std::stringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw InputError({InputProblem{path, 0, 0, "cannot read file"}});
  return bytes.str();
}

void CheckOutputFolder(const std::string& path) {
  if (path.empty()) throw InputError("an output path is empty");
  const fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path() && !fs::is_directory(p.parent_path(), ec)) {
    throw InputError({InputProblem{path, 0, 0, "output folder does not exist"}});
  }
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st)) {
    throw InputError({InputProblem{path, 0, 0, "exists and is not a regular file: refusing to replace it"}});
  }
}

void WriteAtomically(const std::string& path, const std::function<void(const std::string& tmp)>& write,
                     const std::string& suffix) {
  CheckOutputFolder(path);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + suffix;
  std::error_code ec;
  try {
    write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError({InputProblem{path, 0, 0, "cannot write file"}});
  }
}

void WriteText(const std::string& path, const std::string& text) {
  WriteAtomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) throw InputError({InputProblem{path, 0, 0, "cannot write file"}});
  });
}

uint64_t Fnv1a(const std::string& bytes, uint64_t h) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string Hex(uint64_t h) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace qtree
