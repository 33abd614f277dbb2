#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/params_json.h"

namespace parkmap::cli {

// parkmap params --defaults | --check FILE | --table
int cmd_params(const Argv& argv, std::ostream& out, std::ostream&) {
  Args args(argv, {"check"}, {"defaults", "table"});
  if (auto file = args.value("check")) {
    const Params p = load_params_file(*file);  // throws InputError listing every problem
    out << params_to_json(p).dump(2) << "\n";
    return kExitOk;
  }
  if (args.flag("table")) {
    // Markdown table for the README (generated so it cannot drift from Params).
    out << "| name | unit | default | range | meaning |\n|---|---|---|---|---|\n";
    for (const auto& r : describe_params()) {
      out << "| `" << r.name << "` | " << r.unit << " | " << r.default_value << " | ";
      if (r.type == "bool") {
        out << "true/false";
      } else {
        out << r.min << " .. " << r.max;
      }
      out << " | " << r.doc << " |\n";
    }
    return kExitOk;
  }
  if (!args.flag("defaults")) throw UsageError("expected --defaults, --table or --check FILE");
  out << params_to_json(Params{}).dump(2) << "\n";
  return kExitOk;
}

}  // namespace parkmap::cli
