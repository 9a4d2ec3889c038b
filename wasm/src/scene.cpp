#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <nlohmann/json.hpp>

#include "budget.h"
#include "positions.h"

namespace phago {
namespace {

using json = nlohmann::json;

// Thrown-free validation: the first failure is recorded and every later read is a no-op.
class Reader {
public:
  explicit Reader(SceneResult& out) : out_(out) {}

  bool failed() const { return !out_.error.empty(); }

  void fail(const std::string& path, const std::string& reason, bool limit = false) {
    if (failed()) return;
    out_.error = "scene: " + path + ": " + reason;
    out_.limit = limit;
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
  SceneResult& out_;
};

void readPhysics(Reader& r, const json& j, PhysicsSpec& s) {
  const std::string p = "physics";
  if (!r.object(j, p, {"timeStep", "velocityIterations", "positionIterations", "particleIterations", "linearDamping"}))
    return;
  r.number(j, "timeStep", p, s.timeStep, 1.0f / 1000, 1.0f / 10);
  r.integer(j, "velocityIterations", p, s.velocityIterations, 1, 100);
  r.integer(j, "positionIterations", p, s.positionIterations, 1, 100);
  r.integer(j, "particleIterations", p, s.particleIterations, 1, 32);
  r.number(j, "linearDamping", p, s.linearDamping, 0, 100);
}

void readDish(Reader& r, const json& j, DishSpec& s) {
  if (!r.object(j, "dish", {"x", "y", "width", "height", "wallThickness", "friction"})) return;
  r.number(j, "x", "dish", s.x, -1e5f, 1e5f);
  r.number(j, "y", "dish", s.y, -1e5f, 1e5f);
  r.number(j, "width", "dish", s.width, 20, 5000);
  r.number(j, "height", "dish", s.height, 20, 5000);
  r.number(j, "wallThickness", "dish", s.wallThickness, 0.1f, 100);
  r.number(j, "friction", "dish", s.friction, 0, 10);
}

void readAmoeba(Reader& r, const json& j, const std::string& p, AmoebaSpec& a) {
  if (!r.object(j, p, {"x", "y", "radius", "player", "speed", "wander", "chain", "cytoplasm", "partition", "area"}))
    return;
  r.number(j, "x", p, a.x, -1e5f, 1e5f);
  r.number(j, "y", p, a.y, -1e5f, 1e5f);
  r.number(j, "radius", p, a.radius, 3, 60);
  r.boolean(j, "player", p, a.player);
  r.number(j, "speed", p, a.speed, 0, 50);
  r.boolean(j, "wander", p, a.wander);
  if (const json* c = r.child(j, "chain", p, {"linkRadius", "linkSpacing", "maxStretch", "density", "friction", "reserve"})) {
    const std::string cp = p + ".chain";
    r.number(*c, "linkRadius", cp, a.chain.linkRadius, 0.1f, 5);
    r.number(*c, "linkSpacing", cp, a.chain.linkSpacing, 0.05f, 10);
    r.number(*c, "maxStretch", cp, a.chain.maxStretch, 1, 3);
    r.number(*c, "density", cp, a.chain.density, 0.01f, 100);
    r.number(*c, "friction", cp, a.chain.friction, 0, 10);
    r.number(*c, "reserve", cp, a.chain.reserve, 1, 1.5f);
  }
  if (const json* c = r.child(j, "cytoplasm", p, {"particleRadius", "fill", "damping", "viscosity", "growthPerStep"})) {
    const std::string cp = p + ".cytoplasm";
    r.number(*c, "particleRadius", cp, a.cytoplasm.particleRadius, 0.05f, 3);
    r.number(*c, "fill", cp, a.cytoplasm.fill, 0.05f, 1.2f);
    r.number(*c, "damping", cp, a.cytoplasm.damping, 0, 10);
    r.number(*c, "viscosity", cp, a.cytoplasm.viscosity, 0, 10);
    r.integer(*c, "growthPerStep", cp, a.cytoplasm.growthPerStep, 1, 1000);
  }
  if (const json* c = r.child(j, "area", p, {"hold"})) r.boolean(*c, "hold", p + ".area", a.area.hold);
  if (const json* c = r.child(j, "partition", p, {"front", "rear"})) {
    r.number(*c, "front", p + ".partition", a.partition.front, 0.02f, 0.5f);
    r.number(*c, "rear", p + ".partition", a.partition.rear, 0.0f, 0.5f);
  }
  if (r.failed()) return;
  if (a.chain.linkSpacing >= 2 * a.chain.linkRadius)
    return r.fail(p + ".chain.linkSpacing", "must be below twice linkRadius so neighbouring circles overlap");
  if (a.chain.linkSpacing * a.chain.maxStretch >= 2 * a.chain.linkRadius)
    return r.fail(p + ".chain.maxStretch",
                  "linkSpacing * maxStretch must stay below twice linkRadius, or gaps open between links");
  if (a.cytoplasm.particleRadius > a.chain.linkRadius)
    return r.fail(p + ".cytoplasm.particleRadius", "must not exceed chain.linkRadius");
  int links = int(std::ceil(2 * 3.14159265f * a.radius * a.chain.reserve / a.chain.linkSpacing));
  if (links > 2000) return r.fail(p + ".radius", "needs more than 2000 chain links at this linkSpacing", true);
  float inner = a.radius - a.chain.linkRadius;
  if (inner < 4 * a.cytoplasm.particleRadius) return r.fail(p + ".radius", "too small for its chain and particles");
}

void readSpring(Reader& r, const json& j, const std::string& p, SpringSpec& s) {
  if (const json* sp = r.child(j, "spring", p, {"frequencyHz", "dampingRatio"})) {
    r.number(*sp, "frequencyHz", p + ".spring", s.frequencyHz, 0, 60);
    r.number(*sp, "dampingRatio", p + ".spring", s.dampingRatio, 0, 10);
  }
}

void readPlatelets(Reader& r, const json& j, const std::string& p, PlateletGroupSpec& g) {
  if (!r.object(j, p, {"count", "at", "radius", "clearance", "keepClear", "satellites", "satelliteRadius",
                       "kernelRadius", "interlayer", "density", "kernelDensity", "friction", "spring", "anchor"}))
    return;
  r.integer(j, "count", p, g.count, 0, SceneLimits::maxPlatelets, true);
  r.points(j, "at", p, g.at, SceneLimits::maxPlatelets);
  r.range(j, "radius", p, g.radius, 1, 40);
  r.number(j, "clearance", p, g.clearance, 0, 50);
  r.number(j, "keepClear", p, g.keepClear, 0, 500);
  r.integer(j, "satellites", p, g.satellites, 6, 64);
  r.number(j, "satelliteRadius", p, g.satelliteRadius, 0.05f, 5);
  r.number(j, "kernelRadius", p, g.kernelRadius, 0.05f, 20);
  r.number(j, "interlayer", p, g.interlayer, 0.1f, 0.95f);
  r.number(j, "density", p, g.density, 0.01f, 100);
  r.number(j, "kernelDensity", p, g.kernelDensity, 0.01f, 1000);
  r.number(j, "friction", p, g.friction, 0, 10);
  readSpring(r, j, p, g.spring);
  if (const json* a = r.child(j, "anchor", p, {"maxDistance", "pull"})) {
    r.number(*a, "maxDistance", p + ".anchor", g.anchor.maxDistance, 0.1f, 100);
    r.number(*a, "pull", p + ".anchor", g.anchor.pull, 0, 1000);
  }
  r.countOrAt(g.count, g.at.size(), p);
  if (r.failed()) return;
  if (g.kernelRadius + g.satelliteRadius >= g.radius.min)
    return r.fail(p + ".kernelRadius", "kernel and satellite must fit inside the smallest radius");
}

void readAgar(Reader& r, const json& j, const std::string& p, AgarGroupSpec& g) {
  if (!r.object(j, p, {"count", "at", "radius", "density", "friction"})) return;
  r.integer(j, "count", p, g.count, 0, SceneLimits::maxAgar, true);
  r.points(j, "at", p, g.at, SceneLimits::maxAgar);
  r.range(j, "radius", p, g.radius, 0.1f, 5);
  r.number(j, "density", p, g.density, 0.01f, 100);
  r.number(j, "friction", p, g.friction, 0, 10);
  r.countOrAt(g.count, g.at.size(), p);
}

void readRigidCells(Reader& r, const json& j, const std::string& p, RigidCellGroupSpec& g) {
  if (!r.object(j, p, {"count", "at", "length", "aspect", "satelliteSpacing", "satelliteRadius", "innerRing",
                       "kernel", "density", "kernelDensity", "friction", "spring", "speed", "clearance"}))
    return;
  r.integer(j, "count", p, g.count, 0, SceneLimits::maxRigidCells, true);
  r.points(j, "at", p, g.at, SceneLimits::maxRigidCells);
  r.range(j, "length", p, g.length, 3, 80);
  r.number(j, "aspect", p, g.aspect, 0.2f, 1);
  r.number(j, "satelliteRadius", p, g.satelliteRadius, 0.05f, 5);
  r.number(j, "satelliteSpacing", p, g.satelliteSpacing, 0.05f, 10);
  r.number(j, "innerRing", p, g.innerRing, 0.2f, 0.85f);
  r.number(j, "kernel", p, g.kernel, 0.05f, 0.9f);
  r.number(j, "density", p, g.density, 0.01f, 100);
  r.number(j, "kernelDensity", p, g.kernelDensity, 0.01f, 1000);
  r.number(j, "friction", p, g.friction, 0, 10);
  r.number(j, "speed", p, g.speed, 0, 50);
  r.number(j, "clearance", p, g.clearance, 0, 50);
  readSpring(r, j, p, g.spring);
  r.countOrAt(g.count, g.at.size(), p);
  if (r.failed()) return;
  if (g.satelliteSpacing >= 2 * g.satelliteRadius)
    return r.fail(p + ".satelliteSpacing", "must be below twice satelliteRadius so the outer ring has no gaps");
  if (0.5f * g.length.min * g.aspect < 2.5f * g.satelliteRadius)
    return r.fail(p + ".length", "the narrowest cell must be wider than its two rings of satellites");
}

void readAbsorption(Reader& r, const json& j, AbsorptionSpec& a) {
  const std::string p = "absorption";
  if (!r.object(j, p, {"holdTime", "towardAngle", "agarGateTime", "minContacts", "rigidTime", "rigidPullRate", "ratio",
                       "fit", "consumeTime", "minScale", "consumeSlowdown", "growth"}))
    return;
  r.number(j, "holdTime", p, a.holdTime, 0, 10);
  r.number(j, "towardAngle", p, a.towardAngle, 1, 180);
  r.number(j, "agarGateTime", p, a.agarGateTime, 0.05f, 10);
  r.integer(j, "minContacts", p, a.minContacts, 1, 64);
  r.number(j, "rigidTime", p, a.rigidTime, 0.1f, 20);
  r.number(j, "rigidPullRate", p, a.rigidPullRate, 0.1f, 100);
  r.number(j, "ratio", p, a.ratio, 0.1f, 100);
  r.number(j, "fit", p, a.fit, 0.02f, 0.9f);
  r.number(j, "consumeTime", p, a.consumeTime, 0.05f, 60);
  r.number(j, "minScale", p, a.minScale, 0.01f, 0.9f);
  r.number(j, "consumeSlowdown", p, a.consumeSlowdown, 0, 1);
  r.number(j, "growth", p, a.growth, 0, 100);
}

void readWander(Reader& r, const json& j, WanderSpec& w) {
  if (!r.object(j, "wander", {"interval", "arrival"})) return;
  r.range(j, "interval", "wander", w.interval, 0.05f, 600);
  r.number(j, "arrival", "wander", w.arrival, 0, 1000);
}

template <typename Spec, typename Read>
void readList(Reader& r, const json& root, const char* key, std::vector<Spec>& out, int maxItems, Read read) {
  if (r.failed() || !root.contains(key)) return;
  const json& list = root[key];
  if (!list.is_array()) return r.fail(key, "must be an array");
  if (int(list.size()) > maxItems) return r.fail(key, "more than " + std::to_string(maxItems) + " entries", true);
  for (size_t i = 0; i < list.size() && !r.failed(); ++i) {
    out.emplace_back();
    read(r, list[i], std::string(key) + "[" + std::to_string(i) + "]", out.back());
  }
}

// The deepest nesting of arrays and objects, counted outside strings.
int nestingDepth(const char* text, uint32_t length) {
  int depth = 0, deepest = 0;
  bool inString = false;
  for (uint32_t i = 0; i < length; ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') ++i;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

} // namespace

SceneResult parseScene(const char* text, uint32_t length) {
  SceneResult out;
  Reader r(out);
  if (!text) {
    r.fail("(document)", "no scene text");
    return out;
  }
  if (length > SceneLimits::maxBytes) {
    r.fail("(document)", "larger than " + std::to_string(SceneLimits::maxBytes) + " bytes", true);
    return out;
  }
  // nlohmann's lexer reads a NUL as the end of the text: what follows would be ignored silently.
  if (const void* nul = std::memchr(text, 0, length)) {
    r.fail("(document)", "contains a NUL byte at offset " +
                             std::to_string(static_cast<const char*>(nul) - text));
    return out;
  }
  // Deep nesting is refused before parsing: a parser builds every level (4 MiB of "[" cost
  // 220 MB of heap that stayed with the module).
  if (nestingDepth(text, length) > SceneLimits::maxDepth) {
    r.fail("(document)", "nested deeper than " + std::to_string(SceneLimits::maxDepth) + " levels", true);
    return out;
  }
  json root = json::parse(text, text + length, nullptr, false);
  if (root.is_discarded()) {
    r.fail("(document)", "not valid JSON");
    return out;
  }
  if (!r.object(root, "", {"format", "version", "name", "dish", "physics", "amoebas", "platelets", "agar", "rigidCells",
                         "absorption", "wander", "background"}))
    return out;
  if (!root.contains("format") || root["format"] != "phago-scene") {
    r.fail("format", "must be \"phago-scene\"");
    return out;
  }
  if (!root.contains("version") || !root["version"].is_number_integer() || root["version"].get<int64_t>() != 1) {
    r.fail("version", "must be 1 (the only scene format version this core reads)");
    return out;
  }
  SceneSpec& s = out.scene;
  if (root.contains("name")) {
    if (!root["name"].is_string()) r.fail("name", "must be a string");
    else if (root["name"].get_ref<const std::string&>().size() > SceneLimits::maxNameBytes)
      r.fail("name", "longer than " + std::to_string(SceneLimits::maxNameBytes) + " bytes", true);
    else s.name = root["name"].get<std::string>();
  }
  if (root.contains("dish")) readDish(r, root["dish"], s.dish);
  if (root.contains("physics")) readPhysics(r, root["physics"], s.physics);
  readList(r, root, "amoebas", s.amoebas, SceneLimits::maxAmoebas, readAmoeba);
  readList(r, root, "platelets", s.platelets, SceneLimits::maxGroups, readPlatelets);
  readList(r, root, "agar", s.agar, SceneLimits::maxGroups, readAgar);
  readList(r, root, "rigidCells", s.rigidCells, SceneLimits::maxGroups, readRigidCells);
  if (root.contains("absorption")) readAbsorption(r, root["absorption"], s.absorption);
  if (root.contains("wander")) readWander(r, root["wander"], s.wander);
  if (root.contains("background") && !r.failed()) {
    // Drawn by the front end only; the core checks its shape so one scene file has one validator.
    const json& b = root["background"];
    int count = 0;
    if (r.object(b, "background", {"count"})) r.integer(b, "count", "background", count, 0, 1000, true);
  }
  if (r.failed()) return out;

  int platelets = 0, agar = 0, rigid = 0, players = 0;
  for (auto& g : s.rigidCells) rigid += g.count + int(g.at.size());
  for (auto& g : s.platelets) platelets += g.count + int(g.at.size());
  for (auto& g : s.agar) agar += g.count + int(g.at.size());
  for (auto& a : s.amoebas) players += a.player ? 1 : 0;
  if (platelets > SceneLimits::maxPlatelets)
    r.fail("platelets", "more than " + std::to_string(SceneLimits::maxPlatelets) + " in all", true);
  else if (agar > SceneLimits::maxAgar)
    r.fail("agar", "more than " + std::to_string(SceneLimits::maxAgar) + " in all", true);
  else if (rigid > SceneLimits::maxRigidCells)
    r.fail("rigidCells", "more than " + std::to_string(SceneLimits::maxRigidCells) + " in all", true);
  else if (players > 1)
    r.fail("amoebas", "at most one amoeba may be the player");
  if (r.failed()) return out;
  const std::string misplaced = checkPositions(s);
  if (!misplaced.empty()) {
    out.error = "scene: " + misplaced;
    return out;
  }
  const BudgetCheck budget = checkBudget(s, QualitySpec{});
  if (!budget.ok) {
    out.error = "scene: " + budget.error;
    out.limit = true;
    return out;
  }
  out.ok = true;
  return out;
}

} // namespace phago
