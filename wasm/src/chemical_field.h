// The chemical field (issue 17): a coarse grid of one or more attractants over the dish, stepped
// with the physics. Each step sources deposit, a 5-point stencil diffuses and a decay factor
// removes (Thrive's compound clouds are the model). Built only when the scene has "chemistry".
// Concentration is amount per unit area; every operation is +, -, *, / in a fixed order, so the
// field is bit-identical natively and in wasm.
#pragma once
#include <Box2D/Box2D.h>

#include <vector>

#include "scene.h"

namespace phago {

class ChemicalField {
public:
  // The grid spans the dish bounds [min, max] in whole cells, each at most spec.cellSize wide.
  ChemicalField(const ChemistrySpec& spec, b2Vec2 min, b2Vec2 max);

  // Adds `amount` of an attractant at `p`, spread bilinearly over the four nearest cell centres
  // (negative: removes, never below zero). Sources between steps accumulate until step().
  void deposit(b2Vec2 p, float amount, int attractant = 0);
  // The scene's fixed sources and sinks for dt, then diffusion and decay over dt.
  void step(float dt);

  // Bilinear between cell centres; outside the grid, the nearest edge value.
  float concentration(b2Vec2 p, int attractant = 0) const;
  // Central differences of concentration() one cell apart (amount per area per unit length).
  b2Vec2 gradient(b2Vec2 p, int attractant = 0) const;

  int columns() const { return columns_; }
  int rows() const { return rows_; }
  int attractants() const { return attractants_; }
  b2Vec2 origin() const { return min_; }
  b2Vec2 cellSize() const { return cell_; }
  // Every value, attractant-major, then row by row from the dish's min corner (the state buffer's order).
  const std::vector<float>& values() const { return c_; }
  float& value(int attractant, int column, int row) {
    return c_[size_t((attractant * rows_ + row) * columns_ + column)];
  }
  b2Vec2 cellCentre(int column, int row) const {
    return b2Vec2(min_.x + (float(column) + 0.5f) * cell_.x, min_.y + (float(row) + 0.5f) * cell_.y);
  }
  // Diffusion sub-steps per step(dt): explicit diffusion is stable only for D dt (1/dx² + 1/dy²) <= 1/2.
  int substeps(float dt) const;

private:
  void diffuse(float dt, float keep);

  ChemistrySpec spec_;
  b2Vec2 min_, cell_;
  int columns_ = 1, rows_ = 1, attractants_ = 1;
  std::vector<float> c_, scratch_;
};

} // namespace phago
