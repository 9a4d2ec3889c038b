// A scene as validated data: what the world builds, nothing more. Parsed from JSON by
// scene.cpp, which names the field and the reason for every rejection.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace phago {

struct Range {
  float min = 0, max = 0;
};

struct PhysicsSpec {
  float timeStep = 1.0f / 60.0f;
  int velocityIterations = 8;
  int positionIterations = 4;
  int particleIterations = 4;
  float linearDamping = 2.5f; // low Reynolds number: nothing coasts
};

struct DishSpec {
  float x = 0, y = 0; // centre
  float width = 170, height = 120, wallThickness = 2;
  float friction = 0.3f; // of the walls
};

struct ChainSpec {
  float linkRadius = 0.78f;  // thesis 3.1.2: the most reasonable chain circle radius
  float linkSpacing = 1.2f;  // rest distance between neighbouring circle centres
  float maxStretch = 1.25f;  // the most a link may reach, as a multiple of its rest length (the rope's)
  float density = 1.0f;
  float friction = 0.1f;
  // Membrane reserve: the chain's rest length as a multiple of the circle's. A circle is the
  // shortest outline of its area, so a cell that keeps its area can change shape only with
  // spare membrane, as a real cell keeps it in folds: its roundness (4 pi A / P^2) can fall to
  // 1 / reserve^2, where every link reaches its rest length and the rope (the membrane unfolded)
  // holds it. 1.25 lets the crawl reach 0.75; 1.20 only just 0.78.
  float reserve = 1.25f;
  // Cortical tension: each link is a spring whose length is the circle's spacing (rest length /
  // reserve), so the cortex draws the folded membrane taut and a resting cell is round; under
  // load the folds open up to the rope. Its frequency (Hz) and damping ratio set how hard.
  float tensionHz = 9;
  float tensionDamping = 0.7f;
};

// Issue 13: the cytoplasm is nearly incompressible, so the chain holds its area (cell_area.h).
struct AreaSpec {
  bool hold = true; // a constant-volume joint holds the chain's area at its target
};

struct CytoplasmSpec {
  float particleRadius = 0.35f;
  float fill = 0.92f; // fraction of the inner area filled at creation
  float damping = 0.5f;
  float viscosity = 0.25f;
  int growthPerStep = 6; // particles a growing cell adds per step (thesis 3.1.2 dynamic scalability)
};

struct PartitionSpec {
  float front = 0.25f; // fraction of links in the front part
  float rear = 0.3f;
};

// Issue 17: a non-player amoeba that senses an attractant crawls up its gradient, comparing the
// concentration across its outline as eukaryotic cells do (chemotaxis.h); with no signal it wanders.
struct ChemotaxisSpec {
  int attractant = -1;       // the attractant it follows; -1: none
  float sensitivity = 0.02f; // least relative difference across its length that it responds to
};

struct AmoebaSpec {
  float x = 0, y = 0, radius = 9;
  bool player = false;
  float speed = 4;
  bool wander = true; // a non-player amoeba is moved by the seeded random AI
  bool rival = false; // issue 17: an AI cell that hunts food and cells it can engulf, and can engulf the player
  float divideAt = 0; // m²: an AI cell grown past this area divides (division.h; 0: never); its daughters keep it
  ChemotaxisSpec chemotaxis;
  ChainSpec chain;
  CytoplasmSpec cytoplasm;
  PartitionSpec partition;
  AreaSpec area;
};

struct SpringSpec {
  float frequencyHz = 3, dampingRatio = 0.6f;
};

struct AnchorSpec {
  float maxDistance = 4, pull = 6;
};

struct PlateletGroupSpec {
  int count = 0;
  std::vector<std::pair<float, float>> at; // explicit centres; else seeded placement
  Range radius{4.4f, 5.4f};
  float clearance = 1.6f; // least gap between placed objects
  float keepClear = 14;   // least distance from any amoeba's centre
  int satellites = 20;
  float satelliteRadius = 0.6f;
  float kernelRadius = 1.3f;
  float interlayer = 0.72f; // interlayer radius as a fraction of the rest radius
  float density = 1, kernelDensity = 6;
  float friction = 0.2f;
  SpringSpec spring;
  AnchorSpec anchor;
};

