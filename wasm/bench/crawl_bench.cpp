// Crawls the player through a scene along a fixed route and prints ms/step, leaks and stretch.
// Usage: phago_crawl_bench <scene.json> [seconds] [seed]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "polygon.h"
#include "scene.h"
#include "world.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s scene.json [seconds] [seed]\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  std::stringstream text;
  text << in.rdbuf();
  const std::string json = text.str();
  const double seconds = argc > 2 ? std::atof(argv[2]) : 120;
  const uint32_t seed = argc > 3 ? uint32_t(std::atoi(argv[3])) : 1;
  phago::SceneResult parsed = phago::parseScene(json.data(), uint32_t(json.size()));
  if (!parsed.ok) {
    std::fprintf(stderr, "%s\n", parsed.error.c_str());
    return 1;
  }
  std::string error;
  auto world = phago::World::create(parsed.scene, seed, error);
  if (!world || !world->player()) {
    std::fprintf(stderr, "%s\n", world ? "scene has no player" : error.c_str());
    return 1;
  }
  const int steps = int(seconds / parsed.scene.physics.timeStep);
  const b2Vec2 half = 0.4f * (world->dish().max - world->dish().min);
  uint32_t leakEvents = 0, maxOutside = 0;
  float maxStretch = 0;
  double totalMs = 0, roundnessSum = 0;
  float roundnessMin = 1;
  for (int i = 0; i < steps; ++i) {
    // A slow ellipse around the dish: through the platelet field, never idle.
    const float t = float(i) / float(steps) * 2 * b2_pi * 2;
    const b2Vec2 goal(half.x * std::cos(t), half.y * std::sin(2 * t));
    world->setInput(goal, 1);
    const auto t0 = std::chrono::steady_clock::now();
    world->step(1);
    totalMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& e : world->events()) leakEvents += e.type == phago::EventType::ParticleLeaked;
    if (world->particlesOutside() > maxOutside) maxOutside = world->particlesOutside();
    maxStretch = std::fmax(maxStretch, world->player()->maxStretch());
    // Roundness 4*pi*A/P^2: 1 for a circle, lower for the irregular outline of a crawling cell.
    const auto& o = world->player()->outline();
    float perimeter = 0;
    for (size_t k = 0; k < o.size(); ++k) perimeter += (o[(k + 1) % o.size()] - o[k]).Length();
    const float roundness = 4 * b2_pi * phago::polygonArea(o.data(), o.size()) / (perimeter * perimeter);
    roundnessSum += roundness;
    roundnessMin = std::fmin(roundnessMin, roundness);
    if (i % 600 == 0)
      std::fprintf(stderr, "  t=%5.1fs player=(%6.1f,%6.1f) outside=%u stretch=%.3f\n", i * parsed.scene.physics.timeStep,
                   world->player()->centroid().x, world->player()->centroid().y, world->particlesOutside(),
                   world->player()->maxStretch());
  }
  std::printf("{\"seconds\":%.1f,\"steps\":%d,\"bodies\":%d,\"particles\":%d,\"msPerStep\":%.3f,"
              "\"leakEvents\":%u,\"maxOutside\":%u,\"maxStretch\":%.3f,\"roundness\":%.3f,\"roundnessMin\":%.3f}\n",
              seconds, steps, world->dynamicBodies(), world->particleCount(), totalMs / steps, leakEvents, maxOutside,
              maxStretch, roundnessSum / steps, roundnessMin);
  return 0;
}
