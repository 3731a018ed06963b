// Helpers shared by the command families.
#include "cli/cli_util.h"

#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace qtree::cli {

namespace fs = std::filesystem;

std::string Joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

void CheckOutputFolder(const std::string& path) {
  const fs::path p(path);
  if (p.has_parent_path() && !fs::is_directory(p.parent_path())) {
    throw InputError({InputProblem{path, 0, 0, "output folder does not exist"}});
  }
}

void WriteText(const std::string& path, const std::string& text) {
  CheckOutputFolder(path);
  const std::string tmp = path + ".tmp";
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
  const std::string tmp = path + ".tmp.png";
  render::WritePng(image, tmp);
  fs::rename(tmp, path);
}

}  // namespace qtree::cli
