// The joint and shape types this build of LiquidFun leaves out
// (wasm/third_party/liquidfun-unused-types.patch): reaching one stops the program with a message
// naming it, never a joint or fixture that silently does nothing; the kept types still work.
#include <algorithm>

#include <Box2D/Box2D.h>

#include <gtest/gtest.h>

namespace {

struct TwoBodies {
  b2World world{b2Vec2(0, 0)};
  b2Body* a;
  b2Body* b;
  TwoBodies() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    a = world.CreateBody(&def);
    def.position.Set(1, 0);
    b = world.CreateBody(&def);
  }
};

} // namespace

TEST(LiquidFunTypes, ALeftOutJointTypeStopsWithItsName) {
  TwoBodies t;
  b2RevoluteJointDef def;
  def.Initialize(t.a, t.b, b2Vec2(0.5f, 0));
  EXPECT_DEATH(t.world.CreateJoint(&def), "joint type 1 is not built in");
}

TEST(LiquidFunTypes, AnEdgeOrChainFixtureStopsWithItsName) {
  TwoBodies t;
  b2EdgeShape edge;
  edge.Set(b2Vec2(0, 0), b2Vec2(1, 0));
  EXPECT_DEATH(t.a->CreateFixture(&edge, 1), "fixture shape type 1 is not built in");
  b2Vec2 points[] = {{0, 0}, {1, 0}, {1, 1}};
  b2ChainShape chain;
  chain.CreateChain(points, 3);
  EXPECT_DEATH(t.a->CreateFixture(&chain, 1), "fixture shape type 3 is not built in");
}

TEST(LiquidFunTypes, TheJointsAndShapesTheCoreMakesAreBuiltIn) {
  TwoBodies t;
  b2CircleShape circle;
  circle.m_radius = 0.5f;
  b2PolygonShape box;
  box.SetAsBox(0.5f, 0.5f);
  t.a->CreateFixture(&circle, 1);
  t.b->CreateFixture(&box, 1);
  b2DistanceJointDef distance;
  distance.Initialize(t.a, t.b, t.a->GetPosition(), t.b->GetPosition());
  b2RopeJointDef rope;
  rope.bodyA = t.a;
  rope.bodyB = t.b;
  rope.maxLength = 2;
  EXPECT_EQ(t.world.CreateJoint(&distance)->GetType(), e_distanceJoint);
  EXPECT_EQ(t.world.CreateJoint(&rope)->GetType(), e_ropeJoint);
  // Two small boxes thrown down, one at each: a circle-polygon and a polygon-polygon contact
  // (jointed bodies do not collide with each other).
  b2PolygonShape small;
  small.SetAsBox(0.2f, 0.2f);
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.linearVelocity.Set(0, -5);
  def.position.Set(0, 2);
  b2Body* onCircle = t.world.CreateBody(&def);
  onCircle->CreateFixture(&small, 1);
  def.position.Set(1, 2);
  b2Body* onBox = t.world.CreateBody(&def);
  onBox->CreateFixture(&small, 1);
  int mostTouching = 0;
  for (int i = 0; i < 20; ++i) {
    t.world.Step(1.0f / 60, 8, 3);
    int touching = 0;
    for (b2Contact* c = t.world.GetContactList(); c; c = c->GetNext()) touching += c->IsTouching();
    mostTouching = std::max(mostTouching, touching);
  }
  EXPECT_EQ(mostTouching, 2);
  EXPECT_GT(onCircle->GetPosition().y - t.a->GetPosition().y, 0.6f);
  EXPECT_GT(onBox->GetPosition().y - t.b->GetPosition().y, 0.6f);
  EXPECT_LT(b2Distance(t.a->GetPosition(), t.b->GetPosition()), 1.05f);
}
