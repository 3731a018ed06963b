// Helpers shared by the tests: paths into the source tree and running the qtree executable.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>


namespace qtree::testing {

// A file under the data folder (scenes/, mjcf/, assets/): QTREE_DATA_DIR, else the source tree.
inline std::string DataPath(const std::string& relative) {
  const char* env = std::getenv("QTREE_DATA_DIR");
  return (std::filesystem::path(env != nullptr && *env != '\0' ? env : QTREE_DATA_DIR) / relative).string();
}

// A fresh temporary folder for one test: named after the running test and the process, so
// that tests running in parallel (ctest -j) never share one.
inline std::string TempDir(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "none";
  for (char& c : test) {
    if (c == '/') c = '_';
  }
  const auto dir = std::filesystem::temp_directory_path() /
                   ("qtree_test_" + test + "_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// A whole text file.
inline std::string ReadText(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

inline std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// A 6 x 4 x 10 cm box turned by `angle` (rad) about x, as an indexed OBJ: a scan a little off
// its file's axes.
inline std::string TiltedBoxObj(double angle) {
  const double box[8][3] = {{0, 0, 0}, {0.06, 0, 0}, {0.06, 0.04, 0}, {0, 0.04, 0},
                            {0, 0, 0.1}, {0.06, 0, 0.1}, {0.06, 0.04, 0.1}, {0, 0.04, 0.1}};
  std::string obj;
  for (const auto& v : box) {
    char line[96];
    std::snprintf(line, sizeof line, "v %.9f %.9f %.9f\n", v[0], std::cos(angle) * v[1] - std::sin(angle) * v[2],
                  std::sin(angle) * v[1] + std::cos(angle) * v[2]);
    obj += line;
  }
  return obj + "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Result of running the qtree executable.
struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `qtree ARGS` (the binary named by $QTREE_BIN) capturing both streams.
inline CommandResult RunQtree(const std::string& args, const std::string& tag) {
  const char* bin = std::getenv("QTREE_BIN");
  const std::string dir = TempDir("run_" + tag);
  const std::string out = dir + "/out", err = dir + "/err";
  const std::string cmd = std::string(bin ? bin : "qtree") + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace qtree::testing
