#include "sim/potential_fields.hpp"

#include "sim/lanes.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace micro3d {
namespace {

// c (1 + f)^e for a health or cooldown fraction f, with x = 1 + f and 1 / x.
double ratio_law(const FieldParam& f, double x, double inv_x) {
  return f.c * field_power(x, inv_x, f.e);
}

using lanes::Lanes;
using lanes::load;
using lanes::splat;
using lanes::store;
using lanes::Wide;
static_assert(kLanes == lanes::kWidth && kBlockPadding == lanes::kWideWidth);

inline Lanes broadcast(Lanes, double v) {
  return splat(v);
}
inline Wide broadcast(Wide, double v) {
  return lanes::splat_wide(v);
}

// An exponent no product of powers gives: std::pow then.
inline bool fractional_exponent(double e) {
  return static_cast<double>(static_cast<int>(e)) != e;
}

// x^e lane by lane, prepared once per law: the same products as
// integer_power(), skipping the same factors. The exponent's bits are one
// per law, not per lane, so they are tested as scalars (branches that always
// go the same way in a loop) rather than selected lane by lane. V is Lanes
// or Wide.
template <typename V>
struct LanePower {
  static constexpr int kWidth = static_cast<int>(sizeof(V) / sizeof(double));
  bool negative = false;
  bool fractional = false;  // a non-integer exponent: std::pow lane by lane
  double exponent = 0;
  bool use1 = false, use2 = false, use4 = false, use8 = false;

  explicit LanePower(double real_e) : exponent(real_e) {
    const int e = static_cast<int>(real_e);
    fractional = fractional_exponent(real_e);
    const unsigned k = static_cast<unsigned>(e < 0 ? -e : e);
    negative = e < 0;
    use1 = k & 1u, use2 = k & 2u, use4 = k & 4u, use8 = k & 8u;
  }

  static double std_pow(double x, double e) { return std::pow(x, e); }

  // Its fractional loop is written out, not lane_by_lane's: so the integer
  // laws' pair loops compile as they were measured (docs/PERFORMANCE.md).
  V operator()(V x, V inv_x) const {
    if (fractional) {
      for (int k = 0; k < kWidth; ++k) x[k] = std::pow(x[k], exponent);
      return x;
    }
    const V b = negative ? inv_x : x;
    const V b2 = b * b, b4 = b2 * b2;
    V r = use1 ? b : broadcast(V{}, 1.0);
    if (use2) r *= b2;
    if (use4) r *= b4;
    if (use8) r *= b4 * b4;
    return r;
  }
  // The same for bases that repeat (the ratio laws'): fractional powers
  // through repeated_pow.
  V of_repeating(V x, V inv_x) const {
    return fractional ? lane_by_lane(x, kWidth, repeated_pow) : (*this)(x, inv_x);
  }
  // The same on a group whose lanes from `used` on are padding. Their value
  // is masked to a zero force (a finite value times a zero mask), so a
  // fractional power (a std::pow call a lane) is not computed there: they
  // hold 1. The integer powers are the ones above.
  V operator()(V x, V inv_x, int used) const {
    return fractional ? lane_by_lane(x, used, std_pow) : (*this)(x, inv_x);
  }

 private:
  // A fractional power by `pow` on lanes below `used`, 1 on the rest.
  V lane_by_lane(V x, int used, double (*pow)(double, double)) const {
    for (int k = 0; k < kWidth; ++k) x[k] = k < used ? pow(x[k], exponent) : 1.0;
    return x;
  }
};

using Power = LanePower<Lanes>;
using WidePower = LanePower<Wide>;

// A pair law ready for the wide lanes; a field whose coefficient is 0 costs
// nothing (the baseline leaves most of them off).
struct LaneLaw {
  Wide attract_c, repel_c;
  WidePower attract_e, repel_e;
  bool has_attract, has_repel;

  // Whether a law has a std::pow to compute (a coefficient on and a
  // fractional exponent): the pair loops then skip padding lanes.
  static bool is_fractional(const PairLaw& law) {
    return (law.attract.c != 0 && fractional_exponent(law.attract.e)) ||
           (law.repel.c != 0 && fractional_exponent(law.repel.e));
  }

