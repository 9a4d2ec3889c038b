// What every benchmark starts from: a scene and a quality level read from files, and the world
// they build. A file that cannot be read or parsed ends the run with its error (exit code 2).
#pragma once
#include <memory>
#include <string>

#include "quality.h"
#include "world.h"

namespace phago::bench {

std::string readFile(const char* path);
QualitySpec level(const char* path);
std::unique_ptr<World> makeWorld(const char* scenePath, const QualitySpec& q, uint32_t seed);

} // namespace phago::bench
