#pragma once
// SIGINT/SIGTERM as a "stop" request for long-running commands (record, run --port): the
// command polls stop_requested() and finishes cleanly (outputs flushed, exit 0).
#include <signal.h>

#include <atomic>
#include <csignal>

namespace parkmap::cli {

namespace detail {
// A lock-free atomic, not a volatile sig_atomic_t: the signal may land on another thread than
// the one polling stop_requested() (e.g. a command run on a worker thread), and only an atomic
// makes that hand-over defined (and visible to ThreadSanitizer). Lock-free atomics are
// async-signal-safe.
inline std::atomic<int> g_stop_requested{0};
static_assert(std::atomic<int>::is_always_lock_free);
inline void on_stop_signal(int) { g_stop_requested.store(1); }
}  // namespace detail

inline bool stop_requested() { return detail::g_stop_requested.load() != 0; }

// Installs the SIGINT/SIGTERM handlers for its lifetime, clearing any earlier request, and
// restores the previous handlers on destruction. One scope at a time (not thread-safe).
class StopSignalScope {
 public:
  StopSignalScope() {
    detail::g_stop_requested.store(0);
    struct sigaction sa {};
    sa.sa_handler = detail::on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignalScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignalScope(const StopSignalScope&) = delete;
  StopSignalScope& operator=(const StopSignalScope&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace parkmap::cli