  // Whether no term is on: its value is then +0 for every pair.
  static bool is_empty(const PairLaw& law) { return law.attract.c == 0 && law.repel.c == 0; }

  explicit LaneLaw(const PairLaw& law)
      : attract_c(lanes::splat_wide(law.attract.c)),
        repel_c(lanes::splat_wide(law.repel.c)),
        attract_e(law.attract.e),
        repel_e(law.repel.e),
        has_attract(law.attract.c != 0),
        has_repel(law.repel.c != 0) {}
};

// What a pair's two directions share: offsets, 1/d (0 for coincident units)
// and the distance base with its reciprocal.
struct PairGeometry {
  Wide dx, dy, dz, d2, inv_d, x, inv_x;
};

inline PairGeometry pair_geometry(const double* __restrict ox, const double* __restrict oy,
                                  const double* __restrict oz, double px, double py, double pz) {
  PairGeometry g;
  g.dx = lanes::load_wide(ox) - px;
  g.dy = lanes::load_wide(oy) - py;
  g.dz = lanes::load_wide(oz) - pz;
  g.d2 = g.dx * g.dx + g.dy * g.dy + g.dz * g.dz;
  const Wide d = lanes::sqrt(g.d2);
  g.x = 1.0 + d * 1e-3;
  // One division serves both reciprocals: 1/(d x) times x or d.
  const Wide q = 1.0 / (d * g.x);
  const auto apart = g.d2 > Wide{};
  g.inv_d = apart ? g.x * q : Wide{};
  g.inv_x = apart ? d * q : lanes::splat_wide(1.0);
  return g;
}

inline Wide law_value(const LaneLaw& law, const PairGeometry& g) {
  Wide v{};
  if (law.has_attract) v = law.attract_c * law.attract_e(g.x, g.inv_x);
  if (law.has_repel) v -= law.repel_c * law.repel_e(g.x, g.inv_x);
  return v;
}

// The same on a group of `used` units and padding after them.
inline Wide law_value(const LaneLaw& law, const PairGeometry& g, int used) {
  Wide v{};
  if (law.has_attract) v = law.attract_c * law.attract_e(g.x, g.inv_x, used);
  if (law.has_repel) v -= law.repel_c * law.repel_e(g.x, g.inv_x, used);
  return v;
}

// The law's value on entries j.. of a row that ends at n: an integer law as
// it always was (the kernels' instantiations without kSkipPadding compile as
// before); a fractional one skips the padding's std::pow calls.
template <bool kSkipPadding>
inline Wide row_law_value(const LaneLaw& law, const PairGeometry& g, int j, int n) {
  if constexpr (kSkipPadding) {
    return law_value(law, g, n - j);
  } else {
    return law_value(law, g);
  }
}

// acc += the eight values of v as two four-lane steps (entries j..j+3, then
// j+4..j+7 when any of them is a unit): the additions of a four-lane loop.
inline void add_in_order(Lanes& acc, Wide v, bool second_half) {
  acc += lanes::low_half(v);
  if (second_half) acc += lanes::high_half(v);
}

// The forces the pairs of one row put on the row's own unit, summed in the
// four-lane order and added to its accumulators at the end of the row.
struct RowForce {
  Lanes x{}, y{}, z{};
  void add(Wide on_i, const PairGeometry& g, bool second_half) {
    add_in_order(x, on_i * g.dx, second_half);
    add_in_order(y, on_i * g.dy, second_half);
    add_in_order(z, on_i * g.dz, second_half);
  }
  void add_to(double& fx, double& fy, double& fz) const {
    fx += lanes::sum(x), fy += lanes::sum(y), fz += lanes::sum(z);
  }
};

// The pairs' forces on the other units (entries j..j+7), pointing back.
inline void subtract_force(double* __restrict fx, double* __restrict fy, double* __restrict fz,
                           Wide on_j, const PairGeometry& g) {
  lanes::store_wide(fx, lanes::load_wide(fx) - on_j * g.dx);
  lanes::store_wide(fy, lanes::load_wide(fy) - on_j * g.dy);
  lanes::store_wide(fz, lanes::load_wide(fz) - on_j * g.dz);
}

}  // namespace

