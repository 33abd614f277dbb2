// parkmap-lms-sim: a simulated SICK LMS 2xx (issue: live serial). Placeholder until then.
#include <cstring>
#include <iostream>

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0) {
      std::cout << "parkmap-lms-sim " << PARKMAP_VERSION << "\n";
      return 0;
    }
    if (std::strcmp(argv[i], "--help") == 0) {
      std::cout << "Usage: parkmap-lms-sim [--log FILE | --preset NAME] [--tty PATH]\n"
                   "(not implemented yet)\n";
      return 0;
    }
  }
  std::cerr << "parkmap-lms-sim: not implemented yet\n";
  return 1;
}
