// One reader for the project's JSON documents (scenes and quality levels): typed fields with
// inclusive ranges, objects whose unknown keys are errors, and paths in every message.
#pragma once
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "json.h"
#include "scene.h"

namespace phago {

// Thrown-free validation: the first failure is recorded and every later read is a no-op.
class JsonReader {
  using json = Json;


public:
  // Failures are written to `error` as "<what>: <path>: <reason>"; `limit` (if given) says
  // whether the first failure was a resource limit.
  JsonReader(const char* what, std::string& error, bool* limit = nullptr) : what_(what), error_(error), limit_(limit) {}

  bool failed() const { return !error_.empty(); }

  void fail(const std::string& path, const std::string& reason, bool limit = false) {
    if (failed()) return;
    error_ = std::string(what_) + ": " + path + ": " + reason;
    if (limit_) *limit_ = limit;
  }

  // An object whose keys must all be known: typos are errors, not silently ignored.
  bool object(const json& j, const std::string& path, std::initializer_list<const char*> keys) {
    if (failed()) return false;
    if (!j.is_object()) {
      fail(path, "must be an object");
      return false;
    }
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool known = false;
      for (const char* k : keys) known = known || it.key() == k;
      if (!known) {
        fail(path.empty() ? it.key() : path + "." + it.key(), "unknown field");
        return false;
      }
    }
    return true;
  }

  // A nested object with known keys, or null if absent or invalid (then the failure is recorded).
  const json* child(const json& j, const char* key, const std::string& path, std::initializer_list<const char*> keys) {
    if (failed() || !j.contains(key)) return nullptr;
    return object(j[key], join(path, key), keys) ? &j[key] : nullptr;
  }

  // Objects of a group are given by count (seeded placement) or by explicit centres, not both.
  void countOrAt(int count, size_t at, const std::string& path) {
    if (!failed() && count > 0 && at > 0) fail(path, "give either count or at, not both");
  }

  void number(const json& j, const char* key, const std::string& path, float& v, float lo, float hi) {
    if (failed() || !j.contains(key)) return;
    const json& x = j[key];
    const std::string p = join(path, key);
    if (!x.is_number()) return fail(p, "must be a number");
    // Compared in the precision the value is kept in, so a documented bound (0.05) is accepted.
    const double d = x.get<double>();
    const float f = float(d);
    if (!std::isfinite(d) || !std::isfinite(f) || f < lo || f > hi)
      return fail(p, "must be between " + fmt(lo) + " and " + fmt(hi));
    v = f;
  }

  void integer(const json& j, const char* key, const std::string& path, int& v, int lo, int hi,
               bool limit = false) {
    if (failed() || !j.contains(key)) return;
    const json& x = j[key];
    const std::string p = join(path, key);
    if (!x.is_number_integer() && !(x.is_number_float() && std::floor(x.get<double>()) == x.get<double>()))
      return fail(p, "must be an integer");
    double d = x.get<double>();
    if (d < lo) return fail(p, "must be an integer between " + std::to_string(lo) + " and " + std::to_string(hi));
    if (d > hi)
      return fail(p, "must be an integer between " + std::to_string(lo) + " and " + std::to_string(hi), limit);
    v = int(d);
  }

  void boolean(const json& j, const char* key, const std::string& path, bool& v) {
    if (failed() || !j.contains(key)) return;
    if (!j[key].is_boolean()) return fail(join(path, key), "must be true or false");
    v = j[key].get<bool>();
  }

  void range(const json& j, const char* key, const std::string& path, Range& r, float lo, float hi) {
    if (failed() || !j.contains(key)) return;
    const json& x = j[key];
    const std::string p = join(path, key);
    if (x.is_number()) {
      float v = 0;
      number(j, key, path, v, lo, hi);
      r = {v, v};
      return;
    }
    if (!x.is_array() || x.size() != 2 || !x[0].is_number() || !x[1].is_number())
      return fail(p, "must be a number or [min, max]");
    const double a = x[0].get<double>(), b = x[1].get<double>();
    const float fa = float(a), fb = float(b);
    if (!std::isfinite(a) || !std::isfinite(b) || fa < lo || fb > hi || fa > fb)
      return fail(p, "must be [min, max] with " + fmt(lo) + " <= min <= max <= " + fmt(hi));
    r = {fa, fb};
  }

  void points(const json& j, const char* key, const std::string& path, std::vector<std::pair<float, float>>& v,
              int maxCount) {
    if (failed() || !j.contains(key)) return;
    const json& x = j[key];
    const std::string p = join(path, key);
    if (!x.is_array()) return fail(p, "must be an array of [x, y]");
    if (int(x.size()) > maxCount) return fail(p, "more than " + std::to_string(maxCount) + " points", true);
    for (size_t i = 0; i < x.size(); ++i) {
      const json& e = x[i];
      const std::string ep = p + "[" + std::to_string(i) + "]";
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number())
        return fail(ep, "must be [x, y]");
      double a = e[0].get<double>(), b = e[1].get<double>();
      if (!std::isfinite(a) || !std::isfinite(b) || std::fabs(a) > 1e5 || std::fabs(b) > 1e5)
        return fail(ep, "coordinates must be finite and within 100000");
      v.emplace_back(float(a), float(b));
    }
  }

  static std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }

private:
  static std::string fmt(float f) {
    char buf[32];
    snprintf(buf, sizeof buf, "%g", double(f));
    return buf;
  }
  const char* what_;
  std::string& error_;
  bool* limit_;
};

} // namespace phago