// The ratio laws' bases 1 + h and 1 + w take few values in a skirmish (hit
// points fall by whole hits, and a cooldown counts down by dt from the same
// start each time), so under fractional exponents (FastEcslent's decoder)
// almost every call is one made before. A remembered value is std::pow's
// own, so the bits are the same whatever the table holds.
double repeated_pow(double x, double e) {
  struct Entry {
    std::uint64_t x = 0, e = 0;
    double value = 0;
    bool set = false;
  };
  static constexpr int kSlotBits = 10;
  thread_local std::array<Entry, std::size_t{1} << kSlotBits> table;
  const auto xb = std::bit_cast<std::uint64_t>(x), eb = std::bit_cast<std::uint64_t>(e);
  Entry& slot =
      table[((xb ^ (eb * 0xC2B2AE3D27D4EB4Full)) * 0x9E3779B97F4A7C15ull) >> (64 - kSlotBits)];
  if (!(slot.set && slot.x == xb && slot.e == eb)) slot = {xb, eb, std::pow(x, e), true};
  return slot.value;
}

double friend_terms(const ControllerParams& p, double h, double w) {
  const auto& f = p.fields;
  const double xh = 1.0 + h, xw = 1.0 + w, ih = 1.0 / xh, iw = 1.0 / xw;
  return ratio_law(f[kFriendHealthAttract], xh, ih) - ratio_law(f[kFriendHealthRepel], xh, ih) +
         ratio_law(f[kFriendCooldownAttract], xw, iw) - ratio_law(f[kFriendCooldownRepel], xw, iw);
}

double enemy_terms(const ControllerParams& p, double h, double w) {
  const auto& f = p.fields;
  const double xh = 1.0 + h, xw = 1.0 + w, ih = 1.0 / xh, iw = 1.0 / xw;
  return ratio_law(f[kEnemyHealthAttract], xh, ih) - ratio_law(f[kEnemyHealthRepel], xh, ih) +
         ratio_law(f[kEnemyCooldownAttract], xw, iw) - ratio_law(f[kEnemyCooldownRepel], xw, iw);
}

void FieldBlock::reserve(int capacity) {
  // Every array holds capacity + padding entries from here on: a tick writes
  // by index, with no push_back and no reallocation.
  const std::size_t n = static_cast<std::size_t>(capacity) + kBlockPadding;
  if (x.size() >= n) return;
  for (auto* v : {&x, &y, &z, &health, &cooldown, &friend_terms, &mask, &fx, &fy, &fz, &target_x,
                  &target_y, &target_z, &target_on, &nearest_d2, &nearest})
    v->resize(n);
  unit.resize(n);
}

void FieldBlock::clear() {
  count = 0;
}

void FieldBlock::push(int unit_index, double px, double py, double pz, double health_fraction,
                      double cooldown_fraction) {
  if (static_cast<std::size_t>(count) + kBlockPadding >= x.size()) reserve(2 * count + 1);
  const int k = count++;
  x[k] = px, y[k] = py, z[k] = pz;
  health[k] = health_fraction, cooldown[k] = cooldown_fraction;
  mask[k] = 1.0;
  unit[k] = unit_index;
}

