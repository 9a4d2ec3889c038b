// The only test source that sees the checkout's absolute paths (CMake defines them for this file
// alone), so every other test object is the same in any worktree and the compiler cache reuses it.
#include "test_support.h"

namespace phago::test::paths {
const char* const scenes = PHAGO_SCENES_DIR;
const char* const testScenes = PHAGO_TEST_SCENES_DIR;
const char* const golden = PHAGO_GOLDEN_DIR;
const char* const quality = PHAGO_QUALITY_FILE;
} // namespace phago::test::paths
