// The hand's control during a move: the fingers closed on an object and held, the grip left
// to settle, the fingers opened; the seam another gripper's control takes the place of.
#pragma once

#include <set>
#include <string>

#include "sim/world.h"

namespace qtree::motion {

// The fingers of a world's arm (its description's drives: the Jaco2's three, the Panda's one
// coupled pair), for one move. Fingers held are released when the hand goes (whichever way the
// move ends).
class Hand {
 public:
  explicit Hand(sim::World& world) : world_(world) {}
  ~Hand() { Release(); }
  Hand(const Hand&) = delete;
  Hand& operator=(const Hand&) = delete;

  // Closes the fingers on `object` to `to` (the drives' target: rad or m) in `seconds`; with
  // `stiffness` > 0 holds them there (the description's hold_first as soon as it touches it).
  void Close(const std::string& object, double to, double seconds, double stiffness);
  // Steps until the object stops moving in the hand: 0.2 s at least, 2 s at most.
  void Settle(const std::string& object);
  // Releases the held fingers and opens them from where they are in `seconds`.
  void Open(double seconds);
  // The finger bodies touching `object`.
  std::set<std::string> On(const std::string& object) const;

 private:
  void Hold(int k, double stiffness);
  bool held(int k) const { return held_.count(k) > 0; }
  void Release();

  sim::World& world_;
  std::set<int> held_;
};

}  // namespace qtree::motion