struct AgarGroupSpec {
  int count = 0;
  std::vector<std::pair<float, float>> at;
  Range radius{0.45f, 0.75f};
  float density = 0.8f;
  float friction = 0.2f;
};

struct RigidCellGroupSpec {
  int count = 0;
  std::vector<std::pair<float, float>> at;
  Range length{10, 18}; // outline length, end to end
  float aspect = 0.42f; // width / length
  float satelliteSpacing = 1.0f; // along the outer ring; the inner ring has as many satellites
  float satelliteRadius = 0.55f;
  float innerRing = 0.55f; // inner ring size relative to the outer
  float kernel = 0.45f;    // kernel radius relative to the inner ring's half width
  float density = 1, kernelDensity = 4;
  float friction = 0.2f;
  SpringSpec spring{6, 0.7f};
  float speed = 3;
  float clearance = 2;
};

// Issue 17: bacteria, small rods of fused circles that swim by run and tumble, release an
// attractant, divide on a seeded timer up to the group's cap and are absorbed like agar.
struct BacteriaGroupSpec {
  int count = 0;
  std::vector<std::pair<float, float>> at;
  int cap = 40;               // living bacteria of the group, never more (division waits)
  float length = 2.0f;        // end to end: about a fifth of a platelet's diameter
  float width = 0.8f;         // the diameter of each circle
  int segments = 3;           // circles fused along the rod
  float density = 1.0f;
  float friction = 0.2f;
  float speed = 3;            // swimming speed of a run, units/s (thrust against the damping)
  float runTime = 1.5f;       // mean seconds between tumbles with no signal (Poisson)
  float tumbleTime = 0.3f;    // seconds a tumble lasts
  float tumbleAngle = 100;    // degrees: a tumble turns by up to this, either way
  int senses = -1;            // the attractant whose change over time lengthens runs; -1: none
  float chemotaxis = 0.8f;    // fraction by which rising concentration lowers the tumble rate
  float memory = 1.0f;        // s: the time over which it remembers the concentration it compares with
  int releases = 0;           // the attractant it releases
  float release = 2.0f;       // amount released per second while free (0: none)
  Range division{20, 30};     // seconds between divisions, drawn per bacterium and per division
  float wriggle = 0.5f;       // fraction of its speed it keeps swimming inside a cell
  float clearance = 0.5f;     // least gap to other objects when placed by count
};

// Issue 17: the chemical field (chemical_field.h). A fixed source adds `rate` per second at its
// point; a negative rate is a sink (it removes down to zero).
struct ChemicalSourceSpec {
  float x = 0, y = 0;
  float rate = 20;
  int attractant = 0;
};

struct ChemistrySpec {
  bool enabled = false;      // the scene has a "chemistry" object: only then is a field built
  float cellSize = 2;        // world units per grid cell, at most (the grid spans the dish in whole cells)
  int attractants = 1;       // separate fields, numbered from 0
  float diffusion = 4;       // units²/s, every attractant
  float decay = 0.1f;        // 1/s, every attractant
  std::vector<ChemicalSourceSpec> sources;
};

// Rules of absorption and consumption (thesis 3.1.3, 3.3.1), shared by every cell of a scene.
struct AbsorptionSpec {
  float holdTime = 0.25f;     // conditions held this long make an object ready
  float towardAngle = 60;     // degrees: the cell "moves toward" objects within this of its heading
  float agarGateTime = 0.9f;  // front collisions stay off this long for a ready agar
  int minContacts = 3;        // chain links touching a rigid cell before it can be absorbed
  float rigidTime = 1.6f;     // a rigid cell is pulled in and shrunk over this time
  float rigidPullRate = 4;    // 1/s: the pull slows to distance * rate near the centroid, so it does not overshoot
  float ratio = 3.0f;         // amoeba area / rigid cell area needed to absorb it
  float fit = 0.15f;          // a swallowed rigid cell shrinks to this fraction of the amoeba's area
  float consumeTime = 1.2f;   // seconds of holding Q to consume an object from full size
  float minScale = 0.2f;      // consumed objects are destroyed at this scale
  float consumeSlowdown = 0.35f; // speed factor while consuming
  float growth = 1.0f;        // particle area added per unit of consumed area
  // Agar is a nutrient gel, denser in food than the cell's own cytoplasm: a pellet adds this many
  // times the growth its area alone would (docs/game.md "Growth").
  float agarYield = 1.0f;
};

