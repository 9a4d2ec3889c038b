#include "state_buffer.h"

#include "phago.h"

namespace phago {

void StateBuffer::begin() {
  words_.assign(header::kWords, 0);
  for (uint32_t& c : counts_) c = 0;
  open_ = -1;
  words_[header::kMagic] = PHAGO_STATE_MAGIC;
  words_[header::kVersion] = PHAGO_STATE_VERSION;
  words_[header::kHeaderWords] = header::kWords;
}

void StateBuffer::open(Section s) {
  open_ = int(s);
  const uint32_t entry = header::kTable + s * header::kTableEntryWords;
  words_[entry] = uint32_t(words_.size());
  words_[entry + 2] = kStride[s];
}

uint32_t* StateBuffer::record() {
  const size_t at = words_.size();
  words_.resize(at + kStride[open_], 0);
  counts_[open_]++;
  words_[header::kTable + open_ * header::kTableEntryWords + 1] = counts_[open_];
  return &words_[at];
}

void StateBuffer::finish() {
  // Unopened sections point at the end with count 0, so every offset is in range.
  for (uint32_t s = 0; s < kSectionCount; ++s) {
    const uint32_t entry = header::kTable + s * header::kTableEntryWords;
    if (words_[entry] == 0) {
      words_[entry] = uint32_t(words_.size());
      words_[entry + 2] = kStride[s];
    }
  }
  words_[header::kTotalWords] = uint32_t(words_.size());
  // FNV-1a over every byte of the buffer with the hash word zero: the determinism fingerprint
  // that replays and cross-build checks compare.
  uint32_t h = 2166136261u;
  for (uint32_t w : words_)
    for (int b = 0; b < 4; ++b) h = (h ^ ((w >> (8 * b)) & 0xffu)) * 16777619u;
  words_[header::kHash] = h;
}

} // namespace phago
