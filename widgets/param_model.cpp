#include "widgets/param_model.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace parkmap {

namespace {

struct Lister {
  std::vector<ParamField>* out;
  std::string current;
  template <class O>
  void group(const char* name, O& options) {
    current = name;
    options.visit(*this);
  }
  void add(const char* name, ParamField::Type t, const FieldSpec& s) {
    out->push_back({current, name, t, s});
  }
  void operator()(const char* n, double&, const FieldSpec& s) {
    add(n, ParamField::Type::kDouble, s);
  }
  void operator()(const char* n, int&, const FieldSpec& s) { add(n, ParamField::Type::kInt, s); }
  void operator()(const char* n, bool&, const FieldSpec& s) { add(n, ParamField::Type::kBool, s); }
};

// Visits the fields in order and applies `f` to the one with index `target`.
template <class F>
struct Accessor {
  int target;
  F f;
  int index = 0;
  template <class O>
  void group(const char*, O& options) {
    options.visit(*this);
  }
  template <class T>
  void operator()(const char*, T& value, const FieldSpec& spec) {
    if (index++ == target) f(value, spec);
  }
};

template <class F>
void access(Params& p, int i, F f) {
  Accessor<F> a{i, std::move(f)};
  p.visit_groups(a);
}

}  // namespace

ParamEffect effect_of_group(const std::string& group) {
  // The landmark kind (pipeline) and the tree extractor change what SLAM maps: re-run too.
  return group == "slam" || group == "mapping" || group == "pipeline" || group == "tree"
             ? ParamEffect::kRerunLog
             : ParamEffect::kRedetect;
}

ParamModel::ParamModel(const Params& params) : params_(params) {
  Params copy;
  Lister l{&fields_, {}};
  copy.visit_groups(l);
}

std::optional<int> ParamModel::find(const std::string& dotted) const {
  for (size_t i = 0; i < fields_.size(); ++i) {
    if (fields_[i].dotted() == dotted) return static_cast<int>(i);
  }
  return std::nullopt;
}

double ParamModel::value(int i) const {
  double out = 0.0;
  Params copy = params_;
  access(copy, i, [&](auto& v, const FieldSpec&) { out = static_cast<double>(v); });
  return out;
}

double ParamModel::default_value(int i) const {
  double out = 0.0;
  Params defaults;
  access(defaults, i, [&](auto& v, const FieldSpec&) { out = static_cast<double>(v); });
  return out;
}

bool ParamModel::set_value(int i, double v) {
  bool changed = false;
  access(params_, i, [&](auto& field, const FieldSpec& spec) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, bool>) {
      const bool b = v >= 0.5;
      changed = field != b;
      field = b;
    } else if constexpr (std::is_same_v<T, int>) {
      const int n = static_cast<int>(std::lround(std::clamp(v, spec.min, spec.max)));
      changed = field != n;
      field = n;
    } else {
      const double d = std::clamp(v, spec.min, spec.max);
      changed = field != d;
      field = d;
    }
  });
  return changed;
}

}  // namespace parkmap

namespace parkmap {

namespace {
bool log_scale(const ParamField& f) { return f.spec.min > 0.0 && f.spec.max / f.spec.min >= 100.0; }
}  // namespace

int slider_steps(const ParamField& f) {
  if (f.type == ParamField::Type::kBool) return 1;
  if (f.type == ParamField::Type::kInt && f.spec.max - f.spec.min <= 1000.0) {
    return static_cast<int>(f.spec.max - f.spec.min);
  }
  return 1000;
}

int slider_from_value(const ParamField& f, double v) {
  const int steps = slider_steps(f);
  const double lo = f.spec.min, hi = f.spec.max;
  if (f.type == ParamField::Type::kBool) return v >= 0.5 ? 1 : 0;
  if (!(hi > lo)) return 0;
  v = std::clamp(v, lo, hi);
  const double u = log_scale(f) ? std::log(v / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
  return static_cast<int>(std::lround(u * steps));
}

double value_from_slider(const ParamField& f, int pos) {
  const int steps = slider_steps(f);
  const double lo = f.spec.min, hi = f.spec.max;
  if (f.type == ParamField::Type::kBool) return pos > 0 ? 1.0 : 0.0;
  const double u = std::clamp(static_cast<double>(pos) / std::max(1, steps), 0.0, 1.0);
  const double v = log_scale(f) ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo);
  return f.type == ParamField::Type::kInt ? std::round(v) : v;
}

}  // namespace parkmap
