// Native benchmarks of the core (g++ -O3). Each subcommand prints one JSON object.
//   phago_bench cost <scene.json> <level.json> <seconds>      ms per step while crawling
//   phago_bench accuracy <scene.json> <level.json> <seconds>  accuracy metrics of one level (the
//                                                             script compares them with the reference's)
//   phago_bench crawl <scene.json> [seconds] [seed]           leaks, stretch, roundness of a crawl
//   phago_bench soak <scene.json> <level.json> <minutes> [seed [steps]]
//                                                             seeded AI play, invariants every step,
//                                                             engulfings against events, then a replay;
//                                                             from round `seed` (default 1) as if `steps`
//                                                             had been played (the split timer's phase);
//                                                             PHAGO_SOAK_TRACE / PHAGO_SOAK_DUMP trace
//                                                             steps of each round (soak.cpp)
//   phago_bench replay <log.json> <scenes dir>                 an input log (docs/replay.md) natively
//   phago_bench budget <scene.json> [level.json] [steps]      the scene's estimate (budget.h) against
//                                                             what it really builds: heap bytes, create,
//                                                             set_quality, first steps and destroy times
//   phago_bench greedy <scene.json> <level.json> <seconds> <first seed> <seeds> [overshoot]
//                                                             the greedy player of issue 11 per seed:
//                                                             improper entries, leaks, invariants
//   phago_bench chemistry <scene.json> <seconds>              ms per step of the chemical field's
//                                                             update (bacteria's release, sources,
//                                                             diffusion, decay) in the scene's world
// scripts/bench.mjs runs them, with the wasm build in Node and the page in Chromium.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_world.h"
#include "budget.h"
#include "cell_area.h"
#include "greedy_player.h"
#include "invariants.h"
#include "phago.h"
#include "polygon.h"
#include "quality.h"
#include "scenario.h"
#include "squeeze.h"
#include "scene.h"
#include "soak.h"
#include "world.h"

using namespace phago;
using namespace phago::bench;

namespace {

// One step of the recorded session: input and camera follow the route and the player.
void sessionStep(World& w, uint32_t buttons = PHAGO_BUTTON_MOVE) {
  const b2Vec2 goal = bench::routeGoal(w.dish().min, w.dish().max, w.time());
  w.setInput(goal, buttons);
  const b2Vec2 at = w.player() ? w.player()->centroid() : b2Vec2(0, 0);
  w.setView(at, b2Vec2(bench::kViewHalfWidth, bench::kViewHalfHeight));
  w.step(1);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::min(v.size() - 1, size_t(p * double(v.size())))];
}

int cost(int argc, char** argv) {
  if (argc < 5) return 2;
  auto w = makeWorld(argv[2], level(argv[3]), 1);
  const double seconds = std::atof(argv[4]);
  for (int i = 0; i < 600; ++i) sessionStep(*w); // warm up as the wasm bench does: caches, settled platelets
  std::vector<double> ms;
  double bodies = 0;
  const int steps = std::max(1, int(seconds / w->timeStep()));
  for (int i = 0; i < steps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    sessionStep(*w);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    bodies += w->dynamicBodies();
  }
  std::printf("{\"steps\":%d,\"medianMs\":%.4f,\"p95Ms\":%.4f,\"msPerFrame\":%.4f,\"dynamicBodies\":%.0f,"
              "\"fullDetailPlatelets\":%d,\"platelets\":%zu,\"particles\":%d,\"amoebas\":%zu}\n",
              steps, percentile(ms, 0.5), percentile(ms, 0.95), percentile(ms, 0.5) * w->quality().substeps,
              bodies / steps, w->fullDetailPlatelets(), w->platelets().size(), w->particleCount(), w->amoebas().size());
  return 0;
}

// Accuracy of one level, as differences from the reference level on the same session.
struct Accuracy {
  double areaDrift = 0;    // largest |polygon area - held| / held over the crawl (held: below)
  double maxStretch = 0;   // largest link length / rest length
  double leaksPerMinute = 0;
  double returnError = 0;  // platelet's distance from its anchor 5 s after a push
  b2Vec2 at10s{0, 0};      // player's centroid after 10 s of the session
  double energyRatio = 0;  // kinetic energy after 10 s / at start, closed undamped box
  double roundness = 0;    // mean 4*pi*A/P^2 of the player's chain over the crawl
  bench::Squeeze squeeze;  // the player's spec through a gap of 0.75 of its diameter
};

