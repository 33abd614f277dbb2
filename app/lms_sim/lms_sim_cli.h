#pragma once
// The parkmap-lms-sim command line (main.cpp is only this call, so tests can run it):
//   parkmap-lms-sim [--log FILE | --preset NAME] [--tty PATH | --link PATH] [--variant 180x0.5]
//                   [--interlaced] [--corrupt-rate R] [--drop-rate R] [--garbage-rate R]
//                   [--nak-rate R] [--disconnect-after S] [--offline S]
//                   [--disconnect-mode power|unplug] [--seed N] [--scans N] [--no-baud-emulation]
// Without --tty it opens a pseudo-terminal and prints "pty: /dev/pts/N" on `out`; it serves
// until `stop` becomes true. Exit codes as the parkmap CLI (0, 1 usage, 2 bad input, 3 I/O).
#include <atomic>
#include <ostream>
#include <string>
#include <vector>

namespace parkmap::lms_sim {

int run_lms_sim(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err,
                const std::atomic<bool>& stop);

}  // namespace parkmap::lms_sim
