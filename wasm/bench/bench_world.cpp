#include "bench_world.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scene.h"

namespace phago::bench {

std::string readFile(const char* path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path);
    std::exit(2);
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

QualitySpec level(const char* path) {
  const std::string text = readFile(path);
  QualityResult q = parseQuality(text.data(), uint32_t(text.size()));
  if (!q.ok) {
    std::fprintf(stderr, "%s\n", q.error.c_str());
    std::exit(2);
  }
  return q.quality;
}

std::unique_ptr<World> makeWorld(const char* scenePath, const QualitySpec& q, uint32_t seed) {
  const std::string text = readFile(scenePath);
  SceneResult parsed = parseScene(text.data(), uint32_t(text.size()));
  std::string error;
  std::unique_ptr<World> w = parsed.ok ? World::create(parsed.scene, seed, error) : nullptr;
  if (w && !w->setQuality(q, error)) w.reset();
  if (!w) {
    std::fprintf(stderr, "%s\n", parsed.ok ? error.c_str() : parsed.error.c_str());
    std::exit(2);
  }
  return w;
}
} // namespace phago::bench