namespace {

// Four ratio laws, attract_h - repel_h + attract_w - repel_w, on lanes of
// health and cooldown fractions: ratio_law's arithmetic, lane by lane (V is
// Lanes or Wide: the same operations on each lane, so the same bits).
template <typename V>
struct LaneTerms {
  LanePower<V> pa, pb, pc, pd;
  V ca, cb, cc, cd;
  // A term whose coefficient is +0 contributes exactly +0 (its power is
  // finite and positive), so it is not computed; nor is a reciprocal that no
  // computed term uses. The baseline has no health or cooldown fields at all.
  bool on_a, on_b, on_c, on_d, any, inv_h, inv_w;
  static bool on(const FieldParam& f) { return !(f.c == 0.0 && !std::signbit(f.c)); }
  LaneTerms(const FieldParam& a, const FieldParam& b, const FieldParam& c, const FieldParam& d)
      : pa(a.e),
        pb(b.e),
        pc(c.e),
        pd(d.e),
        ca(lanes::splat_as<V>(a.c)),
        cb(lanes::splat_as<V>(b.c)),
        cc(lanes::splat_as<V>(c.c)),
        cd(lanes::splat_as<V>(d.c)),
        on_a(on(a)),
        on_b(on(b)),
        on_c(on(c)),
        on_d(on(d)),
        any(on_a || on_b || on_c || on_d),
        inv_h((on_a && a.e < 0) || (on_b && b.e < 0)),
        inv_w((on_c && c.e < 0) || (on_d && d.e < 0)) {}
  V operator()(V h, V w) const {
    const V one = lanes::splat_as<V>(1.0), zero{};
    const V xh = one + h, xw = one + w;
    const V ih = inv_h ? one / xh : one, iw = inv_w ? one / xw : one;
    const V ta = on_a ? ca * pa.of_repeating(xh, ih) : zero;
    const V tb = on_b ? cb * pb.of_repeating(xh, ih) : zero;
    const V tc = on_c ? cc * pc.of_repeating(xw, iw) : zero;
    const V td = on_d ? cd * pd.of_repeating(xw, iw) : zero;
    return ta - tb + tc - td;
  }
};

}  // namespace

void FieldBlock::seal(const ControllerParams& own) {
  // Padding beyond count: a run of eight lanes starting at any entry < count
  // stays inside the arrays.
  reserve(count);
  const int n = count + kBlockPadding;
  auto zero = [&](std::vector<double>& v, int from) {
    std::fill(v.begin() + from, v.begin() + n, 0.0);
  };
  for (auto* v : {&x, &y, &z, &health, &cooldown, &mask}) zero(*v, count);
  std::fill(unit.begin() + count, unit.begin() + n, -1);
  felt_terms(*this, own, Relation::kFriend, friend_terms);
  for (auto* v : {&fx, &fy, &fz, &target_x, &target_y, &target_z, &target_on}) zero(*v, 0);
  std::fill(nearest_d2.begin(), nearest_d2.begin() + n, std::numeric_limits<double>::infinity());
  std::fill(nearest.begin(), nearest.begin() + n, -1.0);
}

void felt_terms(const FieldBlock& b, const ControllerParams& viewer, Relation relation,
                std::vector<double>& out) {
  const int n = b.count + kBlockPadding;
  if (static_cast<int>(out.size()) < n) out.resize(n);
  std::fill(out.begin(), out.begin() + n, 0.0);
  const auto& f = viewer.fields;
  const bool friends = relation == Relation::kFriend;
  // Eight lanes a step (the blocks' padding is eight entries).
  const LaneTerms<Wide> felt(f[friends ? kFriendHealthAttract : kEnemyHealthAttract],
                             f[friends ? kFriendHealthRepel : kEnemyHealthRepel],
                             f[friends ? kFriendCooldownAttract : kEnemyCooldownAttract],
                             f[friends ? kFriendCooldownRepel : kEnemyCooldownRepel]);
  if (!felt.any) return;
  for (int j = 0; j < b.count; j += kBlockPadding) {
    const Wide h = lanes::load_wide(&b.health[j]), w = lanes::load_wide(&b.cooldown[j]);
    const Wide m = lanes::load_wide(&b.mask[j]);
    lanes::store_wide(&out[j], m > Wide{} ? felt(h, w) : Wide{});
  }
}

