#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_run(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("run", err); }

}  // namespace parkmap::cli
