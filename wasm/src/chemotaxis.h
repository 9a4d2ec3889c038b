// Chemotaxis of an amoeboid cell (issue 17): it compares the concentration at its links across
// its length, as eukaryotic cells do (they respond to a few per cent front to rear), and turns up
// the gradient. Usable by any AI that steers a cell.
#pragma once
#include <Box2D/Box2D.h>

#include "amoeba.h"
#include "chemical_field.h"

namespace phago {

// The unit direction up the attractant's gradient as sensed at the cell's links (a least-squares
// plane through the link samples), or zero when the difference across the cell's length is below
// `sensitivity` times the mean concentration there (no signal: a uniform field or none at all).
b2Vec2 chemotaxisDirection(const Amoeba& cell, const ChemicalField& field, int attractant = 0,
                           float sensitivity = 0.02f);

} // namespace phago