namespace {

// Out of line, each with its own LaneLaw: the instantiation without
// kSkipPadding then compiles as the loop did before there were two (inlined
// together, or with the law passed by reference, BM_FriendPairs/30 ran 6 to
// 20% slower).
//
// kNoTerms: every felt term of the block is +0 (a controller with no health
// or cooldown field, as the baseline's zealots, the biggest block of most
// skirmishes). The pair's two directions, (law + terms_j) m and
// (law + terms_i) m, are then the same operations on the same operands, and
// so are their products with the offsets: computed once, the same bits.
//
// The mask is 1 on units and 0 on padding, and 1/d is +0 or positive, so
// mask x 1/d is 1/d or +0: a select gives those bits without the product.
template <bool kSkipPadding, bool kNoTerms>
[[gnu::noinline]] void friend_triangle(FieldBlock& b, const PairLaw& pair_law) {
  const LaneLaw law(pair_law);
  const int n = b.count;
  const double* __restrict x = b.x.data();
  const double* __restrict y = b.y.data();
  const double* __restrict z = b.z.data();
  const double* __restrict terms = b.friend_terms.data();
  const double* __restrict mask = b.mask.data();
  double* __restrict fx = b.fx.data();
  double* __restrict fy = b.fy.data();
  double* __restrict fz = b.fz.data();
  // Row i meets j > i only; the pair's force on j is written into j's
  // accumulator directly. Order of additions is fixed: deterministic.
  for (int i = 0; i < n; ++i) {
    const double px = x[i], py = y[i], pz = z[i];
    const Wide terms_i = lanes::splat_wide(terms[i]);
    RowForce row;
    for (int j = i + 1; j < n; j += kBlockPadding) {
      const PairGeometry g = pair_geometry(x + j, y + j, z + j, px, py, pz);
      const Wide law_d = row_law_value<kSkipPadding>(law, g, j, n);
      const Wide m = lanes::load_wide(mask + j) > Wide{} ? g.inv_d : Wide{};
      const Wide on_j = (law_d + terms_i) * m;
      const Wide on_i = kNoTerms ? on_j : (law_d + lanes::load_wide(terms + j)) * m;
      row.add(on_i, g, j + kLanes < n);
      subtract_force(fx + j, fy + j, fz + j, on_j, g);
    }
    row.add_to(fx[i], fy[i], fz[i]);
  }
}

// Whether the first `entries` felt terms and the padding after them are all
// +0 (bitwise: a -0 term would change a zero force's sign).
bool all_plus_zero(const std::vector<double>& felt, int entries) {
  return std::all_of(felt.begin(), felt.begin() + entries + kBlockPadding,
                     [](double v) { return std::bit_cast<std::uint64_t>(v) == 0; });
}

template <bool kSkipPadding>
void friend_triangle_for(FieldBlock& b, const PairLaw& pair_law) {
  if (all_plus_zero(b.friend_terms, b.count)) {
    friend_triangle<kSkipPadding, true>(b, pair_law);
  } else {
    friend_triangle<kSkipPadding, false>(b, pair_law);
  }
}

}  // namespace

void accumulate_friend_pairs(FieldBlock& b, const PairLaw& pair_law) {
  if (LaneLaw::is_fractional(pair_law)) {
    friend_triangle_for<true>(b, pair_law);
  } else {
    friend_triangle_for<false>(b, pair_law);
  }
}

namespace {

// Each a entry's nearest b entry, kept per lane of a four-lane stride over
// b (lane k sees entries j with j % 4 == k); padding never wins.
struct RowNearest {
  Lanes d2 = splat(std::numeric_limits<double>::infinity());
  Lanes j = splat(-1.0);

