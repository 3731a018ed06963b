// Ctrl-C and kill: the signal is noted, and long work stops at its next check point by throwing
// Interrupted, so that what it computed is saved and what it was writing is not left half done.
#pragma once

#include <stdexcept>

namespace qtree {

// Thrown at a check point after SIGINT or SIGTERM.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Notes SIGINT and SIGTERM from now on (a second one ends the process at once, as usual).
void InstallInterruptHandlers();

// The signal noted (0: none).
int PendingSignal();

// Throws Interrupted when a signal was noted. Cheap: long loops call it every step.
void ThrowIfInterrupted();

}  // namespace qtree