float kinetic(World& w) {
  float e = 0;
  for (const b2Body* b = w.box2d().GetBodyList(); b; b = b->GetNext())
    e += 0.5f * b->GetMass() * b->GetLinearVelocity().LengthSquared();
  return e;
}

Accuracy measure(const char* scenePath, const QualitySpec& q, double seconds) {
  Accuracy a;
  {
    auto w = makeWorld(scenePath, q, 1);
    const auto& o0 = w->player()->outline();
    const float area0 = polygonArea(o0.data(), o0.size());
    uint32_t leaks = 0;
    int steps = 0;
    while (w->time() < seconds) {
      sessionStep(*w);
      const auto& o = w->player()->outline();
      // What the chain should hold: its initial area, plus the agar it took in on the way
      // (the area target's inclusions, cell_area.h), which the cell makes room for.
      const CellArea* held = w->player()->areaConstraint();
      const float expected = held ? area0 + held->target() - held->cytoplasm() : area0;
      a.areaDrift = std::fmax(a.areaDrift, std::fabs(polygonArea(o.data(), o.size()) - expected) / expected);
      a.roundness += bench::roundness(o);
      ++steps;
      a.maxStretch = std::fmax(a.maxStretch, w->player()->maxStretch());
      for (const Event& e : w->events()) leaks += e.type == EventType::ParticleLeaked;
      if (a.at10s.x == 0 && w->time() >= 10) a.at10s = w->player()->centroid();
    }
    a.leaksPerMinute = leaks * 60 / seconds;
    a.roundness /= std::max(1, steps);
    a.squeeze = bench::squeeze(w->player()->spec(), q);
  }
  {
    auto w = makeWorld(scenePath, q, 1);
    const Platelet& p = *w->platelets()[0];
    for (int i = 0; i < int(0.5 / w->timeStep()); ++i) {
      p.kernel()->ApplyForceToCenter(b2Vec2(20 * p.kernel()->GetMass() * 60, 0), true);
      w->step(1);
    }
    const double release = w->time();
    while (w->time() < release + 5) w->step(1);
    a.returnError = (p.kernel()->GetPosition() - p.anchor()).Length();
  }
  {
    // A closed box without damping: agar thrown about, nothing to take energy but collisions
    // and the solver, so the ratio is what the integration keeps.
    const std::string box = R"({"format":"phago-scene","version":1,"dish":{"width":60,"height":60},
      "physics":{"linearDamping":0},"agar":[{"count":80,"radius":0.8}]})";
    SceneResult parsed = parseScene(box.data(), uint32_t(box.size()));
    std::string error;
    auto w = World::create(parsed.scene, 1, error);
    w->setQuality(q, error);
    uint32_t k = 1;
    for (const auto& g : w->agar()) {
      k = k * 1664525u + 1013904223u;
      const float angle = float(k >> 8) * (2 * b2_pi / 16777216.0f);
      g->body()->SetLinearVelocity(b2Vec2(8 * std::cos(angle), 8 * std::sin(angle)));
    }
    const float e0 = kinetic(*w);
    while (w->time() < 10) w->step(1);
    a.energyRatio = kinetic(*w) / e0;
  }
  return a;
}

int accuracy(int argc, char** argv) {
  if (argc < 5) return 2;
  const Accuracy a = measure(argv[2], level(argv[3]), std::fmax(10.5, std::atof(argv[4])));
  const bench::Squeeze& s = a.squeeze;
  std::printf("{\"areaDrift\":%.5f,\"maxStretch\":%.4f,\"leaksPerMinute\":%.2f,\"returnError\":%.4f,"
              "\"x10\":%.4f,\"y10\":%.4f,\"energyRatio\":%.5f,\"roundness\":%.4f,"
              "\"squeezeGap\":%.3f,\"squeezePassed\":%d,\"squeezeSeconds\":%.2f,\"squeezeAreaDrift\":%.5f,"
              "\"squeezeElongation\":%.3f,\"squeezeMaxStretch\":%.4f,\"squeezeOutside\":%u}\n",
              a.areaDrift, a.maxStretch, a.leaksPerMinute, a.returnError, a.at10s.x, a.at10s.y, a.energyRatio,
              a.roundness, s.gap, int(s.passed), s.seconds, s.areaDrift, s.elongation, s.maxStretch, s.maxOutside);
  return 0;
}

