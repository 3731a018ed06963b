// A set of objects as bits over their indices (obstacles 0..n-1, the target n).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace qtree::taskplan {

// A fixed-capacity bit set; every set of one problem has the same capacity.
class ObjectSet {
 public:
  ObjectSet() = default;
  explicit ObjectSet(int capacity) : words_((capacity + 63) / 64, 0) {}

  // The first 64 members as bits (bit i: object i); for sets of at most 64 objects.
  uint64_t FirstWord() const { return words_.empty() ? 0 : words_[0]; }
  void SetFirstWord(uint64_t w) {
    if (!words_.empty()) words_[0] = w;
  }

  void Insert(int i) { words_[i >> 6] |= uint64_t{1} << (i & 63); }
  void Erase(int i) { words_[i >> 6] &= ~(uint64_t{1} << (i & 63)); }
  bool Contains(int i) const { return (words_[i >> 6] >> (i & 63)) & 1; }
  // Whether every member of this set is in `other`.
  bool SubsetOf(const ObjectSet& other) const {
    for (size_t w = 0; w < words_.size(); ++w) {
      if ((words_[w] & ~other.words_[w]) != 0) return false;
    }
    return true;
  }
  bool Intersects(const ObjectSet& other) const {
    for (size_t w = 0; w < words_.size(); ++w) {
      if ((words_[w] & other.words_[w]) != 0) return true;
    }
    return false;
  }
  ObjectSet& operator|=(const ObjectSet& o) {
    for (size_t w = 0; w < words_.size(); ++w) words_[w] |= o.words_[w];
    return *this;
  }
  ObjectSet Minus(const ObjectSet& o) const {
    ObjectSet r = *this;
    for (size_t w = 0; w < words_.size(); ++w) r.words_[w] &= ~o.words_[w];
    return r;
  }
  int Count() const {
    int n = 0;
    for (uint64_t w : words_) n += __builtin_popcountll(w);
    return n;
  }
  bool Empty() const {
    for (uint64_t w : words_) {
      if (w != 0) return false;
    }
    return true;
  }
  // The members in increasing order.
  std::vector<int> Members() const {
    std::vector<int> out;
    for (size_t w = 0; w < words_.size(); ++w) {
      for (uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) {
        out.push_back(static_cast<int>(w * 64 + __builtin_ctzll(bits)));
      }
    }
    return out;
  }
  bool operator==(const ObjectSet& o) const { return words_ == o.words_; }
  bool operator<(const ObjectSet& o) const { return words_ < o.words_; }
  size_t Hash() const {
    uint64_t h = 1469598103934665603ull;
    for (uint64_t w : words_) h = (h ^ w) * 1099511628211ull;
    return static_cast<size_t>(h);
  }

 private:
  std::vector<uint64_t> words_;
};

struct ObjectSetHash {
  size_t operator()(const ObjectSet& s) const { return s.Hash(); }
};

}  // namespace qtree::taskplan
