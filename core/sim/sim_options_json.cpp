#include "core/sim/sim_options_json.h"

#include <fstream>
#include <set>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

using nlohmann::json;

struct Writer {
  json out = json::object();
  template <class T>
  void operator()(const char* name, T& value, const FieldSpec&) {
    out[name] = value;
  }
};

struct Reader {
  const json& in;
  const std::string& what;
  std::set<std::string> known;

  [[noreturn]] void fail(const char* name, const std::string& msg) const {
    throw InputError(what + ": " + name + ": " + msg);
  }
  void operator()(const char* name, double& value, const FieldSpec& spec) {
    known.insert(name);
    if (!in.contains(name)) return;
    const json& v = in.at(name);
    if (!v.is_number()) fail(name, std::string("expected a number, got ") + v.type_name());
    const double x = v.get<double>();
    if (x < spec.min || x > spec.max) {
      fail(name, std::to_string(x) + " is out of range [" + std::to_string(spec.min) + ", " +
                     std::to_string(spec.max) + "]");
    }
    value = x;
  }
  void operator()(const char* name, int& value, const FieldSpec& spec) {
    known.insert(name);
    if (!in.contains(name)) return;
    const json& v = in.at(name);
    if (!v.is_number_integer())
      fail(name, std::string("expected an integer, got ") + v.type_name());
    const auto x = v.get<int64_t>();
    if (x < spec.min || x > spec.max) fail(name, std::to_string(x) + " is out of range");
    value = static_cast<int>(x);
  }
  void operator()(const char* name, bool& value, const FieldSpec&) {
    known.insert(name);
    if (!in.contains(name)) return;
    const json& v = in.at(name);
    if (!v.is_boolean()) fail(name, std::string("expected true or false, got ") + v.type_name());
    value = v.get<bool>();
  }
};

}  // namespace

json sim_options_to_json(const SimOptions& options) {
  SimOptions copy = options;
  Writer w;
  copy.visit(w);
  return w.out;
}

SimOptions sim_options_from_json(const json& j, const std::string& what, const SimOptions& base) {
  if (!j.is_object()) throw InputError(what + ": expected a JSON object of simulator options");
  SimOptions o = base;
  Reader r{j, what, {}};
  o.visit(r);
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!r.known.count(it.key())) throw InputError(what + ": " + it.key() + ": unknown key");
  }
  return o;
}

SimOptions load_sim_options_file(const std::string& path, const SimOptions& base) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open simulator options file " + path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(Diagnostic{path, 0, static_cast<int64_t>(e.byte),
                                std::string("invalid JSON: ") + e.what()});
  }
  return sim_options_from_json(j, path, base);
}

}  // namespace parkmap
