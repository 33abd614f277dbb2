// parkmap: the command-line tool. All logic lives in run_cli() and the cmd_*.cpp files.
#include <iostream>

#include "app/cli/commands.h"

int main(int argc, char** argv) {
  return parkmap::cli::run_cli(parkmap::cli::Argv(argv + 1, argv + argc), std::cout, std::cerr);
}
