#include "core/io/params_json.h"

#include <fstream>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

using nlohmann::json;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct Writer {
  json out = json::object();
  json* cur = nullptr;
  template <class O>
  void group(const char* name, O& options) {
    out[name] = json::object();
    cur = &out[name];
    options.visit(*this);
  }
  template <class T>
  void operator()(const char* name, T& value, const FieldSpec&) {
    (*cur)[name] = value;
  }
};

struct FieldNames {
  std::vector<std::string> names;
  template <class T>
  void operator()(const char* n, T&, const FieldSpec&) {
    names.emplace_back(n);
  }
};

struct GroupNames {
  std::vector<std::string> names;
  template <class O>
  void group(const char* n, O&) {
    names.emplace_back(n);
  }
};

struct Reader {
  const json& in;
  std::vector<std::string>& errors;
  const json* cur = nullptr;
  std::string prefix;

  template <class O>
  void group(const char* name, O& options) {
    cur = nullptr;
    if (!in.contains(name)) return;
    const json& g = in.at(name);
    if (!g.is_object()) {
      errors.push_back(std::string(name) + ": expected an object, got " + g.type_name());
      return;
    }
    cur = &g;
    prefix = std::string(name) + ".";
    // Unknown keys: collect the known names by a dry visit.
    FieldNames names;
    O copy = options;
    copy.visit(names);
    for (auto it = g.begin(); it != g.end(); ++it) {
      bool known = false;
      for (const auto& n : names.names) known = known || n == it.key();
      if (!known) errors.push_back(prefix + it.key() + ": unknown key");
    }
    options.visit(*this);
  }

  void operator()(const char* name, double& value, const FieldSpec& spec) {
    const json* v = find(name);
    if (!v) return;
    if (!v->is_number()) return type_error(name, "a number", *v);
    const double x = v->get<double>();
    if (x < spec.min || x > spec.max) return range_error(name, fmt(x), spec);
    value = x;
  }
  void operator()(const char* name, int& value, const FieldSpec& spec) {
    const json* v = find(name);
    if (!v) return;
    if (!v->is_number_integer()) return type_error(name, "an integer", *v);
    const int64_t x = v->get<int64_t>();
    if (static_cast<double>(x) < spec.min || static_cast<double>(x) > spec.max) {
      return range_error(name, std::to_string(x), spec);
    }
    value = static_cast<int>(x);
  }
  void operator()(const char* name, bool& value, const FieldSpec&) {
    const json* v = find(name);
    if (!v) return;
    if (!v->is_boolean()) return type_error(name, "true or false", *v);
    value = v->get<bool>();
  }

  const json* find(const char* name) const {
    if (!cur || !cur->contains(name)) return nullptr;
    return &cur->at(name);
  }
  void type_error(const char* name, const char* expected, const json& v) {
    errors.push_back(prefix + name + ": expected " + expected + ", got " + v.type_name() + " " +
                     v.dump());
  }
  void range_error(const char* name, const std::string& got, const FieldSpec& spec) {
    errors.push_back(prefix + name + ": " + got + " is out of range [" + fmt(spec.min) + ", " +
                     fmt(spec.max) + "]");
  }
};

struct Describer {
  std::vector<ParamInfo> rows;
  std::string prefix;
  template <class O>
  void group(const char* name, O& options) {
    prefix = std::string(name) + ".";
    options.visit(*this);
  }
  void add(const char* name, const char* type, std::string def, const FieldSpec& spec) {
    rows.push_back({prefix + name, spec.unit, type, spec.min, spec.max, std::move(def), spec.doc});
  }
  void operator()(const char* name, double& v, const FieldSpec& s) {
    add(name, "double", fmt(v), s);
  }
  void operator()(const char* name, int& v, const FieldSpec& s) {
    add(name, "int", std::to_string(v), s);
  }
  void operator()(const char* name, bool& v, const FieldSpec& s) {
    add(name, "bool", v ? "true" : "false", s);
  }
};

}  // namespace

json params_to_json(const Params& params) {
  Params copy = params;
  Writer w;
  copy.visit_groups(w);
  return w.out;
}

Params params_from_json(const json& j, std::vector<std::string>& errors, const Params& base) {
  Params p = base;
  if (!j.is_object()) {
    errors.push_back(std::string("(top level): expected an object, got ") + j.type_name());
    return p;
  }
  Reader r{j, errors, nullptr, {}};
  p.visit_groups(r);
  // Unknown groups.
  Params names_only;
  GroupNames groups;
  names_only.visit_groups(groups);
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const auto& n : groups.names) known = known || n == it.key();
    if (!known) errors.push_back(it.key() + ": unknown key");
  }
  return p;
}

Params load_params_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot open params file " + path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(Diagnostic{path, 0, static_cast<int64_t>(e.byte),
                                std::string("invalid JSON: ") + e.what()});
  } catch (const json::exception& e) {
    // E.g. out_of_range 406, a number too large for a double ("1e400"): it carries no
    // position, so report where the parser stopped (just past the offending value).
    in.clear();
    const int64_t at = static_cast<int64_t>(in.tellg());
    throw InputError(
        Diagnostic{path, 0, at > 0 ? at - 1 : 0, std::string("invalid JSON: ") + e.what()});
  }
  std::vector<std::string> errors;
  Params p = params_from_json(j, errors);
  if (!errors.empty()) {
    std::string msg = path + ": invalid parameters:";
    for (const auto& e : errors) msg += "\n  " + e;
    throw InputError(msg);
  }
  return p;
}

void save_params_file(const std::string& path, const Params& params) {
  write_file_atomically(path,
                        [&](std::ostream& out) { out << params_to_json(params).dump(2) << "\n"; });
}

std::vector<ParamInfo> describe_params(const Params& params) {
  Params copy = params;
  Describer d;
  copy.visit_groups(d);
  return d.rows;
}

}  // namespace parkmap
