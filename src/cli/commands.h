// The qtree command line: argument parsing and the mapping of results to exit codes.
#pragma once

#include <string>
#include <vector>

namespace qtree::cli {

// Runs the qtree command line with argv-style arguments; returns the process exit code
// (0 success, 1 no solution, 2 bad input or usage). Never throws.
int Run(int argc, char** argv);

}  // namespace qtree::cli
