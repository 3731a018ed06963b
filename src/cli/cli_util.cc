// Helpers shared by the command families.
#include "cli/cli_util.h"

#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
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

std::string FindProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) {
      return candidate.string();
    }
    start = end + 1;
  }
  return "";
}

int RunProgram(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0].empty()) return -1;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace qtree::cli
