#include "soak.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "bench_world.h"
#include "cell_area.h"
#include "invariants.h"
#include "phago.h"
#include "polygon.h"
#include "scenario.h"
#include "wanderer.h"
#include "world.h"

namespace phago::bench {
namespace {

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
  // Every event of the round about a rigid cell or an amoeba (absorptions, engulfings, digestions,
  // divisions, fusions: kind 2 or 5, type as events.h numbers it), and in the trace's steps a line
  // per rigid cell: stage, owner, scale, kernel, its least distance to its rings' satellites, and
  // what its kernel touches (kind:id).
  if (trace)
    for (const Event& e : w.events())
      if (e.kind == ObjectKind::RigidCell || e.kind == ObjectKind::Amoeba)
        std::fprintf(stderr, "E %zu kind%d type%d s%u by%u at(%.2f,%.2f)\n", step, int(e.kind), int(e.type), e.subject,
                     e.cell, e.x, e.y);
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

} // namespace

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

} // namespace phago::bench
