// LiquidFun's allocations (b2Alloc) go through a checked allocator: a request that cannot be
// served stops the program with a message instead of handing LiquidFun a NULL it never checks
// (it once wrote 633 bytes through one). With ABORTING_MALLOC the wasm build's malloc aborts on
// a failed heap growth; this catches what malloc refuses without trying (sizes beyond the heap).
#include <Box2D/Box2D.h>

#include <cstdio>
#include <cstdlib>

namespace {

void* checkedAlloc(int32 size, void*) {
  void* p = std::malloc(size_t(size > 0 ? size : 1));
  if (!p) {
    std::fprintf(stderr, "phago: out of memory allocating %d bytes\n", int(size));
    std::abort();
  }
  return p;
}

void release(void* mem, void*) { std::free(mem); }

[[maybe_unused]] const bool kInstalled = (b2SetAllocFreeCallbacks(checkedAlloc, release, nullptr), true);

} // namespace
