#include "chemotaxis.h"

#include <cmath>

namespace phago {

b2Vec2 chemotaxisDirection(const Amoeba& cell, const ChemicalField& field, int attractant, float sensitivity) {
  const std::vector<b2Vec2>& links = cell.outline();
  const float n = float(links.size());
  if (links.empty()) return b2Vec2_zero;
  b2Vec2 mean(0, 0);
  float c = 0;
  for (const b2Vec2& p : links) mean += p, c += field.concentration(p, attractant);
  mean *= 1 / n;
  c /= n;
  if (!(c > 0)) return b2Vec2_zero;
  // Least squares: the gradient g minimising sum (c_i - c - g.(p_i - mean))^2.
  float xx = 0, xy = 0, yy = 0, xc = 0, yc = 0;
  for (const b2Vec2& p : links) {
    const b2Vec2 d = p - mean;
    const float dc = field.concentration(p, attractant) - c;
    xx += d.x * d.x, xy += d.x * d.y, yy += d.y * d.y, xc += d.x * dc, yc += d.y * dc;
  }
  const float det = xx * yy - xy * xy;
  if (!(det > 1e-9f * (xx + yy) * (xx + yy))) return b2Vec2_zero;
  b2Vec2 g((yy * xc - xy * yc) / det, (xx * yc - xy * xc) / det);
  // The cell's length: twice its links' root mean square distance from their mean (a circle's diameter).
  const float length = 2 * std::sqrt((xx + yy) / n);
  const float strength = g.Normalize();
  return strength * length >= sensitivity * c ? g : b2Vec2_zero;
}

} // namespace phago
