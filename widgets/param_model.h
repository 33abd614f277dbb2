#pragma once
// ParamModel: the flat, indexable view of Params that the parameter panel edits. Built by
// walking Params::visit_groups (the same visit() the JSON and README use), so every parameter
// appears with its range, unit and meaning and none can be forgotten. Values are clamped to
// their FieldSpec range. Not thread-safe (UI thread); hand copies of params() to the worker.
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/field_spec.h"
#include "core/pipeline/params.h"

namespace parkmap {

struct ParamField {
  enum class Type { kDouble, kInt, kBool };
  std::string group;  // "histogram"
  std::string name;   // "sigma_distance_m"
  Type type = Type::kDouble;
  FieldSpec spec;
  std::string dotted() const { return group + "." + name; }
};

// What a change to a group requires of the pipeline (issue 5): detection parameters re-detect
// the current scan at once; SLAM, map, landmark-kind and tree parameters re-run the log from the
// start.
enum class ParamEffect { kRedetect, kRerunLog };
ParamEffect effect_of_group(const std::string& group);

class ParamModel {
 public:
  explicit ParamModel(const Params& params = Params{});

  const std::vector<ParamField>& fields() const { return fields_; }
  const Params& params() const { return params_; }
  void set_params(const Params& params) { params_ = params; }

  std::optional<int> find(const std::string& dotted) const;
  // The value of field i as a double (bool: 0 or 1, int: exact).
  double value(int i) const;
  // Sets field i to v clamped to its range (rounded for ints); returns whether it changed.
  bool set_value(int i, double v);
  // The default value of field i.
  double default_value(int i) const;

 private:
  Params params_;
  std::vector<ParamField> fields_;
};

// The slider of a field: `slider_steps` positions above 0; linear over the range, or
// logarithmic when the range spans two decades or more (e.g. 0.01..2 m). Ints with a small
// range get one position per value.
int slider_steps(const ParamField& f);
int slider_from_value(const ParamField& f, double v);
double value_from_slider(const ParamField& f, int pos);

}  // namespace parkmap
