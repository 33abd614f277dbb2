#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_export(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("export", err); }

}  // namespace parkmap::cli
