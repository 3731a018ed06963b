// Interrupts.
#include "common/interrupt.h"

#include <atomic>
#include <csignal>
#include <string>

namespace qtree {

namespace {

std::atomic<int> pending{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler only stores into a lock-free atomic");

extern "C" void NoteSignal(int signal) {
  if (pending.exchange(signal) != 0) {
    // the second one: the usual ending, now
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("interrupted by ") + (signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal")),
      signal_(signal) {}

void InstallInterruptHandlers() {
  std::signal(SIGINT, NoteSignal);
  std::signal(SIGTERM, NoteSignal);
}

int PendingSignal() { return pending.load(std::memory_order_relaxed); }

void ThrowIfInterrupted() {
  if (const int s = PendingSignal(); s != 0) throw Interrupted(s);
}

}  // namespace qtree