int crawl(int argc, char** argv) {
  if (argc < 3) return 2;
  const double seconds = argc > 3 ? std::atof(argv[3]) : 120;
  const uint32_t seed = argc > 4 ? uint32_t(std::atoi(argv[4])) : 1;
  auto w = makeWorld(argv[2], QualitySpec{}, seed);
  if (!w->player()) return 2;
  uint32_t leakEvents = 0, maxOutside = 0;
  float maxStretch = 0, roundnessMin = 1;
  double roundnessSum = 0, totalMs = 0;
  int steps = 0;
  while (w->time() < seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    sessionStep(*w);
    totalMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++steps;
    for (const auto& e : w->events()) leakEvents += e.type == EventType::ParticleLeaked;
    maxOutside = std::max(maxOutside, w->particlesOutside());
    maxStretch = std::fmax(maxStretch, w->player()->maxStretch());
    const float roundness = bench::roundness(w->player()->outline());
    roundnessSum += roundness;
    roundnessMin = std::fmin(roundnessMin, roundness);
  }
  std::printf("{\"seconds\":%.1f,\"steps\":%d,\"bodies\":%d,\"particles\":%d,\"msPerStep\":%.3f,\"leakEvents\":%u,"
              "\"maxOutside\":%u,\"maxStretch\":%.3f,\"roundness\":%.3f,\"roundnessMin\":%.3f}\n",
              seconds, steps, w->dynamicBodies(), w->particleCount(), totalMs / steps, leakEvents, maxOutside,
              maxStretch, roundnessSum / steps, roundnessMin);
  return 0;
}


// The same log natively: how far g++'s build drifts from the wasm build's (docs/replay.md).
int replay(int argc, char** argv) {
  if (argc < 4) return 2;
  const auto log = nlohmann::json::parse(readFile(argv[2]), nullptr, false);
  if (log.is_discarded() || log.value("format", "") != "phago-input-log") return 2;
  const std::string scenePath = std::string(argv[3]) + "/" + log["scene"].get<std::string>() + ".json";
  // Built as phago_world_create builds it (no quality level until the log's own "q" entry), so
  // the replay is the C API's and ends on the wasm build's hash (docs/replay.md).
  const std::string text = readFile(scenePath.c_str());
  const SceneResult parsed = parseScene(text.data(), uint32_t(text.size()));
  std::string error;
  auto w = parsed.ok ? World::create(parsed.scene, log["seed"].get<uint32_t>(), error) : nullptr;
  if (!w) {
    std::fprintf(stderr, "%s\n", parsed.ok ? error.c_str() : parsed.error.c_str());
    return 2;
  }
  const auto& entries = log["entries"];
  const uint32_t final = log["final"]["step"].get<uint32_t>();
  size_t next = 0;
  for (uint32_t step = 0;; ++step) {
    for (; next < entries.size() && entries[next][1].get<uint32_t>() == step; ++next) {
      const auto& e = entries[next];
      const std::string kind = e[0].get<std::string>();
      if (kind == "i") w->setInput(b2Vec2(e[2].get<float>(), e[3].get<float>()), e[4].get<uint32_t>());
      else if (kind == "v") w->setView(b2Vec2(e[2].get<float>(), e[3].get<float>()), b2Vec2(e[4].get<float>(), e[5].get<float>()));
      else if (kind == "q") {
        const std::string level = e[2].dump();
        w->setQuality(parseQuality(level.data(), uint32_t(level.size())).quality, error);
      }
    }
    if (step == final) break;
    w->step(1);
  }
  w->step(0);
  const b2Vec2 p = w->player() ? w->player()->centroid() : b2Vec2(0, 0);
  std::printf("{\"step\":%u,\"hash\":%u,\"playerX\":%.6f,\"playerY\":%.6f}\n", w->frame(),
              w->state()[layout::header::kHash], p.x, p.y);
  return 0;
}

