#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_eval(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("eval", err); }

}  // namespace parkmap::cli
