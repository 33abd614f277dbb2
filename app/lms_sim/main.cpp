// parkmap-lms-sim: a simulated SICK LMS 2xx on a pseudo-terminal (lms_sim_cli.h).
#include <csignal>
#include <iostream>

#include "app/lms_sim/lms_sim_cli.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);
  return parkmap::lms_sim::run_lms_sim(std::vector<std::string>(argv + 1, argv + argc), std::cout,
                                       std::cerr, g_stop);
}
