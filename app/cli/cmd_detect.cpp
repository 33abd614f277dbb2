#include <ostream>

#include "app/cli/commands.h"

namespace parkmap::cli {

int cmd_detect(const Argv&, std::ostream&, std::ostream& err) { return not_implemented("detect", err); }

}  // namespace parkmap::cli
