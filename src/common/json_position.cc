// Places of JSON values in their text.
#include "common/json_position.h"

#include <cctype>
#include <vector>

namespace qtree {

namespace {

size_t SkipSpace(const std::string& t, size_t i) {
  while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) ++i;
  return i;
}

// Past the string starting at t[i] == '"'; its text (escapes other than \" and \\ kept as
// written: keys are compared with the pointer's tokens, which are plain names here).
size_t SkipString(const std::string& t, size_t i, std::string* out) {
  ++i;
  while (i < t.size() && t[i] != '"') {
    if (t[i] == '\\' && i + 1 < t.size()) {
      const char next = t[i + 1];
      if (out != nullptr) {
        if (next == '"' || next == '\\' || next == '/') {
          out->push_back(next);
        } else {
          out->append(t, i, 2);
        }
      }
      i += 2;
      continue;
    }
    if (out != nullptr) out->push_back(t[i]);
    ++i;
  }
  return i < t.size() ? i + 1 : i;
}

// Past the value starting at t[i] (after white space), by counting brackets outside strings.
size_t SkipValue(const std::string& t, size_t i) {
  int depth = 0;
  while (i < t.size()) {
    const char c = t[i];
    if (c == '"') {
      i = SkipString(t, i, nullptr);
      if (depth == 0) return i;
      continue;
    }
    if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      if (depth == 0) return i;  // the end of the enclosing container: an empty value
      if (--depth == 0) return i + 1;
    } else if (depth == 0 && (c == ',' || c == ' ' || c == '\n' || c == '\r' || c == '\t')) {
      return i;  // the end of a number or literal
    }
    ++i;
  }
  return i;
}

std::vector<std::string> Tokens(const std::string& pointer) {
  std::vector<std::string> out;
  for (size_t i = 0; i < pointer.size();) {
    if (pointer[i] != '/') return {};
    std::string token;
    for (++i; i < pointer.size() && pointer[i] != '/'; ++i) {
      if (pointer[i] == '~' && i + 1 < pointer.size() && (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
        token.push_back(pointer[i + 1] == '0' ? '~' : '/');
        ++i;
      } else {
        token.push_back(pointer[i]);
      }
    }
    out.push_back(token);
  }
  return out;
}

// The start of member `key` of the object at t[i] == '{', or npos.
size_t Member(const std::string& t, size_t i, const std::string& key) {
  i = SkipSpace(t, i + 1);
  while (i < t.size() && t[i] == '"') {
    std::string name;
    i = SkipSpace(t, SkipString(t, i, &name));
    if (i >= t.size() || t[i] != ':') return std::string::npos;
    const size_t value = SkipSpace(t, i + 1);
    if (name == key) return value;
    i = SkipSpace(t, SkipValue(t, value));
    if (i < t.size() && t[i] == ',') i = SkipSpace(t, i + 1);
  }
  return std::string::npos;
}

// The start of element `index` of the array at t[i] == '[', or npos.
size_t Element(const std::string& t, size_t i, const std::string& index) {
  if (index.empty() || index.size() > 9) return std::string::npos;
  for (char c : index) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::string::npos;
  }
  const long want = std::stol(index);
  i = SkipSpace(t, i + 1);
  for (long k = 0; i < t.size() && t[i] != ']'; ++k) {
    if (k == want) return i;
    i = SkipSpace(t, SkipValue(t, i));
    if (i < t.size() && t[i] == ',') i = SkipSpace(t, i + 1);
  }
  return std::string::npos;
}

}  // namespace

TextPosition PositionOfOffset(const std::string& text, size_t offset) {
  TextPosition p{1, 1};
  const size_t end = offset < text.size() ? offset : text.size();
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

TextPosition PositionOfPointer(const std::string& text, const std::string& pointer) {
  size_t i = SkipSpace(text, 0);
  for (const std::string& token : Tokens(pointer)) {
    if (i >= text.size()) return {};
    if (text[i] == '{') {
      i = Member(text, i, token);
    } else if (text[i] == '[') {
      i = Element(text, i, token);
    } else {
      return {};
    }
    if (i == std::string::npos) return {};
  }
  if (!pointer.empty() && Tokens(pointer).empty()) return {};
  return PositionOfOffset(text, i);
}

std::string CleanJsonError(const std::string& what) {
  std::string s = what;
  if (const size_t bracket = s.find("] "); !s.empty() && s[0] == '[' && bracket != std::string::npos) {
    s = s.substr(bracket + 2);
  }
  if (const size_t colon = s.find(": "); s.rfind("parse error at line ", 0) == 0 && colon != std::string::npos) {
    s = s.substr(colon + 2);
  }
  std::string out;
  for (unsigned char c : s.substr(0, 200)) out.push_back(c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?');
  return out;
}

}  // namespace qtree
