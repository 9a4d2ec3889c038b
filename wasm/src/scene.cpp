#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>

#include "budget.h"
#include "json_reader.h"
#include "positions.h"

namespace phago {
namespace {

using json = Json;


void readPhysics(JsonReader& r, const json& j, PhysicsSpec& s) {
  const std::string p = "physics";
  if (!r.object(j, p, {"timeStep", "velocityIterations", "positionIterations", "particleIterations", "linearDamping"}))
    return;
  r.number(j, "timeStep", p, s.timeStep, 1.0f / 1000, 1.0f / 10);
  r.integer(j, "velocityIterations", p, s.velocityIterations, 1, 100);
  r.integer(j, "positionIterations", p, s.positionIterations, 1, 100);
  r.integer(j, "particleIterations", p, s.particleIterations, 1, 32);
  r.number(j, "linearDamping", p, s.linearDamping, 0, 100);
}

void readDish(JsonReader& r, const json& j, DishSpec& s) {
  if (!r.object(j, "dish", {"x", "y", "width", "height", "wallThickness", "friction"})) return;
  r.number(j, "x", "dish", s.x, -1e5f, 1e5f);
  r.number(j, "y", "dish", s.y, -1e5f, 1e5f);
  r.number(j, "width", "dish", s.width, 20, 5000);
  r.number(j, "height", "dish", s.height, 20, 5000);
  r.number(j, "wallThickness", "dish", s.wallThickness, 0.1f, 100);
  r.number(j, "friction", "dish", s.friction, 0, 10);
}

void readAmoeba(JsonReader& r, const json& j, const std::string& p, AmoebaSpec& a) {
  if (!r.object(j, p, {"x", "y", "radius", "player", "speed", "wander", "chemotaxis", "rival", "divideAt", "chain", "cytoplasm",
                       "partition", "area"}))
    return;
  r.number(j, "x", p, a.x, -1e5f, 1e5f);
  r.number(j, "y", p, a.y, -1e5f, 1e5f);
  r.number(j, "radius", p, a.radius, 3, 60);
  r.boolean(j, "player", p, a.player);
  r.number(j, "speed", p, a.speed, 0, 50);
  r.boolean(j, "wander", p, a.wander);
  r.boolean(j, "rival", p, a.rival);
  r.number(j, "divideAt", p, a.divideAt, 0, 1e5f);
  if (const json* c = r.child(j, "chemotaxis", p, {"attractant", "sensitivity"})) {
    r.integer(*c, "attractant", p + ".chemotaxis", a.chemotaxis.attractant, -1, SceneLimits::maxAttractants - 1);
    r.number(*c, "sensitivity", p + ".chemotaxis", a.chemotaxis.sensitivity, 0.001f, 1);
  }
  if (const json* c = r.child(j, "chain", p, {"linkRadius", "linkSpacing", "maxStretch", "density", "friction", "reserve",
                                                   "tensionHz", "tensionDamping"})) {
    const std::string cp = p + ".chain";
    r.number(*c, "linkRadius", cp, a.chain.linkRadius, 0.1f, 5);
    r.number(*c, "linkSpacing", cp, a.chain.linkSpacing, 0.05f, 10);
    r.number(*c, "maxStretch", cp, a.chain.maxStretch, 1, 3);
    r.number(*c, "density", cp, a.chain.density, 0.01f, 100);
    r.number(*c, "friction", cp, a.chain.friction, 0, 10);
    r.number(*c, "reserve", cp, a.chain.reserve, 1, 1.5f);
    r.number(*c, "tensionHz", cp, a.chain.tensionHz, 0.05f, 30);
    r.number(*c, "tensionDamping", cp, a.chain.tensionDamping, 0, 10);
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

void readSpring(JsonReader& r, const json& j, const std::string& p, SpringSpec& s) {
  if (const json* sp = r.child(j, "spring", p, {"frequencyHz", "dampingRatio"})) {
    r.number(*sp, "frequencyHz", p + ".spring", s.frequencyHz, 0, 60);
    r.number(*sp, "dampingRatio", p + ".spring", s.dampingRatio, 0, 10);
  }
}

void readPlatelets(JsonReader& r, const json& j, const std::string& p, PlateletGroupSpec& g) {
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

void readAgar(JsonReader& r, const json& j, const std::string& p, AgarGroupSpec& g) {
  if (!r.object(j, p, {"count", "at", "radius", "density", "friction"})) return;
  r.integer(j, "count", p, g.count, 0, SceneLimits::maxAgar, true);
  r.points(j, "at", p, g.at, SceneLimits::maxAgar);
  r.range(j, "radius", p, g.radius, 0.1f, 5);
  r.number(j, "density", p, g.density, 0.01f, 100);
  r.number(j, "friction", p, g.friction, 0, 10);
  r.countOrAt(g.count, g.at.size(), p);
}

void readRigidCells(JsonReader& r, const json& j, const std::string& p, RigidCellGroupSpec& g) {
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

void readBacteria(JsonReader& r, const json& j, const std::string& p, BacteriaGroupSpec& g) {
  if (!r.object(j, p, {"count", "at", "cap", "length", "width", "segments", "density", "friction", "speed", "runTime",
                       "tumbleTime", "tumbleAngle", "senses", "chemotaxis", "memory", "releases", "release", "division",
                       "wriggle", "clearance"}))
    return;
  r.integer(j, "count", p, g.count, 0, SceneLimits::maxBacteria, true);
  r.points(j, "at", p, g.at, SceneLimits::maxBacteria);
  r.integer(j, "cap", p, g.cap, 0, SceneLimits::maxBacteria, true);
  r.number(j, "length", p, g.length, 0.2f, 20);
  r.number(j, "width", p, g.width, 0.1f, 10);
  r.integer(j, "segments", p, g.segments, 1, 8);
  r.number(j, "density", p, g.density, 0.01f, 100);
  r.number(j, "friction", p, g.friction, 0, 10);
  r.number(j, "speed", p, g.speed, 0, 50);
  r.number(j, "runTime", p, g.runTime, 0.05f, 600);
  r.number(j, "tumbleTime", p, g.tumbleTime, 0.01f, 60);
  r.number(j, "tumbleAngle", p, g.tumbleAngle, 0, 180);
  r.integer(j, "senses", p, g.senses, -1, SceneLimits::maxAttractants - 1);
  r.number(j, "chemotaxis", p, g.chemotaxis, 0, 1);
  r.number(j, "memory", p, g.memory, 0.05f, 60);
  r.integer(j, "releases", p, g.releases, 0, SceneLimits::maxAttractants - 1);
  r.number(j, "release", p, g.release, 0, 1e4f);
  r.range(j, "division", p, g.division, 0.1f, 1e5f);
  r.number(j, "wriggle", p, g.wriggle, 0, 1);
  r.number(j, "clearance", p, g.clearance, 0, 50);
  r.countOrAt(g.count, g.at.size(), p);
  if (r.failed()) return;
  if (g.width > g.length) return r.fail(p + ".width", "must not exceed length (a rod, not a disc)");
  const float spacing = g.segments > 1 ? (g.length - g.width) / float(g.segments - 1) : g.length - g.width;
  if (spacing >= g.width || (g.segments == 1 && g.length > g.width))
    return r.fail(p + ".segments", "too few for the length: neighbouring circles must overlap");
  if (g.count + int(g.at.size()) > g.cap) return r.fail(p + ".cap", "must be at least the starting count");
}

void readChemistry(JsonReader& r, const json& j, ChemistrySpec& c) {
  const std::string p = "chemistry";
  if (!r.object(j, p, {"cellSize", "attractants", "diffusion", "decay", "sources"})) return;
  c.enabled = true;
  r.number(j, "cellSize", p, c.cellSize, 0.25f, 50);
  r.integer(j, "attractants", p, c.attractants, 1, SceneLimits::maxAttractants);
  r.number(j, "diffusion", p, c.diffusion, 0, 1000);
  r.number(j, "decay", p, c.decay, 0, 1000);
  if (r.failed() || !j.contains("sources")) return;
  const json& list = j["sources"];
  if (!list.is_array()) return r.fail(p + ".sources", "must be an array");
  if (int(list.size()) > SceneLimits::maxSources)
    return r.fail(p + ".sources", "more than " + std::to_string(SceneLimits::maxSources) + " entries", true);
  for (size_t i = 0; i < list.size() && !r.failed(); ++i) {
    const std::string sp = p + ".sources[" + std::to_string(i) + "]";
    ChemicalSourceSpec s;
    if (!r.object(list[i], sp, {"x", "y", "rate", "attractant"})) return;
    r.number(list[i], "x", sp, s.x, -1e5f, 1e5f);
    r.number(list[i], "y", sp, s.y, -1e5f, 1e5f);
    r.number(list[i], "rate", sp, s.rate, -1e5f, 1e5f);
    r.integer(list[i], "attractant", sp, s.attractant, 0, SceneLimits::maxAttractants - 1);
    c.sources.push_back(s);
  }
}

// Every attractant a scene names must exist in its chemistry.
void checkAttractants(JsonReader& r, const SceneSpec& s) {
  const int n = s.chemistry.enabled ? s.chemistry.attractants : 0;
  auto check = [&](int a, const std::string& path) {
    if (a >= n) r.fail(path, n ? "names attractant " + std::to_string(a) + " but chemistry has " + std::to_string(n)
                               : "needs a \"chemistry\" object");
  };
  for (size_t i = 0; i < s.amoebas.size(); ++i)
    if (s.amoebas[i].chemotaxis.attractant >= 0)
      check(s.amoebas[i].chemotaxis.attractant, "amoebas[" + std::to_string(i) + "].chemotaxis.attractant");
  for (size_t i = 0; i < s.bacteria.size(); ++i) {
    if (s.bacteria[i].senses >= 0) check(s.bacteria[i].senses, "bacteria[" + std::to_string(i) + "].senses");
    if (n && s.bacteria[i].release > 0) check(s.bacteria[i].releases, "bacteria[" + std::to_string(i) + "].releases");
  }
  for (size_t i = 0; i < s.chemistry.sources.size(); ++i)
    check(s.chemistry.sources[i].attractant, "chemistry.sources[" + std::to_string(i) + "].attractant");
  if (n && double(n) * std::ceil(s.dish.width / s.chemistry.cellSize) * std::ceil(s.dish.height / s.chemistry.cellSize) >
               SceneLimits::maxChemistryCells)
    r.fail("chemistry.cellSize", "more than " + std::to_string(SceneLimits::maxChemistryCells) +
                                     " grid cells (times attractants) over this dish",
           true);
}

void readAbsorption(JsonReader& r, const json& j, AbsorptionSpec& a) {
  const std::string p = "absorption";
  if (!r.object(j, p, {"holdTime", "towardAngle", "agarGateTime", "minContacts", "rigidTime", "rigidPullRate", "ratio",
                       "fit", "consumeTime", "minScale", "consumeSlowdown", "growth", "agarYield"}))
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
  r.number(j, "agarYield", p, a.agarYield, 0, 100);
}

void readWander(JsonReader& r, const json& j, WanderSpec& w) {
  if (!r.object(j, "wander", {"interval", "arrival"})) return;
  r.range(j, "interval", "wander", w.interval, 0.05f, 600);
  r.number(j, "arrival", "wander", w.arrival, 0, 1000);
}

void readDivision(JsonReader& r, const json& j, DivisionSpec& d) {
  const std::string p = "division";
  if (!r.object(j, p, {"minArea", "furrowTime", "fuseAfter", "fuseTime", "slimTime", "pullHz", "maxCells",
                       "maxAmoebas", "aiInterval"}))
    return;
  r.number(j, "minArea", p, d.minArea, 1, 1e5f);
  r.number(j, "furrowTime", p, d.furrowTime, 0.1f, 10);
  r.number(j, "fuseAfter", p, d.fuseAfter, 0, 3600);
  r.number(j, "fuseTime", p, d.fuseTime, 0.05f, 10);
  r.number(j, "slimTime", p, d.slimTime, 0.05f, 10);
  r.number(j, "pullHz", p, d.pullHz, 1, 120);
  r.integer(j, "maxCells", p, d.maxCells, 1, SceneLimits::maxAmoebas);
  r.integer(j, "maxAmoebas", p, d.maxAmoebas, 1, SceneLimits::maxAmoebas);
  r.number(j, "aiInterval", p, d.aiInterval, 0, 3600);
}

// One display name per entry of the scene's list `key` (which has `entries`), in order.
void readNames(JsonReader& r, const json& j, const char* key, size_t entries, std::vector<std::string>& out) {
  if (r.failed() || !j.contains(key)) return;
  const std::string p = std::string("microscope.names.") + key;
  const json& list = j[key];
  if (!list.is_array()) return r.fail(p, "must be an array of names, one per entry of " + std::string(key));
  if (list.size() != entries)
    return r.fail(p, "has " + std::to_string(list.size()) + " names for " + std::to_string(entries) + " entries of " +
                         key + ": give one name per entry");
  for (size_t i = 0; i < list.size(); ++i) {
    const json& n = list[i];
    if (!n.is_string() || n.get_ref<const std::string&>().empty() ||
        n.get_ref<const std::string&>().size() > SceneLimits::maxDisplayNameBytes)
      return r.fail(p + "[" + std::to_string(i) + "]",
                    "must be a name of 1 to " + std::to_string(SceneLimits::maxDisplayNameBytes) + " bytes");
    out.push_back(n.get<std::string>());
  }
}

// After the lists: the names are checked against their entries.
void readMicroscope(JsonReader& r, const json& j, SceneSpec& s) {
  if (!r.object(j, "microscope", {"micrometresPerUnit", "timeFactor", "names"})) return;
  MicroscopeSpec& m = s.microscope;
  r.number(j, "micrometresPerUnit", "microscope", m.micrometresPerUnit, 0.001f, 10000);
  r.number(j, "timeFactor", "microscope", m.timeFactor, 0.001f, 10000);
  if (const json* n = r.child(j, "names", "microscope", {"amoebas", "platelets", "agar", "rigidCells", "bacteria"})) {
    readNames(r, *n, "amoebas", s.amoebas.size(), m.amoebas);
    readNames(r, *n, "platelets", s.platelets.size(), m.platelets);
    readNames(r, *n, "agar", s.agar.size(), m.agar);
    readNames(r, *n, "rigidCells", s.rigidCells.size(), m.rigidCells);
    readNames(r, *n, "bacteria", s.bacteria.size(), m.bacteria);
  }
}

void readHunt(JsonReader& r, const json& j, HuntSpec& h) {
  if (!r.object(j, "hunt", {"sight", "avoid", "growWithPlayer"})) return;
  r.number(j, "sight", "hunt", h.sight, 0, 10000);
  r.number(j, "avoid", "hunt", h.avoid, 0, 1000);
  r.number(j, "growWithPlayer", "hunt", h.growWithPlayer, 0, 10);
}

template <typename Spec, typename Read>
void readList(JsonReader& r, const json& root, const char* key, std::vector<Spec>& out, int maxItems, Read read) {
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
  JsonReader r("scene", out.error, &out.limit);
  if (!text) {
    r.fail("(document)", "no scene text");
    return out;
  }
  if (length > SceneLimits::maxBytes) {
    r.fail("(document)", "larger than " + std::to_string(SceneLimits::maxBytes) + " bytes", true);
    return out;
  }
  // A NUL gets a message of its own, with its offset (the JSON reader would only say "not valid JSON").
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
  json root = json::parse(text, length);
  if (root.is_discarded()) {
    r.fail("(document)", "not valid JSON");
    return out;
  }
  if (!r.object(root, "", {"format", "version", "name", "dish", "physics", "amoebas", "platelets", "agar", "rigidCells",
                         "bacteria", "chemistry", "absorption", "wander", "background", "division", "hunt", "microscope"}))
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
  readList(r, root, "bacteria", s.bacteria, SceneLimits::maxGroups, readBacteria);
  if (root.contains("chemistry")) readChemistry(r, root["chemistry"], s.chemistry);
  if (root.contains("absorption")) readAbsorption(r, root["absorption"], s.absorption);
  if (root.contains("wander")) readWander(r, root["wander"], s.wander);
  if (root.contains("division")) readDivision(r, root["division"], s.division);
  if (root.contains("hunt")) readHunt(r, root["hunt"], s.hunt);
  if (root.contains("background") && !r.failed()) {
    // Drawn by the front end only; the core checks its shape so one scene file has one validator.
    const json& b = root["background"];
    int count = 0;
    if (r.object(b, "background", {"count"})) r.integer(b, "count", "background", count, 0, 1000, true);
  }
  if (root.contains("microscope")) readMicroscope(r, root["microscope"], s);
  if (r.failed()) return out;

  int platelets = 0, agar = 0, rigid = 0, players = 0, bacteria = 0;
  for (auto& g : s.bacteria) bacteria += g.cap;
  for (auto& g : s.rigidCells) rigid += g.count + int(g.at.size());
  for (auto& g : s.platelets) platelets += g.count + int(g.at.size());
  for (auto& g : s.agar) agar += g.count + int(g.at.size());
  int rivalPlayers = 0;
  for (auto& a : s.amoebas) players += a.player ? 1 : 0, rivalPlayers += a.player && a.rival;
  if (platelets > SceneLimits::maxPlatelets)
    r.fail("platelets", "more than " + std::to_string(SceneLimits::maxPlatelets) + " in all", true);
  else if (agar > SceneLimits::maxAgar)
    r.fail("agar", "more than " + std::to_string(SceneLimits::maxAgar) + " in all", true);
  else if (rigid > SceneLimits::maxRigidCells)
    r.fail("rigidCells", "more than " + std::to_string(SceneLimits::maxRigidCells) + " in all", true);
  else if (bacteria > SceneLimits::maxBacteria)
    r.fail("bacteria", "caps add up to more than " + std::to_string(SceneLimits::maxBacteria), true);
  else if (players > 1)
    r.fail("amoebas", "at most one amoeba may be the player");
  else if (rivalPlayers > 0)
    r.fail("amoebas", "the player's cell cannot be a rival (rivals are driven by the AI)");
  checkAttractants(r, s);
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
