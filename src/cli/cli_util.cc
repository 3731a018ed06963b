// Helpers shared by the command families.
#include "cli/cli_util.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "common/error.h"

namespace qtree::cli {

namespace fs = std::filesystem;

std::string Joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

void CheckOutputFolder(const std::string& path) {
  if (path.empty()) throw InputError("an output path is empty");
  const fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path() && !fs::is_directory(p.parent_path(), ec)) {
    throw InputError({InputProblem{path, 0, 0, "output folder does not exist"}});
  }
  // a device, a FIFO or a folder is never replaced by a file
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st)) {
    throw InputError({InputProblem{path, 0, 0, "exists and is not a regular file: refusing to replace it"}});
  }
}

void WriteText(const std::string& path, const std::string& text) {
  CheckOutputFolder(path);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::ofstream f(tmp);
  f << text;
  f.close();
  if (!f) {
    fs::remove(tmp);
    throw InputError({InputProblem{path, 0, 0, "cannot write file"}});
  }
  fs::rename(tmp, path);
}

void WritePngInPlace(const render::Image& image, const std::string& path) {
  CheckOutputFolder(path);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + ".png";
  render::WritePng(image, tmp);
  fs::rename(tmp, path);
}

}  // namespace qtree::cli
