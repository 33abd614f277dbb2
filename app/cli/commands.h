#pragma once
// The `parkmap` subcommands. Each lives in cmd_<name>.cpp, takes the arguments after its name,
// writes results to `out`, messages to `err`, and returns an exit code (args.h). Usage errors
// throw UsageError; bad input InputError; I/O failures IoError (main maps them to 1, 2, 3).
#include <iosfwd>
#include <string>
#include <vector>

namespace parkmap::cli {

using Argv = std::vector<std::string>;

struct Command {
  const char* name;
  const char* synopsis;  // one line for `parkmap --help`
  int (*run)(const Argv& args, std::ostream& out, std::ostream& err);
  const char* details = nullptr;  // more for `parkmap <cmd> --help` (what it computes), or none
};

// All commands in the order `--help` lists them.
const std::vector<Command>& commands();

// Runs `parkmap <argv...>` (argv without the program name) and returns the exit code.
int run_cli(const Argv& argv, std::ostream& out, std::ostream& err);

int cmd_info(const Argv&, std::ostream&, std::ostream&);
int cmd_simulate(const Argv&, std::ostream&, std::ostream&);
int cmd_detect(const Argv&, std::ostream&, std::ostream&);
int cmd_eval_detect(const Argv&, std::ostream&, std::ostream&);
int cmd_run(const Argv&, std::ostream&, std::ostream&);
int cmd_eval(const Argv&, std::ostream&, std::ostream&);
int cmd_eval_traj(const Argv&, std::ostream&, std::ostream&);
int cmd_eval_gps(const Argv&, std::ostream&, std::ostream&);
int cmd_export(const Argv&, std::ostream&, std::ostream&);
int cmd_inspect(const Argv&, std::ostream&, std::ostream&);
int cmd_record(const Argv&, std::ostream&, std::ostream&);
int cmd_convert(const Argv&, std::ostream&, std::ostream&);
int cmd_params(const Argv&, std::ostream&, std::ostream&);
int cmd_diff(const Argv&, std::ostream&, std::ostream&);
int cmd_bays(const Argv&, std::ostream&, std::ostream&);
int cmd_tune(const Argv&, std::ostream&, std::ostream&);

// Prints "parkmap <cmd>: not implemented yet" and returns kExitUsage (placeholder for
// subcommands whose issue is still open).
int not_implemented(const char* name, std::ostream& err);

}  // namespace parkmap::cli
