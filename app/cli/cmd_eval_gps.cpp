#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_eval_gps(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("eval-gps", err); }

}  // namespace parkmap::cli
