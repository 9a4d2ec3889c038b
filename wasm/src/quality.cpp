#include "quality.h"

#include "json_reader.h"

namespace phago {

QualityResult parseQuality(const char* text, uint32_t length) {
  using json = Json;
  QualityResult out;
  if (!text || length > 65536) {
    out.error = "quality: (document): missing or larger than 64 KiB";
    return out;
  }
  const json j = json::parse(text, length);
  if (j.is_discarded() || !j.is_object()) {
    out.error = "quality: (document): must be a JSON object";
    return out;
  }
  QualitySpec& q = out.quality;
  JsonReader r("quality", out.error);
  if (!r.object(j, "", {"name", "substeps", "velocityIterations", "positionIterations", "particleIterations", "particleScale",
                        "linkScale", "detailDistance", "detailHysteresis", "platelet", "label", "description"}))
    return out;
  if (j.contains("name")) {
    if (!j["name"].is_string()) r.fail("name", "must be a string");
    else q.name = j["name"].get<std::string>();
  }
  r.integer(j, "substeps", "", q.substeps, 1, 8);
  r.integer(j, "velocityIterations", "", q.velocityIterations, 1, 100);
  r.integer(j, "positionIterations", "", q.positionIterations, 1, 100);
  r.integer(j, "particleIterations", "", q.particleIterations, 1, 32);
  r.number(j, "particleScale", "", q.particleScale, 0.5f, 2);
  r.number(j, "linkScale", "", q.linkScale, 0.5f, 2);
  r.number(j, "detailDistance", "", q.detailDistance, 0, 1e9f);
  r.number(j, "detailHysteresis", "", q.detailHysteresis, 1, 4);
  if (j.contains("platelet")) {
    const json& p = j["platelet"];
    if (p == "ring") q.plateletRings = true;
    else if (p == "disc") q.plateletRings = false;
    else r.fail("platelet", "must be \"ring\" or \"disc\"");
  }
  out.ok = out.error.empty();
  return out;
}

} // namespace phago
