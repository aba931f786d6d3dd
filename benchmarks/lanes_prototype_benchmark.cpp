// A prototype of the layout docs/PERFORMANCE.md names as the next speed work
// (issue 19): several skirmishes in the lanes, one skirmish per lane, here
// for the hottest kernel alone, the friend triangle of the baseline
// FZealots (their 50 / d^7 repulsion: 29% of a random chromosome's skirmish
// on zealot-cloud). Not the simulator: a measurement of whether the layout
// pays before a second simulator is built.
//
// To be worth anything the prototype must give the simulator's bits, so it
// keeps the kernel's order of additions lane by lane: a row's force on its
// own unit in four running sums (entry j of the row goes to sum
// (j - i - 1) mod 4, as the four-lane loop has it), added (s0 + s1) +
// (s2 + s3) at the row's end; the forces on later units subtracted row by
// row. Every lane (skirmish) keeps its own compacted entry indices, so a
// skirmish with fewer living units has masked entries at its end only.
// The benchmark checks every lane's forces against accumulate_friend_pairs
// on that skirmish's block, bit for bit, before it times either.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "base/rng.hpp"
#include "sim/controller.hpp"
#include "sim/lanes.hpp"
#include "sim/potential_fields.hpp"

namespace micro3d {
namespace {

// One skirmish per lane of the simulator's wide vector (one AVX-512
// register of doubles).
constexpr int kSkirmishes = lanes::kWideWidth;
using V = lanes::Wide;
using lanes::load_wide;
using lanes::splat_wide;
using lanes::store_wide;

// kSkirmishes blocks side by side: entry j of lane s at [j * kSkirmishes + s].
struct LaneBlocks {
  int n = 0;  // entries per lane (the largest count); a lane's tail is masked
  std::vector<double> x, y, z, terms, mask, fx, fy, fz;
};

LaneBlocks interleave(const std::vector<FieldBlock>& blocks) {
  LaneBlocks l;
  for (const FieldBlock& b : blocks) l.n = std::max(l.n, b.count);
  const std::size_t size = static_cast<std::size_t>(l.n) * kSkirmishes;
  for (auto* v : {&l.x, &l.y, &l.z, &l.terms, &l.mask, &l.fx, &l.fy, &l.fz}) v->assign(size, 0.0);
  for (int s = 0; s < kSkirmishes; ++s) {
    const FieldBlock& b = blocks[s];
    for (int j = 0; j < b.count; ++j) {
      const std::size_t k = static_cast<std::size_t>(j) * kSkirmishes + s;
      l.x[k] = b.x[j], l.y[k] = b.y[j], l.z[k] = b.z[j];
      l.terms[k] = b.friend_terms[j], l.mask[k] = b.mask[j];
    }
  }
  return l;
}

// The baseline's law, attract off, repel c / x^7 (x = 1 + d / 1000): the
// same products as the simulator's LanePower for e = -7 (b, b^2, b^4).
void friend_triangle(LaneBlocks& l, double repel_c) {
  const int n = l.n;
  const V c = splat_wide(repel_c), one = splat_wide(1.0), zero{};
  std::fill(l.fx.begin(), l.fx.end(), 0.0);
  std::fill(l.fy.begin(), l.fy.end(), 0.0);
  std::fill(l.fz.begin(), l.fz.end(), 0.0);
  for (int i = 0; i < n; ++i) {
    const V px = load_wide(&l.x[i * kSkirmishes]), py = load_wide(&l.y[i * kSkirmishes]),
            pz = load_wide(&l.z[i * kSkirmishes]), terms_i = load_wide(&l.terms[i * kSkirmishes]);
    V sx[4] = {}, sy[4] = {}, sz[4] = {};
    for (int j = i + 1; j < n; ++j) {
      const int k = j * kSkirmishes;
      const V dx = load_wide(&l.x[k]) - px, dy = load_wide(&l.y[k]) - py,
              dz = load_wide(&l.z[k]) - pz;
      const V d2 = dx * dx + dy * dy + dz * dz;
      const V d = lanes::sqrt(d2);
      const V x = 1.0 + d * 1e-3;
      const V q = 1.0 / (d * x);
      const auto apart = d2 > zero;
      const V inv_d = apart ? x * q : zero;
      const V inv_x = apart ? d * q : one;
      const V b2 = inv_x * inv_x, b4 = b2 * b2;
      V r = inv_x;
      r *= b2;
      r *= b4;
      V law = zero;
      law -= c * r;
      const V m = load_wide(&l.mask[k]) * inv_d;
      const V on_i = (law + load_wide(&l.terms[k])) * m;
      const V on_j = (law + terms_i) * m;
      const int s = (j - i - 1) & 3;
      sx[s] += on_i * dx, sy[s] += on_i * dy, sz[s] += on_i * dz;
      store_wide(&l.fx[k], load_wide(&l.fx[k]) - on_j * dx);
      store_wide(&l.fy[k], load_wide(&l.fy[k]) - on_j * dy);
      store_wide(&l.fz[k], load_wide(&l.fz[k]) - on_j * dz);
    }
    const int k = i * kSkirmishes;
    store_wide(&l.fx[k], load_wide(&l.fx[k]) + ((sx[0] + sx[1]) + (sx[2] + sx[3])));
    store_wide(&l.fy[k], load_wide(&l.fy[k]) + ((sy[0] + sy[1]) + (sy[2] + sy[3])));
    store_wide(&l.fz[k], load_wide(&l.fz[k]) + ((sz[0] + sz[1]) + (sz[2] + sz[3])));
  }
}

// kSkirmishes zealot clumps of `n` living units each (or n - s for lane s
// with `ragged`: deaths leave the lanes unequal), placed as a skirmish's
// cloud is, 1000 across.
std::vector<FieldBlock> clumps(int n, bool ragged, const ControllerParams& own) {
  Rng rng(derive_seed(7, 11));
  auto uniform = [&] { return rng.uniform(); };
  std::vector<FieldBlock> blocks(kSkirmishes);
  for (int s = 0; s < kSkirmishes; ++s) {
    const int count = ragged ? n - s : n;
    blocks[s].reserve(n);
    for (int k = 0; k < count; ++k)
      blocks[s].push(k, 5000 + 1000 * uniform(), 5000 + 1000 * uniform(), 500 + 400 * uniform(),
                     uniform(), uniform());
    blocks[s].seal(own);
  }
  return blocks;
}

ControllerParams baseline_zealots() {
  ControllerParams p;
  p.fields[kFriendDistanceRepel] = {50, -7};
  return p;
}

// Every lane's forces equal accumulate_friend_pairs on its own block, bit for
// bit; exits if not (the timing would be of another computation).
void check_bits(int n, bool ragged) {
  const ControllerParams own = baseline_zealots();
  std::vector<FieldBlock> blocks = clumps(n, ragged, own);
  LaneBlocks l = interleave(blocks);
  friend_triangle(l, 50);
  const PairLaw law{own.fields[kFriendDistanceAttract], own.fields[kFriendDistanceRepel]};
  for (int s = 0; s < kSkirmishes; ++s) {
    accumulate_friend_pairs(blocks[s], law);
    for (int j = 0; j < blocks[s].count; ++j) {
      const std::size_t k = static_cast<std::size_t>(j) * kSkirmishes + s;
      if (std::memcmp(&l.fx[k], &blocks[s].fx[j], sizeof(double)) != 0 ||
          std::memcmp(&l.fy[k], &blocks[s].fy[j], sizeof(double)) != 0 ||
          std::memcmp(&l.fz[k], &blocks[s].fz[j], sizeof(double)) != 0) {
        std::fprintf(stderr, "lanes prototype: lane %d entry %d differs from the simulator\n", s,
                     j);
        std::exit(1);
      }
    }
  }
}

// The simulator's kernel, one skirmish after another.
void BM_FriendTriangleOneByOne(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ControllerParams own = baseline_zealots();
  std::vector<FieldBlock> blocks = clumps(n, false, own);
  const PairLaw law{own.fields[kFriendDistanceAttract], own.fields[kFriendDistanceRepel]};
  std::uint64_t pairs = 0;
  for (auto _ : state) {
    for (FieldBlock& b : blocks) {
      std::fill(b.fx.begin(), b.fx.end(), 0.0);
      std::fill(b.fy.begin(), b.fy.end(), 0.0);
      std::fill(b.fz.begin(), b.fz.end(), 0.0);
      accumulate_friend_pairs(b, law);
      benchmark::DoNotOptimize(b.fx.data());
    }
    pairs += static_cast<std::uint64_t>(kSkirmishes) * n * (n - 1) / 2;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FriendTriangleOneByOne)->Arg(30)->Arg(100);

// The prototype: the same eight skirmishes, one per lane.
void BM_FriendTriangleInLanes(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  check_bits(n, false);
  check_bits(n, true);
  LaneBlocks l = interleave(clumps(n, false, baseline_zealots()));
  std::uint64_t pairs = 0;
  for (auto _ : state) {
    friend_triangle(l, 50);
    benchmark::DoNotOptimize(l.fx.data());
    pairs += static_cast<std::uint64_t>(kSkirmishes) * n * (n - 1) / 2;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FriendTriangleInLanes)->Arg(30)->Arg(100);

}  // namespace
}  // namespace micro3d

BENCHMARK_MAIN();