  void update(Lanes pair_d2, Lanes lane_j, Lanes lane_mask) {
    const auto closer = (pair_d2 < d2) & (lane_mask > Lanes{});
    d2 = closer ? pair_d2 : d2;
    j = closer ? lane_j : j;
  }
  // Lanes hold the first minimum of their own stride; the lowest (d2, j) wins.
  void result(double& best_d2, double& best_j) const {
    best_d2 = std::numeric_limits<double>::infinity(), best_j = -1;
    for (int k = 0; k < kLanes; ++k) {
      if (j[k] < 0) continue;
      if (best_j < 0 || d2[k] < best_d2 || (d2[k] == best_d2 && j[k] < best_j))
        best_d2 = d2[k], best_j = j[k];
    }
  }
};

// The pair loop of two blocks; kEnemies also finds nearest enemies.
// Out of line, each with its own LaneLaws, as friend_triangle.
//
// kOnA / kOnB: whether a's / b's units feel the other block at all. A side
// whose pair law has no term on and whose felt terms are all +0 (the
// baseline's enemy law and fields: none) gets exactly +0 from every pair,
// and adding or subtracting a zero leaves an accumulator as it was: it
// starts at +0, and a sum that starts at +0 is never -0 (round to nearest
// gives +0 for exact cancellation, and +0 + -0 is +0). So that side's
// products and stores are left out, the same bits.
template <bool kEnemies, bool kSkipPadding, bool kOnA, bool kOnB>
[[gnu::noinline]] void pairs_between(FieldBlock& a, FieldBlock& b, const PairLaw& pair_law_a,
                                     const PairLaw& pair_law_b,
                                     const std::vector<double>& b_felt_by_a,
                                     const std::vector<double>& a_felt_by_b) {
  const LaneLaw law_a(pair_law_a), law_b(pair_law_b);
  const int nb = b.count;
  const double* __restrict bx = b.x.data();
  const double* __restrict by = b.y.data();
  const double* __restrict bz = b.z.data();
  const double* __restrict b_terms = b_felt_by_a.data();
  const double* __restrict b_mask = b.mask.data();
  double* __restrict b_fx = b.fx.data();
  double* __restrict b_fy = b.fy.data();
  double* __restrict b_fz = b.fz.data();
  double* __restrict b_nearest_d2 = b.nearest_d2.data();
  double* __restrict b_nearest = b.nearest.data();
  const Wide lane_offsets = {0, 1, 2, 3, 4, 5, 6, 7};
  for (int i = 0; i < a.count; ++i) {
    const double px = a.x[i], py = a.y[i], pz = a.z[i];
    const Wide terms_i = lanes::splat_wide(a_felt_by_b[i]);
    const Wide index_i = lanes::splat_wide(static_cast<double>(i));
    RowForce row_force;
    RowNearest row;
    for (int j = 0; j < nb; j += kBlockPadding) {
      const PairGeometry g = pair_geometry(bx + j, by + j, bz + j, px, py, pz);
      const Wide mask = lanes::load_wide(b_mask + j);
      const Wide m = mask > Wide{} ? g.inv_d : Wide{};  // as friend_triangle's
      const bool second_half = j + kLanes < nb;
      if constexpr (kOnA) {
        const Wide on_i =
            (row_law_value<kSkipPadding>(law_a, g, j, nb) + lanes::load_wide(b_terms + j)) * m;
        row_force.add(on_i, g, second_half);
      }
      if constexpr (kOnB) {
        const Wide on_j = (row_law_value<kSkipPadding>(law_b, g, j, nb) + terms_i) * m;
        subtract_force(b_fx + j, b_fy + j, b_fz + j, on_j, g);
      }
      if constexpr (kEnemies) {
        // Nearest enemy of each j: strict < keeps the lowest i on ties.
        const Wide col_d2 = lanes::load_wide(b_nearest_d2 + j);
        const auto closer = g.d2 < col_d2;
        lanes::store_wide(b_nearest_d2 + j, closer ? g.d2 : col_d2);
        lanes::store_wide(b_nearest + j, closer ? index_i : lanes::load_wide(b_nearest + j));
        // Nearest enemy of i: the two halves in the four-lane order.
        const Wide lane_j = lane_offsets + static_cast<double>(j);
        row.update(lanes::low_half(g.d2), lanes::low_half(lane_j), lanes::low_half(mask));
        if (second_half)
          row.update(lanes::high_half(g.d2), lanes::high_half(lane_j), lanes::high_half(mask));
      }
    }
    if constexpr (kOnA) row_force.add_to(a.fx[i], a.fy[i], a.fz[i]);
    if constexpr (kEnemies) row.result(a.nearest_d2[i], a.nearest[i]);
  }
}

// Whether a side feels nothing from the other block: no term of its pair law
// on and every felt term +0.
bool feels_nothing(const PairLaw& law, const std::vector<double>& felt, int entries) {
  return LaneLaw::is_empty(law) && all_plus_zero(felt, entries);
}

template <bool kEnemies, bool kSkipPadding>
void pairs_between_for(FieldBlock& a, FieldBlock& b, const PairLaw& law_a, const PairLaw& law_b,
                       const std::vector<double>& b_felt_by_a,
                       const std::vector<double>& a_felt_by_b) {
  const bool on_a = !feels_nothing(law_a, b_felt_by_a, b.count);
  const bool on_b = !feels_nothing(law_b, a_felt_by_b, a.count);
  if (on_a && on_b) {
    pairs_between<kEnemies, kSkipPadding, true, true>(a, b, law_a, law_b, b_felt_by_a, a_felt_by_b);
  } else if (on_a) {
    pairs_between<kEnemies, kSkipPadding, true, false>(a, b, law_a, law_b, b_felt_by_a,
                                                       a_felt_by_b);
  } else if (on_b) {
    pairs_between<kEnemies, kSkipPadding, false, true>(a, b, law_a, law_b, b_felt_by_a,
                                                       a_felt_by_b);
  } else {
    pairs_between<kEnemies, kSkipPadding, false, false>(a, b, law_a, law_b, b_felt_by_a,
                                                        a_felt_by_b);
  }
}

template <bool kEnemies>
void accumulate_pairs_between(FieldBlock& a, FieldBlock& b, const PairLaw& pair_law_a,
                              const PairLaw& pair_law_b, const std::vector<double>& b_felt_by_a,
                              const std::vector<double>& a_felt_by_b) {
  if (LaneLaw::is_fractional(pair_law_a) || LaneLaw::is_fractional(pair_law_b)) {
    pairs_between_for<kEnemies, true>(a, b, pair_law_a, pair_law_b, b_felt_by_a, a_felt_by_b);
  } else {
    pairs_between_for<kEnemies, false>(a, b, pair_law_a, pair_law_b, b_felt_by_a, a_felt_by_b);
  }
}

}  // namespace