// Box2D's heap, counted through its allocator hook: live and peak bytes.
struct HeapCount {
  double live = 0, peak = 0;
};
HeapCount g_heap;
void* countedAlloc(int32 size, void*) {
  auto* p = static_cast<double*>(std::malloc(size_t(size) + 16));
  if (!p) std::abort();
  p[0] = size;
  g_heap.live += size;
  g_heap.peak = std::max(g_heap.peak, g_heap.live);
  return p + 2;
}
void countedFree(void* mem, void*) {
  double* p = static_cast<double*>(mem) - 2;
  g_heap.live -= p[0];
  std::free(p);
}

int budget(int argc, char** argv) {
  if (argc < 3) return 2;
  b2SetAllocFreeCallbacks(countedAlloc, countedFree, nullptr);
  const std::string text = readFile(argv[2]);
  const std::string quality = argc > 3 ? readFile(argv[3]) : std::string();
  const int steps = argc > 4 ? std::atoi(argv[4]) : 1;
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point a) { return std::chrono::duration<double, std::milli>(clock::now() - a).count(); };
  SceneResult parsed = parseScene(text.data(), uint32_t(text.size()));
  const BudgetCheck estimate = checkBudget(parsed.scene, QualitySpec{});
  const Estimate& e = estimate.total;
  auto t = clock::now();
  const int32_t world = phago_world_create(text.data(), uint32_t(text.size()), 1);
  const double createMs = ms(t);
  if (world < 0) {
    std::printf("{\"status\":%d,\"error\":\"%s\",\"createMs\":%.1f,\"estimatedMB\":%.1f,\"estimatedStepMs\":%.0f}\n",
                world, phago_last_error(), createMs, e.bytes / (1 << 20), e.work / 1e6);
    return 0;
  }
  const double createdMB = g_heap.live / (1 << 20);
  t = clock::now();
  int32_t status = quality.empty() ? 0 : phago_world_set_quality(world, quality.data(), uint32_t(quality.size()));
  const double qualityMs = ms(t);
  t = clock::now();
  phago_world_step(world, 1);
  const double firstStepMs = ms(t);
  t = clock::now();
  for (int i = 1; i < steps; ++i) phago_world_step(world, 1);
  const double laterStepMs = steps > 1 ? ms(t) / (steps - 1) : 0;
  const double peakMB = g_heap.peak / (1 << 20);
  t = clock::now();
  phago_world_destroy(world);
  const double destroyMs = ms(t);
  std::printf("{\"estimatedBodies\":%.0f,\"estimatedJoints\":%.0f,\"estimatedParticles\":%.0f,"
              "\"estimatedContacts\":%.0f,\"estimatedMB\":%.1f,\"estimatedStepMs\":%.0f,\"createMs\":%.1f,"
              "\"createdMB\":%.1f,\"qualityStatus\":%d,\"qualityMs\":%.1f,\"firstStepMs\":%.1f,"
              "\"laterStepMs\":%.1f,\"peakMB\":%.1f,\"destroyMs\":%.1f}\n",
              e.bodies, e.joints, e.particles, e.contacts, e.bytes / (1 << 20), e.work / 1e6, createMs, createdMB, status,
              qualityMs, firstStepMs, laterStepMs, peakMB, destroyMs);
  return 0;
}

