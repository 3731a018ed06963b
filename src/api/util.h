// Helpers of the API's operations: output files, names, timers, other programs.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "common/files.h"
#include "render/renderer.h"

namespace qtree::api {

// The names joined by a separator ("O3 -> O5", "O1 + O2").
std::string Joined(const std::vector<std::string>& names, const char* separator);

// A length or an angle rounded to a millionth (a micrometre, a microradian), as plans and
// trajectories are written: the same figures on every machine that computes them alike.
double Micro(double x);
std::vector<double> Micro(const std::vector<double>& v);

// Writes a PNG atomically (a temporary file renamed into place).
void WritePngInPlace(const render::Image& image, const std::string& path);

// The full path of a program found on PATH, or "" when there is none.
std::string FindProgram(const std::string& name);

// Runs a program with these arguments (argv[0] its path) without a shell and waits for it;
// returns its exit code (-1 when it could not run or ended by a signal).
int RunProgram(const std::vector<std::string>& argv);

// Seconds since construction.
class Stopwatch {
 public:
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace qtree::api
