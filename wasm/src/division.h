// Cell division and fusion of the player's cells (issue 16). On a split press every cell of the
// player's that is big enough forms a furrow perpendicular to the goal direction: two pairs of
// links facing each other across it are drawn together by shrinking distance joints, while links
// are inserted on both sides (two round daughters need about sqrt 2 times the membrane of one),
// and when the pairs meet the chain is cut into two loops (Amoeba::divide). Two of the player's
// cells that touch, both past the cooldown, draw the two touching pairs of links together and join
// into one loop (Amoeba::fuse); over slimTime the joined chain's two membranes are then drawn in to
// one cell's and the surplus links shed (Amoeba::settleMembrane), as a furrow that lets go without
// closing gives back the membrane it grew. The chain surgery happens between steps (cell_surgery.cpp);
// the furrow is in furrow.cpp, the zipper and the drawing in in fusion.cpp.
// AI amoeboid cells (rivals and the others) divide the same way, on their own, once they grow past
// their spec's divideAt; they never fuse. No division takes the dish past division.maxAmoebas cells.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <vector>

#include "events.h"
#include "population.h"
#include "scene.h"

namespace phago {

enum class Remodel : uint32_t { None = 0, Dividing = 1, Fusing = 2 };

class Division {
public:
  explicit Division(const DivisionSpec& rules) : rules_(rules) {}
  Division(const Division&) = delete;
  Division& operator=(const Division&) = delete;

  // Before the physics step: on a split press starts a furrow in every cell that may divide,
  // then draws the furrows and zippers on and grows the furrowing cells' membrane.
  void beforeStep(Population& pop, b2World& world, bool splitPressed, b2Vec2 goal, double time);
  // After it: cuts the furrows that closed, joins the zippers that closed (handing absorbed
  // objects to the cell that holds them) and starts zippers between touching cells.
  void afterStep(Population& pop, b2World& world, uint32_t& nextId, float dt, double time, EventList& events);
  // A quality change rebuilds chains: release() frees the joints first, rebind() draws the furrows
  // on the new links (from where they are) and drops the zippers (touching cells start again).
  void release(b2World& world, Population& pop);
  void rebind(Population& pop, b2World& world);

  // Big enough, not swallowing, and room for one more of the player's cells.
  bool canDivide(const Population& pop, const Amoeba& cell) const;
  // All of canDivide but the swallowing.
  bool roomToDivide(const Population& pop, const Amoeba& cell) const;
  // An AI cell past its divideAt, free, aiInterval after its last division, big enough for two
  // daughters, and room in the dish.
  bool dueToDivide(const Population& pop, const Amoeba& cell, double time) const;
  Remodel stage(uint32_t cell) const;
  float progress(uint32_t cell) const; // of the furrow or zipper, 0..1
  float fuseCooldown(const Amoeba& cell, double time) const;
  uint32_t playerCells(const Population& pop) const;

private:
  struct Pull {
    b2Body* a;
    b2Body* b;
    b2DistanceJoint* joint;
    float from; // the length when the pull began
  };
  struct Furrow {
    uint32_t cell;
    b2Vec2 across; // the furrow's direction (perpendicular to the goal's)
    // drawn: seconds the pulls have been drawn in (elapsed, less the steps they waited for the
    // membrane); t0: drawn when the pulls began (later than 0 after a quality change).
    float elapsed, drawn, t0;
    std::vector<Pull> pulls; // rungs k = -1, 0: links i + k and j - k (the daughters' closing joints)
    int want[2];             // links each daughter-to-be grows to (side 0 keeps i..j, side 1 gets j+1..i-1)
    std::vector<const b2Body*> born; // links inserted by this furrow
    b2Vec2 ends[2]; // where links i and j were when release() freed the joints
  };
  struct Zipper {
    uint32_t cell, other;
    float elapsed;
    std::vector<Pull> pulls; // (a, b) and (a + 1, b - 1)
  };
  struct Slim {
    uint32_t cell;
    float from; // the rest length when the drawing in began
  };

  // A furrow or zipper that has not closed this long after its schedule gives up rather than
  // cut a chain across a gap its links cannot span.
  static constexpr float kGrace = 0.6f;

  static size_t indexOf(const Amoeba& cell, const b2Body* link);
  static bool passingGate(const Population& pop, const Amoeba& cell);
  static bool holdingStill(const Population& pop, const Amoeba& cell);
  static bool swallowing(const Population& pop, const Amoeba& cell);
  static bool holdsRigidCell(const Population& pop, const Amoeba& cell);
  bool slimming(uint32_t cell) const;
  bool bigEnough(const Amoeba& cell) const; // each daughter at least minArea, enough links for two loops
  bool roomInDish(const Population& pop) const; // cells plus furrows under way below maxAmoebas
  bool startFurrow(Amoeba& cell, b2World& world, b2Vec2 goal);
  void drawFurrow(Furrow& f, Amoeba& cell, b2World& world, size_t i, size_t j);
  static void planMembrane(const Amoeba& cell, Furrow& f, size_t i, size_t j);
  static void growMembrane(Furrow& f, Amoeba& cell);
  static void steerHeld(Population& pop, const Amoeba& cell, const Furrow& f);
  void closeFurrows(Population& pop, b2World& world, uint32_t& nextId, float dt, double time, EventList& events);
  void closeZippers(Population& pop, b2World& world, float dt, EventList& events);
  void slimFused(Population& pop, float dt);
  bool tryZipper(Population& pop, Amoeba& a, Amoeba& b, b2World& world, double time);
  static Pull pull(b2World& world, b2Body* a, b2Body* b, float hz);
  static void draw(std::vector<Pull>& pulls, float rest, float t);
  static bool closed(const std::vector<Pull>& pulls, size_t count, float reach);
  static void free(b2World& world, std::vector<Pull>& pulls);

  DivisionSpec rules_;
  std::vector<Furrow> furrows_;
  std::vector<Zipper> zippers_;
  std::vector<Slim> slims_; // fused cells, and cells whose furrow let go, whose membrane is drawn in
  std::vector<uint32_t> waiting_; // cells whose split press waits for a pellet to pass their gate
};

} // namespace phago