void accumulate_enemy_pairs(FieldBlock& a, FieldBlock& b, const PairLaw& law_a,
                            const PairLaw& law_b, const std::vector<double>& b_felt_by_a,
                            const std::vector<double>& a_felt_by_b) {
  // Each call finds the nearest among its own pairs only.
  const int nb = b.count + kBlockPadding;
  std::fill(b.nearest_d2.begin(), b.nearest_d2.begin() + nb,
            std::numeric_limits<double>::infinity());
  std::fill(b.nearest.begin(), b.nearest.begin() + nb, -1.0);
  accumulate_pairs_between<true>(a, b, law_a, law_b, b_felt_by_a, a_felt_by_b);
}

void accumulate_friend_pairs_between(FieldBlock& a, FieldBlock& b, const PairLaw& law_a,
                                     const PairLaw& law_b, const std::vector<double>& b_felt_by_a,
                                     const std::vector<double>& a_felt_by_b) {
  accumulate_pairs_between<false>(a, b, law_a, law_b, b_felt_by_a, a_felt_by_b);
}

void add_target_field(FieldBlock& b, const FieldParam& target, TargetLaw law, TargetSign sign) {
  // distance_law(target, d) / d, lane by lane, as the scalar would do it;
  // FastEcslent's law is -c (d + 1)^-e toward the target.
  const bool bounded = law == TargetLaw::kBounded;
  const Power power(bounded ? target.e : -target.e);
  const double toward = bounded ? target.c : -target.c;
  const Lanes c = splat(sign == TargetSign::kAttract ? std::abs(toward) : toward);
  const Lanes one = splat(1.0), zero{};
  const Lanes base_scale = splat(bounded ? 1e-3 : 1.0);
  for (int k = 0; k < b.count; k += kLanes) {
    const Lanes dx = load(&b.target_x[k]) - load(&b.x[k]);
    const Lanes dy = load(&b.target_y[k]) - load(&b.y[k]);
    const Lanes dz = load(&b.target_z[k]) - load(&b.z[k]);
    const Lanes d = lanes::sqrt(dx * dx + dy * dy + dz * dz);
    const Lanes x = one + d * base_scale;
    const Lanes scale = c * power(x, one / x) / d;
    const auto pulled = (load(&b.target_on[k]) > zero) & (d > zero);
    store(&b.fx[k], (pulled ? scale * dx : zero) + load(&b.fx[k]));
    store(&b.fy[k], (pulled ? scale * dy : zero) + load(&b.fy[k]));
    store(&b.fz[k], (pulled ? scale * dz : zero) + load(&b.fz[k]));
  }
}

}  // namespace micro3d
