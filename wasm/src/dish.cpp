#include "dish.h"

#include "collision.h"

namespace phago {

Dish dishBounds(const DishSpec& spec) {
  const b2Vec2 c(spec.x, spec.y), half(spec.width / 2, spec.height / 2);
  return {nullptr, c - half, c + half};
}

Dish createDish(b2World& world, const DishSpec& spec) {
  b2BodyDef def;
  b2Body* walls = world.CreateBody(&def);
  const float hw = spec.width / 2, hh = spec.height / 2, t = spec.wallThickness;
  const b2Vec2 c(spec.x, spec.y);
  b2PolygonShape box;
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.friction = spec.friction;
  fixture.filter.categoryBits = kWall;
  const struct { float cx, cy, ex, ey; } sides[] = {
      {0, -hh - t / 2, hw + t, t / 2}, {0, hh + t / 2, hw + t, t / 2},
      {-hw - t / 2, 0, t / 2, hh + t}, {hw + t / 2, 0, t / 2, hh + t}};
  for (const auto& s : sides) {
    box.SetAsBox(s.ex, s.ey, c + b2Vec2(s.cx, s.cy), 0);
    walls->CreateFixture(&fixture);
  }
  return {walls, c - b2Vec2(hw, hh), c + b2Vec2(hw, hh)};
}

} // namespace phago
