// The invariants every step of every world must keep (issue: numerical stability). Tests and
// the soak script check them each step; a violation names the invariant, the object and the value.
#pragma once
#include <optional>
#include <string>

namespace phago {

class World;

struct Violation {
  std::string invariant; // e.g. "finite", "particle inside its cell"
  std::string object;    // e.g. "amoeba 1 particle 57"
  std::string detail;
};

std::optional<Violation> checkInvariants(const World& world);

inline std::string describe(const Violation& v) { return v.invariant + ": " + v.object + " (" + v.detail + ")"; }

} // namespace phago