// The seeded random AI of every cell the player does not control (thesis 3.3.1).
struct WanderSpec {
  Range interval{3, 8}; // seconds until a new goal, drawn per goal
  float arrival = 2;    // a goal this close counts as reached, and a new one is drawn
};

// Cell division and fusion (issue 16, division.h), for the player's cells.
struct DivisionSpec {
  float minArea = 100;     // m²: each daughter gets at least this much (the scene's smallest cell)
  float furrowTime = 1.0f; // s: the furrow's links are drawn together over this long
  float fuseAfter = 20;    // s after a division before its cells fuse with a sister they touch
  float fuseTime = 0.3f;   // s: the touching links are drawn together over this long
  float slimTime = 1.0f;   // s: a fused cell's two membranes are drawn in to one cell's over this long at least
  float pullHz = 25;       // stiffness of the joints that draw links together (critically damped)
  int maxCells = 8;        // the player's cells at most (the scene's amoebas count toward SceneLimits)
  int maxAmoebas = 16;     // amoeboid cells in the dish at most, all kinds: no division past it
  float aiInterval = 5;    // s an AI cell waits after dividing before it divides again (its chain settles)
};

// What the slide shows, for people (issue 18, docs/lab.md): the scale, the time-lapse and the
// names of the objects. The front end reads it from the scene text (it changes nothing the core
// simulates, so it is not in the per-frame state buffer); the core checks it, so one scene file
// has one validator.
struct MicroscopeSpec {
  float micrometresPerUnit = 1; // real size of one world unit
  float timeFactor = 1;         // seconds of the organisms' life one simulated second shows (a time-lapse "x30")
  // Display names, one per entry of the scene's lists, in order (empty: the kind's own name).
  std::vector<std::string> amoebas, platelets, agar, rigidCells, bacteria;
};

// Issue 17: the hunt. Rivals go for what they can eat; paramecia flee what could eat them.
struct HuntSpec {
  float sight = 40;        // a rival goes for food and prey this close to its centroid, else wanders
  float avoid = 0;         // a paramecium flees a cell that could absorb it within this distance (0: never)
  float growWithPlayer = 0; // each rival grows by this fraction of what the player grows by (Survival)
};

struct SceneSpec {
  std::string name;
  DishSpec dish;
  PhysicsSpec physics;
  std::vector<AmoebaSpec> amoebas;
  std::vector<PlateletGroupSpec> platelets;
  std::vector<AgarGroupSpec> agar;
  std::vector<RigidCellGroupSpec> rigidCells;
  std::vector<BacteriaGroupSpec> bacteria;
  ChemistrySpec chemistry;
  AbsorptionSpec absorption;
  WanderSpec wander;
  DivisionSpec division;
  MicroscopeSpec microscope;
  HuntSpec hunt;
};

// Limits that keep a scene inside memory and frame budgets; exceeding one is a limit error.
struct SceneLimits {
  static constexpr int maxAmoebas = 16;
  static constexpr int maxPlatelets = 5000;
  static constexpr int maxAgar = 20000;
  static constexpr int maxRigidCells = 500;
  static constexpr int maxBacteria = 2000;     // the sum of the groups' caps
  static constexpr int maxChemistryCells = 250000; // grid cells times attractants
  static constexpr int maxAttractants = 4;
  static constexpr int maxSources = 256;
  static constexpr int maxGroups = 64;
  static constexpr uint32_t maxBytes = 4u << 20;
  static constexpr int maxDepth = 32;          // nesting of arrays and objects
  static constexpr size_t maxNameBytes = 200;  // UTF-8 bytes of "name"
  static constexpr size_t maxDisplayNameBytes = 80; // UTF-8 bytes of one of microscope.names
};

struct SceneResult {
  bool ok = false;
  bool limit = false; // the failure was a limit, not a malformed field
  std::string error;  // "scene: <field path>: <reason>"
  SceneSpec scene;
};

SceneResult parseScene(const char* json, uint32_t length);

} // namespace phago
