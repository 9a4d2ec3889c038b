// The writer of the flat state buffer (docs/state-buffer.md): header, section table, sections.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

namespace phago {

enum Section : uint32_t {
  kVertices = 0,
  kAmoebas = 1,
  kSoftBodies = 2,
  kAgarSection = 3,
  kParticles = 4,
  kEvents = 5,
  kSectionCount = 8,
};

namespace header {
constexpr uint32_t kMagic = 0, kVersion = 1, kHeaderWords = 2, kTotalWords = 3, kFrame = 4, kTime = 5,
                   kTimeStep = 6, kPlayer = 7, kBodies = 8, kOutside = 9, kBoundsMinX = 10, kBoundsMinY = 11,
                   kBoundsMaxX = 12, kBoundsMaxY = 13, kParticleCount = 14, kImproper = 15;
constexpr uint32_t kTable = 16, kTableEntryWords = 4;
// Header fields added after the section table (header words grew from 48 to 56).
constexpr uint32_t kFullDetailPlatelets = 48, kDormantRigidCells = 49, kSubsteps = 50, kHash = 51;
constexpr uint32_t kWords = kTable + kSectionCount * kTableEntryWords + 8; // 56
} // namespace header

constexpr uint32_t kStride[kSectionCount] = {2, 20, 16, 8, 6, 8, 0, 0};

class StateBuffer {
public:
  // Starts a new frame's buffer; the header is zeroed and sections follow it in index order.
  void begin();
  // Opens section `s`; records appended until the next open belong to it.
  void open(Section s);
  // Appends one record of the open section, zero-filled; returns its first word.
  uint32_t* record();
  uint32_t count(Section s) const { return counts_[s]; }
  void finish();

  void setU32(uint32_t word, uint32_t v) { words_[word] = v; }
  void setF32(uint32_t word, float v) { std::memcpy(&words_[word], &v, 4); }
  static void put(uint32_t* at, float v) { std::memcpy(at, &v, 4); }
  const std::vector<uint32_t>& words() const { return words_; }

private:
  std::vector<uint32_t> words_;
  uint32_t counts_[kSectionCount] = {};
  int open_ = -1;
};

} // namespace phago
