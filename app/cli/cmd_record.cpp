#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_record(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("record", err); }

}  // namespace parkmap::cli
