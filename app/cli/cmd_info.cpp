#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_info(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("info", err); }

}  // namespace parkmap::cli
