#include "chemical_field.h"

#include <algorithm>
#include <cmath>

namespace phago {

ChemicalField::ChemicalField(const ChemistrySpec& spec, b2Vec2 min, b2Vec2 max)
    : spec_(spec), min_(min), attractants_(spec.attractants) {
  const b2Vec2 size = max - min;
  columns_ = std::max(1, int(std::ceil(size.x / spec.cellSize)));
  rows_ = std::max(1, int(std::ceil(size.y / spec.cellSize)));
  cell_.Set(size.x / float(columns_), size.y / float(rows_));
  c_.assign(size_t(attractants_ * columns_ * rows_), 0.0f);
  scratch_.assign(c_.size(), 0.0f);
}

void ChemicalField::deposit(b2Vec2 p, float amount, int attractant) {
  if (attractant < 0 || attractant >= attractants_) return;
  // Cell coordinates of p relative to the centres, clamped so the four weights stay in the grid.
  const float u = std::min(std::max((p.x - min_.x) / cell_.x - 0.5f, 0.0f), float(columns_ - 1));
  const float v = std::min(std::max((p.y - min_.y) / cell_.y - 0.5f, 0.0f), float(rows_ - 1));
  const int i = std::min(int(u), std::max(columns_ - 2, 0)), j = std::min(int(v), std::max(rows_ - 2, 0));
  const float s = columns_ > 1 ? u - float(i) : 0, t = rows_ > 1 ? v - float(j) : 0;
  const float perArea = amount / (cell_.x * cell_.y);
  const int i1 = std::min(i + 1, columns_ - 1), j1 = std::min(j + 1, rows_ - 1);
  auto add = [&](int ci, int cj, float w) {
    float& c = value(attractant, ci, cj);
    c = std::max(0.0f, c + w * perArea);
  };
  add(i, j, (1 - s) * (1 - t));
  add(i1, j, s * (1 - t));
  add(i, j1, (1 - s) * t);
  add(i1, j1, s * t);
}

int ChemicalField::substeps(float dt) const {
  const float courant = spec_.diffusion * dt * (1 / (cell_.x * cell_.x) + 1 / (cell_.y * cell_.y));
  return std::max(1, int(std::ceil(courant / 0.45f)));
}

void ChemicalField::step(float dt) {
  for (const ChemicalSourceSpec& s : spec_.sources) deposit(b2Vec2(s.x, s.y), s.rate * dt, s.attractant);
  // Implicit decay (1 + k dt)^-1: stable for any rate, as the bodies' linear damping. It is applied
  // in the diffusion's last pass (the same products, one pass over the grid fewer).
  const float keep = spec_.decay > 0 ? 1.0f / (1.0f + spec_.decay * dt) : 1.0f;
  if (spec_.diffusion > 0) {
    diffuse(dt, keep);
  } else if (keep != 1.0f) {
    for (float& c : c_) c *= keep;
  }
}

void ChemicalField::diffuse(float dt, float keep) {
  const int n = substeps(dt);
  const float h = dt / float(n);
  const float ax = spec_.diffusion * h / (cell_.x * cell_.x), ay = spec_.diffusion * h / (cell_.y * cell_.y);
  const int w = columns_, rowsN = rows_;
  for (int k = 0; k < n; ++k) {
    const float scale = k + 1 == n ? keep : 1.0f;
    for (int a = 0; a < attractants_; ++a) {
      const float* in = &c_[size_t(a * w * rowsN)];
      float* out = &scratch_[size_t(a * w * rowsN)];
      // No flux through the walls: a missing neighbour counts as the cell itself.
      for (int j = 0; j < rowsN; ++j) {
        const float* row = in + j * w;
        const float* down = j > 0 ? row - w : row;
        const float* up = j + 1 < rowsN ? row + w : row;
        float* o = out + j * w;
        auto cell = [&](int i, float left, float right) {
          const float c = row[i];
          o[i] = (c + ax * ((left - c) + (right - c)) + ay * ((down[i] - c) + (up[i] - c))) * scale;
        };
        if (w == 1) {
          cell(0, row[0], row[0]);
          continue;
        }
        cell(0, row[0], row[1]);
        for (int i = 1; i + 1 < w; ++i) cell(i, row[i - 1], row[i + 1]);
        cell(w - 1, row[w - 2], row[w - 1]);
      }
    }
    c_.swap(scratch_);
  }
}

float ChemicalField::concentration(b2Vec2 p, int attractant) const {
  if (attractant < 0 || attractant >= attractants_) return 0;
  const float u = std::min(std::max((p.x - min_.x) / cell_.x - 0.5f, 0.0f), float(columns_ - 1));
  const float v = std::min(std::max((p.y - min_.y) / cell_.y - 0.5f, 0.0f), float(rows_ - 1));
  const int i = std::min(int(u), std::max(columns_ - 2, 0)), j = std::min(int(v), std::max(rows_ - 2, 0));
  const float s = columns_ > 1 ? u - float(i) : 0, t = rows_ > 1 ? v - float(j) : 0;
  const int i1 = std::min(i + 1, columns_ - 1), j1 = std::min(j + 1, rows_ - 1);
  const float* g = &c_[size_t(attractant * rows_ * columns_)];
  const float bottom = g[j * columns_ + i] * (1 - s) + g[j * columns_ + i1] * s;
  const float top = g[j1 * columns_ + i] * (1 - s) + g[j1 * columns_ + i1] * s;
  return bottom * (1 - t) + top * t;
}

b2Vec2 ChemicalField::gradient(b2Vec2 p, int attractant) const {
  const b2Vec2 dx(cell_.x, 0), dy(0, cell_.y);
  return b2Vec2((concentration(p + dx, attractant) - concentration(p - dx, attractant)) / (2 * cell_.x),
                (concentration(p + dy, attractant) - concentration(p - dy, attractant)) / (2 * cell_.y));
}

} // namespace phago
