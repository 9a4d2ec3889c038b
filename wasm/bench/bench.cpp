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
//                                                             steps of each round (traceStep)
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
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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
#include "wanderer.h"
#include "world.h"

using namespace phago;

namespace {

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

// PHAGO_SOAK_TRACE="from,to[,every]": a line per amoeba for those steps of each round (stage,
// owner, scale, centroid, area and target, stretch, particles outside: where, nearest link, its
// gap); PHAGO_SOAK_DUMP="from,to,every,prefix": every outline and particle at those steps (prefix<step>.txt), for plotting.
void traceStep(const World& w, size_t step) {
  static const char* trace = std::getenv("PHAGO_SOAK_TRACE");
  static const char* dump = std::getenv("PHAGO_SOAK_DUMP");
  size_t from = 0, to = 0, every = 1;
  if (trace) std::sscanf(trace, "%zu,%zu,%zu", &from, &to, &every);
  if (trace && step >= from && step <= to && (step - from) % every == 0)
    for (const auto& a : w.amoebas()) {
      const CellArea* c = a->areaConstraint();
      std::fprintf(stderr, "T %zu a%u st%d own%u sc%.3f c(%.2f,%.2f) area%.1f tgt%.1f room%.1f incl%.1f links%zu str%.3f out%u\n",
                   step, a->id(), int(a->stage), a->owner, a->scale(), a->centroid().x, a->centroid().y, a->area(),
                   c ? c->target() : 0.f, c ? c->held().room : 0.f, c ? c->held().inclusions : 0.f, a->links().size(),
                   a->maxStretch(), a->outside());
      const auto& o = a->outline();
      const b2Vec2* pos = a->particles().GetPositionBuffer();
      for (int32 i = 0; i < a->particleCount(); ++i) {
        if (pointInPolygon(o.data(), o.size(), pos[i])) continue;
        size_t best = 0;
        float d = 1e9f;
        for (size_t k = 0; k < o.size(); ++k) {
          const b2Vec2 p = o[k], q = o[(k + 1) % o.size()], e = q - p;
          const float t = std::fmax(0.f, std::fmin(1.f, b2Dot(pos[i] - p, e) / std::fmax(1e-9f, e.LengthSquared())));
          const float dk = (pos[i] - (p + t * e)).Length();
          if (dk < d) d = dk, best = k;
        }
        std::fprintf(stderr, "  out p%u (%.2f,%.2f) v(%.2f,%.2f) link%zu d%.2f gap%.2f\n", a->particleTag(i).id, pos[i].x,
                     pos[i].y, a->particles().GetVelocityBuffer()[i].x, a->particles().GetVelocityBuffer()[i].y, best, d,
                     (o[(best + 1) % o.size()] - o[best]).Length());
      }
    }
  // Rigid cells (issue 17, ultra's free shrunk paramecium): every absorption event of one, and in
  // the trace's steps a line each: stage, owner, scale, kernel, its least distance to its rings'
  // satellites, and what its kernel touches (kind:id).
  if (trace)
    for (const Event& e : w.events())
      if (e.kind == ObjectKind::RigidCell)
        std::fprintf(stderr, "E %zu type%d r%u by%u at(%.2f,%.2f)\n", step, int(e.type), e.subject, e.cell, e.x, e.y);
  if (trace && step >= from && step <= to && (step - from) % every == 0)
    for (const auto& r : w.rigidCells()) {
      const b2Vec2 k = r->position(), v = r->kernel()->GetLinearVelocity();
      float outer = 1e9f, inner = 1e9f;
      for (const b2Body* b : r->outer()) outer = std::fmin(outer, (b->GetPosition() - k).Length());
      for (const b2Body* b : r->inner()) inner = std::fmin(inner, (b->GetPosition() - k).Length());
      std::fprintf(stderr, "R %zu r%u st%d own%u sc%.3f k(%.2f,%.2f) v(%.2f,%.2f) outer%.2f inner%.2f touches", step,
                   r->id(), int(r->stage), r->owner, r->scale(), k.x, k.y, v.x, v.y, outer, inner);
      for (const b2ContactEdge* c = r->kernel()->GetContactList(); c; c = c->next)
        if (c->contact->IsTouching()) std::fprintf(stderr, " %u:%u", uint32_t(kindOf(c->other)), idOf(c->other));
      std::fprintf(stderr, "\n");
    }
  size_t first = 0, last = 0, each = 1;
  char prefix[200] = "";
  if (!dump || std::sscanf(dump, "%zu,%zu,%zu,%199s", &first, &last, &each, prefix) != 4 || step < first ||
      step > last || (step - first) % each)
    return;
  const std::string file = std::string(prefix) + std::to_string(step) + ".txt";
  FILE* f = std::fopen(file.c_str(), "w");
  for (const auto& a : w.amoebas()) {
    std::fprintf(f, "amoeba %u %d %u %.3f", a->id(), int(a->stage), a->owner, a->linkRadius());
    for (const b2Vec2& v : a->outline()) std::fprintf(f, " %.3f %.3f", v.x, v.y);
    std::fprintf(f, "\nparticles %u %.3f", a->id(), a->particles().GetRadius());
    const b2Vec2* pos = a->particles().GetPositionBuffer();
    for (int32 i = 0; i < a->particleCount(); ++i) std::fprintf(f, " %.3f %.3f", pos[i].x, pos[i].y);
    std::fprintf(f, "\n");
  }
  for (const auto& p : w.platelets()) {
    std::fprintf(f, "platelet %u %.3f", p->id(), p->satelliteRadius());
    for (int i = 0; i < p->vertexCount(); ++i) std::fprintf(f, " %.3f %.3f", p->vertex(i).x, p->vertex(i).y);
    std::fprintf(f, "\n");
  }
  for (const auto& r : w.rigidCells()) {
    std::fprintf(f, "rigid %u %.3f %.3f %.3f", r->id(), r->satelliteRadius(), r->position().x, r->position().y);
    for (const auto* ring : {&r->outer(), &r->inner()})
      for (const b2Body* b : *ring) std::fprintf(f, " %.3f %.3f", b->GetPosition().x, b->GetPosition().y);
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

int soak(int argc, char** argv) {
  if (argc < 5) return 2;
  const QualitySpec q = level(argv[3]);
  const double minutes = std::atof(argv[4]);
  // To replay one round of a long soak alone: its seed, and the steps of the rounds before it,
  // which the line that starts its round names.
  const uint32_t firstSeed = argc > 5 ? uint32_t(std::atoi(argv[5])) : 1;
  const auto started = std::chrono::steady_clock::now();
  const uint64_t stepsBefore = argc > 6 ? std::strtoull(argv[6], nullptr, 10) : 0;
  uint64_t steps = 0, violations = 0;
  // Issue 17: every engulfing the events record (started, ended inside, ended outside). Each
  // amoeba's stage is followed step to step: a change with no event of its kind is unrecorded.
  uint64_t engulfStarted = 0, engulfed = 0, engulfFailed = 0, unrecorded = 0;
  // The inputs of each round, for the replay at the end: a fresh world given them must reach the
  // same hash. A round ends as the game's does when the player's cell is engulfed; the next one
  // starts on the next seed, until the minutes are played.
  struct Input {
    b2Vec2 goal, view;
    uint32_t buttons;
  };
  struct Round {
    uint32_t seed;
    std::vector<Input> inputs;
    uint32_t hash;
  };
  std::vector<Round> rounds;
  // Issue 16: divisions (the player's and AI cells') and fusions.
  uint64_t divided = 0, fused = 0;
  size_t amoebas = 0;
  std::string first;
  // Per invariant: steps that break it and the first of them (round seed, step in the round, what).
  struct Kind {
    uint64_t steps = 0;
    std::string first;
  };
  std::map<std::string, Kind> kinds;
  uint32_t eaten = 0;
  double played = 0;
  int reported = 0;
  while (played < minutes * 60) {
    const uint32_t seed = firstSeed + uint32_t(rounds.size());
    auto w = makeWorld(argv[2], q, seed);
    if (!w->player()) return 2;
    Wanderer ai(seed, w->dish().min, w->dish().max);
    const uint64_t splitEvery = uint64_t(std::lround(15 / w->timeStep()));
    Round round{seed, {}, 0};
    const uint64_t stepsBeforeRound = stepsBefore + steps; // `soak ... <seed> <this>` replays the round alone
    std::fprintf(stderr, "  %s: round of seed %u starts after %llu steps\n", q.name.c_str(), seed,
                 (unsigned long long)stepsBeforeRound);
    std::vector<std::pair<uint32_t, Stage>> stages;
    while (played + w->time() < minutes * 60 && w->player()->stage < Stage::Absorbed) {
      // Crawls to random goals; every third ten seconds it holds consume as well, and every 15 s it
      // presses split for a step (the sisters fuse again once they touch after the cooldown).
      const uint32_t consume = (int(w->time() / 10) % 3 == 2) ? PHAGO_BUTTON_CONSUME : 0;
      const uint32_t split = (stepsBefore + steps) % splitEvery == splitEvery - 1 ? PHAGO_BUTTON_SPLIT : 0;
      const Input in{ai.goal(w->player()->centroid(), w->timeStep()), w->player()->centroid(),
                     PHAGO_BUTTON_MOVE | consume | split};
      round.inputs.push_back(in);
      w->setInput(in.goal, in.buttons);
      w->setView(in.view, b2Vec2(bench::kViewHalfWidth, bench::kViewHalfHeight));
      w->step(1);
      ++steps;
      auto recorded = [&](uint32_t id, EventType type) {
        for (const Event& e : w->events())
          if (e.type == type && e.subject == id) return true;
        return false;
      };
      for (const Event& e : w->events()) {
        engulfStarted += e.type == EventType::EngulfingStarted;
        engulfed += e.type == EventType::Engulfed;
        engulfFailed += e.type == EventType::EngulfingFailed;
        divided += e.type == EventType::Divided;
        fused += e.type == EventType::Fused;
      }
      std::vector<std::pair<uint32_t, Stage>> now;
      for (const auto& a : w->amoebas()) {
        now.push_back({a->id(), a->stage});
        auto was = std::find_if(stages.begin(), stages.end(), [&](const auto& p) { return p.first == a->id(); });
        const Stage before = was == stages.end() ? Stage::Free : was->second;
        if (before == a->stage) continue;
        const bool ok =
            (before == Stage::Free && a->stage == Stage::Absorbing && recorded(a->id(), EventType::EngulfingStarted)) ||
            (before == Stage::Absorbing && a->stage == Stage::Free && recorded(a->id(), EventType::EngulfingFailed)) ||
            (before == Stage::Absorbing && a->stage >= Stage::Absorbed && recorded(a->id(), EventType::Engulfed)) ||
            (before >= Stage::Absorbed && a->stage >= Stage::Absorbed);
        if (!ok && !unrecorded++ && first.empty())
          first = "engulfing of amoeba " + std::to_string(a->id()) + " unrecorded at step " + std::to_string(steps);
      }
      // An amoeba gone is digested (or fused into its sister): its event says so.
      for (const auto& p : stages)
        if (std::none_of(now.begin(), now.end(), [&](const auto& n) { return n.first == p.first; }) &&
            !recorded(p.first, EventType::Consumed) && !recorded(p.first, EventType::Fused) && !unrecorded++ && first.empty())
          first = "amoeba " + std::to_string(p.first) + " gone unrecorded at step " + std::to_string(steps);
      stages.swap(now);
      traceStep(*w, round.inputs.size());
      if (auto v = checkInvariants(*w)) {
        if (!violations++ && first.empty()) first = describe(*v) + " at step " + std::to_string(steps);
        Kind& k = kinds[v->invariant];
        if (!k.steps++)
          k.first = "seed " + std::to_string(seed) + " (after " + std::to_string(stepsBeforeRound) + " steps) step " +
                    std::to_string(round.inputs.size()) + " (t " +
                    std::to_string(w->time()) + " s): " + describe(*v);
      }
      if (int((played + w->time()) / 60) > reported) {
        reported = int((played + w->time()) / 60);
        std::fprintf(stderr, "  %s: %d of %.0f simulated minutes, round of seed %u, %llu steps checked, %llu violations%s%s\n",
                     q.name.c_str(), reported, minutes, seed, (unsigned long long)steps,
                     (unsigned long long)violations, first.empty() ? "" : ", first: ", first.c_str());
      }
    }
    w->step(0);
    round.hash = w->state()[layout::header::kHash];
    played += w->time();
    eaten += w->player()->consumedAgar + w->player()->consumedRigid;
    amoebas = w->amoebas().size();
    rounds.push_back(std::move(round));
  }
  const double soakSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // The replay: the same scene, seed, level and inputs, no checks.
  uint32_t replayMismatches = 0;
  for (const Round& round : rounds) {
    auto r = makeWorld(argv[2], q, round.seed);
    for (const Input& in : round.inputs) {
      r->setInput(in.goal, in.buttons);
      r->setView(in.view, b2Vec2(bench::kViewHalfWidth, bench::kViewHalfHeight));
      r->step(1);
    }
    r->step(0);
    replayMismatches += r->state()[layout::header::kHash] != round.hash;
  }
  const double totalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  for (const auto& [name, k] : kinds)
    std::fprintf(stderr, "  %s: %llu steps, first %s\n", name.c_str(), (unsigned long long)k.steps, k.first.c_str());
  std::printf("{\"level\":\"%s\",\"minutes\":%.1f,\"rounds\":%zu,\"stepsChecked\":%llu,\"violations\":%llu,\"first\":\"%s\","
              "\"consumed\":%u,\"engulfingsStarted\":%llu,\"engulfed\":%llu,\"engulfingsFailed\":%llu,"
              "\"engulfingsUnrecorded\":%llu,\"lastHash\":%u,\"replayMismatches\":%u,\"soakWallSeconds\":%.0f,"
              "\"replayWallSeconds\":%.0f,\"divided\":%llu,\"fused\":%llu,\"amoebas\":%zu}\n",
              q.name.c_str(), minutes, rounds.size(), (unsigned long long)steps, (unsigned long long)violations,
              first.c_str(), eaten, (unsigned long long)engulfStarted, (unsigned long long)engulfed,
              (unsigned long long)engulfFailed, (unsigned long long)unrecorded, rounds.back().hash, replayMismatches,
              soakSeconds, totalSeconds - soakSeconds, (unsigned long long)divided, (unsigned long long)fused, amoebas);
  return violations || unrecorded || replayMismatches ? 1 : 0;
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
  else if (!std::strcmp(cmd, "soak")) rc = soak(argc, argv);
  else if (!std::strcmp(cmd, "replay")) rc = replay(argc, argv);
  else if (!std::strcmp(cmd, "budget")) rc = budget(argc, argv);
  else if (!std::strcmp(cmd, "greedy")) rc = greedy(argc, argv);
  if (rc == 2) std::fprintf(stderr, "usage: see the comment at the top of wasm/bench/bench.cpp\n");
  return rc;
}
