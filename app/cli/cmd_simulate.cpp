#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_simulate(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("simulate", err); }

}  // namespace parkmap::cli