int greedy(int argc, char** argv) {
  if (argc < 7) return 2;
  const QualitySpec q = level(argv[3]);
  const double seconds = std::atof(argv[4]);
  const uint32_t first = uint32_t(std::atoi(argv[5])), seeds = uint32_t(std::atoi(argv[6]));
  const float overshoot = argc > 7 ? float(std::atof(argv[7])) : bench::kGreedyOvershoot;
  uint64_t improper = 0, leaks = 0, violations = 0;
  for (uint32_t seed = first; seed < first + seeds; ++seed) {
    auto w = makeWorld(argv[2], q, seed);
    if (!w->player()) return 2;
    uint32_t seedLeaks = 0, seedViolations = 0;
    std::string firstViolation, firstImproper;
    while (w->time() < seconds) {
      bench::greedyInput(*w, overshoot);
      w->step(1);
      for (const Event& e : w->events()) {
        seedLeaks += e.type == EventType::ParticleLeaked;
        if (e.type == EventType::ImproperEntry && firstImproper.empty())
          firstImproper = "object " + std::to_string(e.subject) + " at t=" + std::to_string(w->time());
      }
      if (auto v = checkInvariants(*w))
        if (!seedViolations++) firstViolation = describe(*v) + " at t=" + std::to_string(w->time());
    }
    const uint32_t seedImproper = w->absorption().improperEntries();
    improper += seedImproper, leaks += seedLeaks, violations += seedViolations;
    std::fprintf(stderr, "  seed %u: improper %u (%s), leaks %u, violations %u (%s), eaten %u\n", seed, seedImproper,
                 firstImproper.c_str(), seedLeaks, seedViolations, firstViolation.c_str(),
                 w->player()->consumedAgar + w->player()->consumedRigid);
  }
  std::printf("{\"level\":\"%s\",\"seeds\":%u,\"seconds\":%.1f,\"improper\":%llu,\"leaks\":%llu,"
              "\"violations\":%llu}\n",
              q.name.c_str(), seeds, seconds, (unsigned long long)improper, (unsigned long long)leaks,
              (unsigned long long)violations);
  return improper || leaks || violations ? 1 : 0;
}

} // namespace

int chemistry(int argc, char** argv) {
  if (argc < 4) return 2;
  auto w = makeWorld(argv[2], QualitySpec{}, 1);
  if (!w->chemistry()) {
    std::fprintf(stderr, "%s has no chemistry\n", argv[2]);
    return 1;
  }
  const int steps = int(std::atof(argv[3]) / w->timeStep());
  const float dt = w->timeStep();
  // The world steps as usual (bacteria swim, divide, release); the update it did is repeated on
  // a copy of the field, timed alone: what the field adds to a step.
  double fieldMs = 0, worst = 0, stepMs = 0;
  // The median too: on a shared machine a few preempted steps dominate the mean.
  std::vector<double> each;
  for (int i = 0; i < steps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    w->step(1);
    const auto t1 = std::chrono::steady_clock::now();
    ChemicalField copy = *w->chemistry();
    const auto t2 = std::chrono::steady_clock::now();
    for (const auto& b : w->bacteria())
      if (b->stage == Stage::Free && b->spec().release > 0) copy.deposit(b->position(), b->spec().release * dt, b->spec().releases);
    copy.step(dt);
    const auto t3 = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(t3 - t2).count();
    fieldMs += ms;
    each.push_back(ms);
    worst = std::max(worst, ms);
    stepMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
  }
  const ChemicalField& f = *w->chemistry();
  std::sort(each.begin(), each.end());
  std::printf("{\"scene\":\"%s\",\"steps\":%d,\"columns\":%d,\"rows\":%d,\"attractants\":%d,\"substeps\":%d,"
              "\"bacteria\":%zu,\"fieldMsPerStep\":%.4f,\"fieldMsMedian\":%.4f,\"fieldMsWorst\":%.4f,\"worldMsPerStep\":%.3f}\n",
              argv[2], steps, f.columns(), f.rows(), f.attractants(), f.substeps(dt), w->bacteria().size(),
              fieldMs / steps, each.empty() ? 0.0 : each[each.size() / 2], worst, stepMs / steps);
  return 0;
}

int main(int argc, char** argv) {
  const char* cmd = argc > 1 ? argv[1] : "";
  int rc = 2;
  if (!std::strcmp(cmd, "cost")) rc = cost(argc, argv);
  else if (!std::strcmp(cmd, "accuracy")) rc = accuracy(argc, argv);
  else if (!std::strcmp(cmd, "chemistry")) rc = chemistry(argc, argv);
  else if (!std::strcmp(cmd, "crawl")) rc = crawl(argc, argv);
  else if (!std::strcmp(cmd, "soak")) rc = bench::soak(argc, argv);
  else if (!std::strcmp(cmd, "replay")) rc = replay(argc, argv);
  else if (!std::strcmp(cmd, "budget")) rc = budget(argc, argv);
  else if (!std::strcmp(cmd, "greedy")) rc = greedy(argc, argv);
  if (rc == 2) std::fprintf(stderr, "usage: see the comment at the top of wasm/bench/bench.cpp\n");
  return rc;
}
