#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_eval_detect(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("eval-detect", err); }

}  // namespace parkmap::cli
