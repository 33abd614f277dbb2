#pragma once
// Internal to layout_json.cpp: a JSON object reader that names every problem by its key path
// ("rows[2].bays: expected an integer in [1, 1000], got number -3") and reports keys it was not
// asked for as unknown, so a misspelt key never silently falls back to a default.
#include <Eigen/Core>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/io/diagnostic.h"

namespace parkmap::layout_json {

using nlohmann::json;

inline std::string describe(const json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return std::string(v.type_name()) + " " + s;
}

// A JSON object being read: remembers which keys were used so that the rest are reported as
// unknown (a misspelt key must not silently fall back to a default).
class Reader {
 public:
  Reader(const json& j, std::string where, const std::string& file)
      : j_(j), where_(std::move(where)), file_(file) {
    if (!j_.is_object()) fail("", "expected an object, got " + describe(j_));
  }

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    std::string path = where_;
    if (!key.empty()) path += (path.empty() ? "" : ".") + key;
    throw InputError(file_ + ": " + (path.empty() ? "" : path + ": ") + msg);
  }
  std::string path(const std::string& key) const {
    return where_.empty() ? key : where_ + "." + key;
  }

  const json* get(const std::string& key) {
    used_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& require(const std::string& key) {
    const json* v = get(key);
    if (!v) fail(key, "missing (required)");
    return *v;
  }

  double number(const std::string& key, double fallback, double min, double max) {
    const json* v = get(key);
    if (!v) return fallback;
    return check_number(key, *v, min, max);
  }
  double required_number(const std::string& key, double min, double max) {
    return check_number(key, require(key), min, max);
  }
  int integer(const std::string& key, int fallback, int min, int max) {
    const json* v = get(key);
    if (!v) return fallback;
    if (!v->is_number_integer() || v->get<int64_t>() < min || v->get<int64_t>() > max) {
      fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                    "], got " + describe(*v));
    }
    return v->get<int>();
  }
  bool boolean(const std::string& key, bool fallback) {
    const json* v = get(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(key, "expected true or false, got " + describe(*v));
    return v->get<bool>();
  }
  std::string string(const std::string& key, const std::string& fallback) {
    const json* v = get(key);
    if (!v) return fallback;
    if (!v->is_string()) fail(key, "expected a string, got " + describe(*v));
    return v->get<std::string>();
  }
  Eigen::Vector2d point(const std::string& key) { return to_point(key, require(key)); }
  Eigen::Vector2d to_point(const std::string& key, const json& v) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      fail(key, "expected a point [x, y] in metres, got " + describe(v));
    }
    return {v[0].get<double>(), v[1].get<double>()};
  }
  // [min, max] pair of numbers within [lo, hi].
  void range(const std::string& key, double& min, double& max, double lo, double hi) {
    const json* v = get(key);
    if (!v) return;
    if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number() ||
        (*v)[0].get<double>() > (*v)[1].get<double>() || (*v)[0].get<double>() < lo ||
        (*v)[1].get<double>() > hi) {
      fail(key,
           "expected [min, max] within [" + fmt(lo) + ", " + fmt(hi) + "], got " + describe(*v));
    }
    min = (*v)[0].get<double>();
    max = (*v)[1].get<double>();
  }
  const json& array(const std::string& key) {
    static const json empty = json::array();
    const json* v = get(key);
    if (!v) return empty;
    if (!v->is_array()) fail(key, "expected an array, got " + describe(*v));
    return *v;
  }
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!used_.count(it.key())) fail(it.key(), "unknown key");
    }
  }
  const std::string& file() const { return file_; }

  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }

 private:
  double check_number(const std::string& key, const json& v, double min, double max) const {
    if (!v.is_number() || v.get<double>() < min || v.get<double>() > max) {
      fail(key, "expected a number in [" + fmt(min) + ", " + fmt(max) + "], got " + describe(v));
    }
    return v.get<double>();
  }

  const json& j_;
  std::string where_;
  const std::string& file_;
  std::set<std::string> used_;
};

}  // namespace parkmap::layout_json
