#pragma once
// SIGINT/SIGTERM as a "stop" request for long-running commands (record, run --port): the
// command polls stop_requested() and finishes cleanly (outputs flushed, exit 0).
#include <signal.h>

#include <csignal>

namespace parkmap::cli {

namespace detail {
inline volatile std::sig_atomic_t g_stop_requested = 0;
inline void on_stop_signal(int) { g_stop_requested = 1; }
}  // namespace detail

inline bool stop_requested() { return detail::g_stop_requested != 0; }

// Installs the SIGINT/SIGTERM handlers for its lifetime, clearing any earlier request, and
// restores the previous handlers on destruction. One scope at a time (not thread-safe).
class StopSignalScope {
 public:
  StopSignalScope() {
    detail::g_stop_requested = 0;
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
