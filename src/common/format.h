// printf-style formatting into a std::string.
#pragma once

#include <string>

namespace qtree {

// The text printf would print for `format` and the arguments.
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace qtree
