// phago_bench soak: seeded AI play of a scene for some simulated minutes, every invariant checked
// every step, engulfings against their events, then a replay of every round to the same hash.
#pragma once

namespace phago::bench {

int soak(int argc, char** argv);

} // namespace phago::bench
