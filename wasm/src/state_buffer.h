// The flat state buffer (docs/state-buffer.md): StateBuffer holds the words and the section
// table; writeState() fills it from the world's objects, one function per record kind, every field
// by its generated name (state_layout.h, from wasm/schema/state_layout.json).
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <vector>

#include "events.h"
#include "population.h"
#include "state_layout.h"

namespace phago {

class Absorption;
class ChemicalField;
class Division;

class StateBuffer {
public:
  // Starts a new frame's buffer; the header is zeroed and sections follow it in index order.
  void begin();
  // Opens section `s`; records appended until the next open belong to it.
  void open(layout::Section s);
  // Appends one record of the open section, zero-filled; returns its first word (valid until the
  // next append).
  uint32_t* record();
  // The header's first word (valid until the next append).
  uint32_t* header() { return words_.data(); }
  // Fills the unopened sections' table entries, the total size and the hash.
  void finish();
  const std::vector<uint32_t>& words() const { return words_; }

private:
  uint32_t* entry(uint32_t s) { return &words_[layout::kSectionTable + s * layout::kTableEntryWords]; }

  std::vector<uint32_t> words_;
  uint32_t counts_[layout::kSectionCount] = {};
  int open_ = -1;
};

// What the buffer reports about the world besides its objects.
struct WorldFacts {
  uint32_t frame;
  float time, timeStep;
  b2Vec2 dishMin, dishMax;
  uint32_t dynamicBodies;
  uint32_t leaked;    // particles outside their cell, all cells
  uint32_t particles; // in all cells
  uint32_t fullDetailPlatelets;
  uint32_t substeps;
  const Amoeba* player; // or null
  bool bacteria;                   // the scene has bacteria: section 6 is written
  const ChemicalField* chemistry;  // or null: section 7 and header words 52–54 are written with it
};

// Rewrites `out` from the population (read only), the absorption and division rules' view of it
// and the events of the last step call.
void writeState(StateBuffer& out, const Population& pop, const Absorption& absorption, const Division& division,
                const EventList& events, const WorldFacts& facts);

} // namespace phago
