#pragma once
// ParamsUndo: the params before each applied tune result (Tools > Tune's Apply), so Undo goes
// back one step at a time. Plain values; GUI thread only (not thread-safe).
#include <optional>
#include <vector>

#include "core/pipeline/params.h"

namespace parkmap::studio {

class ParamsUndo {
 public:
  // Remembers `before`, the params an apply is about to replace.
  void push(const Params& before) { steps_.push_back(before); }
  bool can_undo() const { return !steps_.empty(); }
  size_t size() const { return steps_.size(); }
  // The params before the last apply (forgotten here); nullopt when there is none.
  std::optional<Params> pop() {
    if (steps_.empty()) return std::nullopt;
    Params p = steps_.back();
    steps_.pop_back();
    return p;
  }

 private:
  std::vector<Params> steps_;
};

}  // namespace parkmap::studio
