#include "quality.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace phago {

static std::string fmt(float f) {
  char buf[32];
  snprintf(buf, sizeof buf, "%g", double(f));
  return buf;
}

QualityResult parseQuality(const char* text, uint32_t length) {
  using json = nlohmann::json;
  QualityResult out;
  auto fail = [&](const std::string& field, const std::string& reason) {
    if (out.error.empty()) out.error = "quality: " + field + ": " + reason;
  };
  if (!text || length > 65536) {
    fail("(document)", "missing or larger than 64 KiB");
    return out;
  }
  const json j = json::parse(text, text + length, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    fail("(document)", "must be a JSON object");
    return out;
  }
  QualitySpec& q = out.quality;
  auto integer = [&](const char* key, int& v, int lo, int hi) {
    if (!j.contains(key)) return;
    const json& x = j[key];
    if (!x.is_number_integer() || x.get<int64_t>() < lo || x.get<int64_t>() > hi)
      return fail(key, "must be an integer between " + std::to_string(lo) + " and " + std::to_string(hi));
    v = int(x.get<int64_t>());
  };
  auto number = [&](const char* key, float& v, float lo, float hi) {
    if (!j.contains(key)) return;
    const json& x = j[key];
    if (!x.is_number() || !std::isfinite(x.get<double>()) || x.get<double>() < lo || x.get<double>() > hi)
      return fail(key, "must be a number between " + fmt(lo) + " and " + fmt(hi));
    v = float(x.get<double>());
  };
  for (auto it = j.begin(); it != j.end(); ++it) {
    static const char* known[] = {"name", "substeps", "velocityIterations", "positionIterations", "particleIterations",
                                  "particleScale", "linkScale", "detailDistance", "detailHysteresis", "platelet", "label",
                                  "description"};
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) fail(it.key(), "unknown field");
  }
  if (j.contains("name")) {
    if (!j["name"].is_string()) fail("name", "must be a string");
    else q.name = j["name"].get<std::string>();
  }
  integer("substeps", q.substeps, 1, 8);
  integer("velocityIterations", q.velocityIterations, 1, 100);
  integer("positionIterations", q.positionIterations, 1, 100);
  integer("particleIterations", q.particleIterations, 1, 32);
  number("particleScale", q.particleScale, 0.5f, 2);
  number("linkScale", q.linkScale, 0.5f, 2);
  number("detailDistance", q.detailDistance, 0, 1e9f);
  number("detailHysteresis", q.detailHysteresis, 1, 4);
  if (j.contains("platelet")) {
    const json& p = j["platelet"];
    if (p == "ring") q.plateletRings = true;
    else if (p == "disc") q.plateletRings = false;
    else fail("platelet", "must be \"ring\" or \"disc\"");
  }
  out.ok = out.error.empty();
  return out;
}

} // namespace phago
