// Objects given by position ("at" lists, amoebas): each must lie inside the dish and clear of
// every other, at its largest size. Overlapping placements are refused, not separated: a pile
// of objects at one point makes the first step's cost grow with the cube of their number.
// Amoebas are checked against amoebas only: an object may start on or inside a cell (a cell
// starts half-way through swallowing it), which costs a bounded number of contacts.
#pragma once
#include <string>

#include "scene.h"

namespace phago {

// "" if every positioned object fits; else "<field path>: <reason>" naming the object.
std::string checkPositions(const SceneSpec& scene);

} // namespace phago
