#include <cmath>

#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {
const std::string kOnePlatelet = R"({"format":"phago-scene","version":1,"dish":{"width":60,"height":60},
  "platelets":[{"at":[[0,0]],"radius":5}]})";
}

TEST(Platelet, HasARingOnSpringsAKernelAnInterlayerAndAnAnchor) {
  auto world = makeWorld(kOnePlatelet);
  ASSERT_EQ(world->platelets().size(), 1u);
  const Platelet& p = *world->platelets()[0];
  EXPECT_EQ(p.satellites().size(), 20u);
  EXPECT_EQ(world->dynamicBodies(), 22); // satellites + kernel + interlayer; the anchor is static
  int springs = 0, ropes = 0;
  for (b2JointEdge* e = p.kernel()->GetJointList(); e; e = e->next) {
    if (e->joint->GetType() == e_distanceJoint)
      springs += static_cast<b2DistanceJoint*>(e->joint)->GetFrequency() > 0;
    ropes += e->joint->GetType() == e_ropeJoint;
  }
  EXPECT_EQ(springs, 20);
  EXPECT_EQ(ropes, 1);
  EXPECT_EQ(world->particleCount(), 0) << "no amoeba, so no particle system";
}

TEST(Platelet, ReturnsToItsAnchorAfterAPush) {
  auto world = makeWorld(kOnePlatelet);
  const Platelet& p = *world->platelets()[0];
  for (int i = 0; i < 30; ++i) {
    p.kernel()->ApplyForceToCenter(b2Vec2(4000, 0), true);
    for (b2Body* s : p.satellites()) s->ApplyForceToCenter(b2Vec2(100, 0), true);
    world->step(1);
  }
  const float pushed = (p.kernel()->GetPosition() - p.anchor()).Length();
  EXPECT_GT(pushed, 1.0f);
  EXPECT_LE(pushed, world->scene().platelets[0].anchor.maxDistance + 0.1f) << "the rope caps the excursion";
  for (int i = 0; i < 600; ++i) world->step(1);
  EXPECT_LT((p.kernel()->GetPosition() - p.anchor()).Length(), 0.2f);
}

TEST(Platelet, KernelStaysInsideItsRing) {
  auto world = makeWorld(kOnePlatelet);
  const Platelet& p = *world->platelets()[0];
  for (int i = 0; i < 120; ++i) {
    p.satellites()[0]->ApplyForceToCenter(b2Vec2(-300, 0), true);
    world->step(1);
  }
  std::vector<b2Vec2> ring;
  for (b2Body* s : p.satellites()) ring.push_back(s->GetPosition());
  float minDist = 1e9f;
  for (const b2Vec2& v : ring) minDist = std::fmin(minDist, (v - p.kernel()->GetPosition()).Length());
  EXPECT_GT(minDist, p.kernelRadius());
}

TEST(Platelet, RingsNeverFoldWhenTheCellCrawlsThroughThem) {
  // The crawl that once folded a platelet (seed 1, straight right): satellites must keep their
  // order around the kernel, or the texture creases.
  auto world = makeWorld(readScene("demo"), 1);
  for (int i = 0; i < 1200; ++i) {
    world->setInput(world->player()->centroid() + b2Vec2(40, 0), PHAGO_BUTTON_MOVE);
    world->step(1);
    for (const auto& p : world->platelets()) {
      const b2Vec2 c = p->kernel()->GetPosition();
      const int n = int(p->satellites().size());
      for (int k = 0; k < n; ++k) {
        const b2Vec2 a = p->satellites()[size_t(k)]->GetPosition() - c;
        const b2Vec2 b = p->satellites()[size_t((k + 1) % n)]->GetPosition() - c;
        ASSERT_GT(a.x * b.y - a.y * b.x, 0) << "platelet " << p->id() << " satellites " << k << " and " << (k + 1) % n
                                            << " out of order at step " << i;
      }
    }
  }
}
