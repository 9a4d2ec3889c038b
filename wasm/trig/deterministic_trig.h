// Float sine, cosine and atan2 that give the same bits on every IEEE 754 machine and compiler:
// only +, -, *, / and floor, evaluated in float with no contraction into FMA (-ffp-contract=off,
// wasm/CMakeLists.txt). The C libraries do not: glibc's and Emscripten's musl sinf/cosf differ in
// the last bit, which made the native and wasm builds part from step 0 (docs/replay.md). The core
// and LiquidFun (through wasm/third_party/liquidfun-deterministic-trig.patch) call these instead.
//
// sin/cos: the Cephes single-precision kernels (Stephen L. Moshier, sinf.c/cosf.c; free to use),
// reduced by pi/4 with the three-part constant, about 1 ulp on |x| < 8192 and still deterministic,
// if less accurate, beyond. atan2: Box2D v3's b2Atan2 (Erin Catto, MIT; minimax polynomial after
// mazzo.li/posts/vectorized-atan2.html), within 1e-4 rad.
#pragma once

#include <cmath>

namespace phago::trig {

// The reduced argument of x by pi/4 (the octant made even) and the octant, 0..7.
inline float reduce(float x, int& octant) {
  constexpr float kFourOverPi = 1.27323954473516f;
  constexpr float kP1 = 0.78515625f, kP2 = 2.4187564849853515625e-4f, kP3 = 3.77489497744594108e-8f;
  float y = std::floor(x * kFourOverPi);
  // The octant from y modulo 8, exact for any float (y is an integer-valued float).
  float m = y - 8.0f * std::floor(y * 0.125f);
  int j = int(m);
  if (j & 1) {
    j += 1;
    y += 1.0f;
  }
  octant = j & 7;
  return ((x - y * kP1) - y * kP2) - y * kP3;
}

inline float sinKernel(float x) {
  const float z = x * x;
  return ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * x + x;
}

inline float cosKernel(float x) {
  const float z = x * x;
  return ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z - 0.5f * z + 1.0f;
}

}  // namespace phago::trig

// sin(x) for float x, bit-identical on every platform.
inline float phago_sinf(float x) {
  if (!std::isfinite(x)) return x - x;  // NaN for NaN and the infinities
  const bool negative = std::signbit(x);
  int j;
  const float r = phago::trig::reduce(negative ? -x : x, j);
  float s = (j == 1 || j == 2 || j == 5 || j == 6) ? phago::trig::cosKernel(r) : phago::trig::sinKernel(r);
  if (j > 3) s = -s;
  return negative ? -s : s;
}

// cos(x) for float x, bit-identical on every platform.
inline float phago_cosf(float x) {
  if (!std::isfinite(x)) return x - x;
  int j;
  const float r = phago::trig::reduce(x < 0 ? -x : x, j);
  float c = (j == 1 || j == 2 || j == 5 || j == 6) ? phago::trig::sinKernel(r) : phago::trig::cosKernel(r);
  if (j == 1 || j == 2 || j == 3 || j == 4) c = -c;
  return c;
}

// atan2(y, x) for floats, bit-identical on every platform; 0 for (0, 0).
inline float phago_atan2f(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float mx = ay > ax ? ay : ax, mn = ay > ax ? ax : ay;
  const float a = mn / (mx + 1.17549435e-38f);
  const float s = a * a, c = s * a, q = s * s;
  float r = 0.024840285f * q + 0.18681418f;
  const float t = -0.094097948f * q - 0.33213072f;
  r = r * s + t;
  r = r * c + a;
  if (ay > ax) r = 1.57079637f - r;
  if (x < 0) r = 3.14159274f - r;
  if (y < 0) r = -r;
  return r;
}
