// Property test: interval evaluations of the tetrahedron measures enclose the exact
// values at points of the box.
//
// 1,000,000 random boxes (fixed-seed std::mt19937_64): a random well-shaped tetrahedron in
// [-1,1]^3, each coordinate widened to a box of half-width 2^-k (k in [8, 44]), a quarter
// of the boxes degenerate (half-width 0: the enclosure must contain the exact value of
// the double inputs, the case that catches missing rounding). For each box, a random
// edge's dihedral_args and a random face's plane_args are evaluated with Interval,
// IntervalFast (inside a RoundingScope) and MpfrInterval at 53 bits; a random point of the
// box (coordinates often on the box faces) is evaluated with MpfrReal at 256 bits, and
// every enclosure must contain the point value. On every 16th box the angle range
// atan2_bounds(Y, X) must contain the 256-bit atan2 of the point values (in degrees).
// Two threads, each a fixed-seed stream of 500,000 boxes (the result does not depend on
// scheduling).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "geometry/tet_measures.hpp"
#include "verifier/interval/atan2_bounds.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/mpfr_real.hpp"
#include "verifier/interval/mpfr_thread_caches.hpp"
#include "verifier/interval/rounding.hpp"
#include "support_sanitized_scale.hpp"

namespace {

using namespace certimesh;
using namespace certimesh::verifier;
namespace bi = boost::numeric::interval_lib;

// Deliberately broken interval types, to show the property test can fail.
using ExactNoRounding = boost::numeric::interval<double, bi::policies<bi::rounded_arith_exact<double>, bi::checking_strict<double>>>;
using StockBoost = boost::numeric::interval<double, bi::policies<bi::save_state<bi::rounded_arith_std<double>>, bi::checking_strict<double>>>;

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }  // [0, 1)

struct BoxCase {
  std::array<Vec3d, 4> lo, hi, q;  // box per vertex, and a point inside
  int edge = 0, face = 0;
  bool point_box = false;
};

BoxCase make_case(std::mt19937_64& rng) {
  BoxCase c;
  std::array<Vec3d, 4> p;
  for (;;) {
    for (auto& v : p) v = Vec3d(2 * unit(rng) - 1, 2 * unit(rng) - 1, 2 * unit(rng) - 1);
    double o = orient6(p[0], p[1], p[2], p[3]);
    if (o < 0) {
      std::swap(p[2], p[3]);
      o = -o;
    }
    // well enough shaped: volume not tiny relative to the edge lengths
    double maxlen2 = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) maxlen2 = std::max(maxlen2, dot(p[j] - p[i], p[j] - p[i]));
    if (o > 0.05 * maxlen2 * std::sqrt(maxlen2)) break;
  }
  c.point_box = (rng() & 3) == 0;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) {
      const double h = c.point_box ? 0.0 : std::ldexp(1.0 + unit(rng), -8 - static_cast<int>(rng() % 37));
      const double lo = p[i][k] - h, hi = p[i][k] + h;
      c.lo[i][k] = lo;
      c.hi[i][k] = hi;
      const unsigned pick = rng() & 3;
      double q = pick == 0 ? lo : pick == 1 ? hi : lo + unit(rng) * (hi - lo);
      if (q < lo) q = lo;
      if (q > hi) q = hi;
      c.q[i][k] = q;
    }
  c.edge = static_cast<int>(rng() % 6);
  c.face = static_cast<int>(rng() % 4);
  return c;
}

template <class I>
struct Eval {
  Atan2Args<I> dih, pl;
};

template <class I>
Eval<I> evaluate(const BoxCase& c) {
  std::array<Vec3<I>, 4> v;
  for (int i = 0; i < 4; ++i) v[i] = Vec3<I>(I(c.lo[i].x, c.hi[i].x), I(c.lo[i].y, c.hi[i].y), I(c.lo[i].z, c.hi[i].z));
  const auto& e = kTetEdges[c.edge];
  const auto& f = kTetFaces[c.face];
  return {dihedral_args(v[e[0]], v[e[1]], v[e[2]], v[e[3]]), plane_args(v[f[0]], v[f[1]], v[f[2]])};
}

Eval<MpfrReal> evaluate_point(const BoxCase& c) {
  std::array<Vec3<MpfrReal>, 4> v;
  for (int i = 0; i < 4; ++i) v[i] = Vec3<MpfrReal>(c.q[i]);
  const auto& e = kTetEdges[c.edge];
  const auto& f = kTetFaces[c.face];
  return {dihedral_args(v[e[0]], v[e[1]], v[e[2]], v[e[3]]), plane_args(v[f[0]], v[f[1]], v[f[2]])};
}

template <class I>
bool encloses(const I& iv, const MpfrReal& v) {
  if constexpr (std::is_same_v<I, MpfrInterval>) {
    return iv.contains(v.get());
  } else {
    return mpfr_cmp_d(v.get(), iv.lower()) >= 0 && mpfr_cmp_d(v.get(), iv.upper()) <= 0;
  }
}

template <class I>
bool encloses(const Eval<I>& e, const Eval<MpfrReal>& p) {
  return encloses(e.dih.y, p.dih.y) && encloses(e.dih.x, p.dih.x) && encloses(e.pl.y, p.pl.y) && encloses(e.pl.x, p.pl.x);
}

template <class A, class B>
bool same_endpoints(const A& a, const B& b) {
  return a.lower() == b.lower() && a.upper() == b.upper();
}
template <class A, class B>
bool same_endpoints(const Eval<A>& a, const Eval<B>& b) {
  return same_endpoints(a.dih.y, b.dih.y) && same_endpoints(a.dih.x, b.dih.x) && same_endpoints(a.pl.y, b.pl.y) &&
         same_endpoints(a.pl.x, b.pl.x);
}

std::string describe(const BoxCase& c) {
  char buf[1200];
  int n = std::snprintf(buf, sizeof buf, "edge %d face %d point_box %d; box/point:", c.edge, c.face, c.point_box);
  for (int i = 0; i < 4 && n < 1000; ++i)
    for (int k = 0; k < 3 && n < 1000; ++k)
      n += std::snprintf(buf + n, sizeof buf - n, " [%a,%a]%a", c.lo[i][k], c.hi[i][k], c.q[i][k]);
  return buf;
}

// -1 / 0 / +1: the 256-bit atan2 of the point (degrees) is below / inside / above [lo, hi].
int point_angle_cmp(const Atan2Args<MpfrReal>& a, double lo, double hi) {
  free_mpfr_caches_at_thread_exit();  // this runs in the test's worker threads
  mpfr_t t;
  mpfr_init2(t, 256);
  mpfr_atan2u(t, a.y.get(), a.x.get(), 360, MPFR_RNDN);
  const int below = mpfr_cmp_d(t, lo) < 0, above = mpfr_cmp_d(t, hi) > 0;
  mpfr_clear(t);
  return below ? -1 : above ? 1 : 0;
}

struct Stats {
  long boxes = 0, point_boxes = 0;
  long fail_interval = 0, fail_fast = 0, fail_mpfr = 0, fast_differs = 0, mpfr_differs = 0, exceptions = 0;
  long angle_checked = 0, angle_split = 0, angle_fail = 0;
  double max_rel_width = 0;
  std::string first;
  void merge(const Stats& o) {
    boxes += o.boxes, point_boxes += o.point_boxes, fail_interval += o.fail_interval, fail_fast += o.fail_fast;
    fail_mpfr += o.fail_mpfr, fast_differs += o.fast_differs, mpfr_differs += o.mpfr_differs;
    exceptions += o.exceptions, angle_checked += o.angle_checked, angle_split += o.angle_split;
    angle_fail += o.angle_fail, max_rel_width = std::max(max_rel_width, o.max_rel_width);
    if (first.empty()) first = o.first;
  }
};

// One stream of boxes; runs in its own thread (precisions are thread-local).
Stats run_boxes(std::uint64_t seed, long count) {
  MpfrInterval::set_default_precision(53);
  MpfrReal::set_default_precision(256);
  std::mt19937_64 rng(seed);
  Stats st;
  for (long n = 0; n < count; ++n) {
    const BoxCase c = make_case(rng);
    ++st.boxes;
    st.point_boxes += c.point_box;
    try {
      const Eval<Interval> ei = evaluate<Interval>(c);
      Eval<IntervalFast> ef = [&] {
        RoundingScope up;
        return evaluate<IntervalFast>(c);
      }();
      const Eval<MpfrInterval> em = evaluate<MpfrInterval>(c);
      const Eval<MpfrReal> ep = evaluate_point(c);
      const bool oki = encloses(ei, ep), okf = encloses(ef, ep), okm = encloses(em, ep);
      st.fail_interval += !oki;
      st.fail_fast += !okf;
      st.fail_mpfr += !okm;
      st.fast_differs += !same_endpoints(ei, ef);
      st.mpfr_differs += !same_endpoints(ei, em);
      if ((!oki || !okf || !okm) && st.first.empty()) st.first = describe(c);
      if (c.point_box) {
        const double w = (ei.dih.x.upper() - ei.dih.x.lower()) / (1e-300 + std::fabs(ei.dih.x.upper()));
        st.max_rel_width = std::max(st.max_rel_width, w);
      }
      if (n % 16 == 0) {
        for (int which = 0; which < 2; ++which) {
          const Atan2Args<Interval>& a = which ? ei.pl : ei.dih;
          const AngleRangeDeg r = atan2_bounds(a.y, a.x);
          if (!r.ok) {
            ++st.angle_split;
            continue;
          }
          ++st.angle_checked;
          if (point_angle_cmp(which ? ep.pl : ep.dih, r.lo_deg, r.hi_deg) != 0) {
            ++st.angle_fail;
            if (st.first.empty()) st.first = "angle: " + describe(c);
          }
        }
      }
    } catch (const std::exception& e) {
      ++st.exceptions;
      if (st.first.empty()) st.first = std::string(e.what()) + ": " + describe(c);
    }
  }
  return st;
}

// Sanitized scale: 100,000 boxes (the first 50,000 of each stream), every count checked.
TEST(IntervalEnclosure, MillionBoxesTetMeasures) {
  constexpr long kBoxes = certimesh::test_support::full_or_sanitized(1'000'000L, 100'000L);
  constexpr int kThreads = 2;  // two fixed-seed streams of kBoxes / 2 boxes
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Stats> part(kThreads);
  std::vector<std::thread> workers;
  for (int t = 0; t < kThreads; ++t)
    workers.emplace_back([&part, t] { part[t] = run_boxes(0xce271e5ULL + 7919 * t, kBoxes / kThreads); });
  for (auto& w : workers) w.join();
  Stats st;
  for (const Stats& p : part) st.merge(p);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[ measured ] %ld boxes (%ld point boxes) in %.1f s wall (%d threads): enclosure failures Interval %ld, "
      "IntervalFast %ld, MpfrInterval(53) %ld; endpoints differing from Interval: IntervalFast %ld, "
      "MpfrInterval(53) %ld; exceptions %ld; angle ranges checked %ld (split needed %ld), failures %ld; max "
      "relative width of a point-box dihedral x %.3g\n",
      st.boxes, st.point_boxes, secs, kThreads, st.fail_interval, st.fail_fast, st.fail_mpfr, st.fast_differs,
      st.mpfr_differs, st.exceptions, st.angle_checked, st.angle_split, st.angle_fail, st.max_rel_width);
  EXPECT_EQ(st.boxes, kBoxes);
  EXPECT_EQ(st.fail_interval, 0) << st.first;
  EXPECT_EQ(st.fail_fast, 0) << st.first;
  EXPECT_EQ(st.fail_mpfr, 0) << st.first;
  EXPECT_EQ(st.exceptions, 0) << st.first;
  EXPECT_EQ(st.angle_fail, 0) << st.first;
  EXPECT_EQ(st.fast_differs, 0);  // same correctly rounded operations
  EXPECT_EQ(st.mpfr_differs, 0);  // same formulas, same 53-bit directed rounding
  EXPECT_GT(st.angle_checked, kBoxes / 16);
  EXPECT_GT(st.max_rel_width, 0.0);  // point boxes do get nonzero widths (rounding happened)
}

// Every measure of tet_measures.hpp instantiates with Interval and IntervalFast and
// encloses the 256-bit values (circumradius, radius-edge ratio, orient6, volume).
TEST(IntervalEnclosure, AllMeasuresInstantiate) {
  MpfrReal::set_default_precision(256);
  std::mt19937_64 rng(0x7e7ULL);
  for (int n = 0; n < 3000; ++n) {
    const BoxCase c = make_case(rng);
    std::array<Vec3<Interval>, 4> v;
    std::array<Vec3<IntervalFast>, 4> f;
    std::array<Vec3<MpfrReal>, 4> p;
    for (int i = 0; i < 4; ++i) {
      v[i] = Vec3<Interval>(Interval(c.lo[i].x, c.hi[i].x), Interval(c.lo[i].y, c.hi[i].y), Interval(c.lo[i].z, c.hi[i].z));
      f[i] = Vec3<IntervalFast>(v[i]);
      p[i] = Vec3<MpfrReal>(c.q[i]);
    }
    const Interval vals[] = {orient6(v[0], v[1], v[2], v[3]), signed_volume(v[0], v[1], v[2], v[3]),
                             circumradius(v[0], v[1], v[2], v[3]), radius_edge_ratio(v[0], v[1], v[2], v[3])};
    IntervalFast fvals[4];
    {
      RoundingScope up;
      fvals[0] = orient6(f[0], f[1], f[2], f[3]);
      fvals[1] = signed_volume(f[0], f[1], f[2], f[3]);
      fvals[2] = circumradius(f[0], f[1], f[2], f[3]);
      fvals[3] = radius_edge_ratio(f[0], f[1], f[2], f[3]);
    }
    const MpfrReal refs[] = {orient6(p[0], p[1], p[2], p[3]), signed_volume(p[0], p[1], p[2], p[3]),
                             circumradius(p[0], p[1], p[2], p[3]), radius_edge_ratio(p[0], p[1], p[2], p[3])};
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(encloses(vals[k], refs[k])) << k << " " << describe(c);
      ASSERT_TRUE(same_endpoints(vals[k], fvals[k])) << k;
    }
  }
}

// The same harness must catch interval types that do not round outward.
template <class I>
long count_failures(long boxes, long* point_box_failures) {
  std::mt19937_64 rng(0xbadULL);
  long fails = 0;
  *point_box_failures = 0;
  for (long n = 0; n < boxes; ++n) {
    const BoxCase c = make_case(rng);
    const Eval<I> e = evaluate<I>(c);
    const Eval<MpfrReal> ep = evaluate_point(c);
    if (!encloses(e, ep)) {
      ++fails;
      *point_box_failures += c.point_box;
    }
  }
  return fails;
}

TEST(IntervalEnclosure, HarnessCatchesNonRoundingIntervals) {
  MpfrReal::set_default_precision(256);
  long pb = 0;
  const long exact_fails = count_failures<ExactNoRounding>(20'000, &pb);
  std::printf("[ measured ] rounded_arith_exact (no rounding): %ld of 20000 boxes fail (%ld of them point boxes)\n",
              exact_fails, pb);
  EXPECT_GT(exact_fails, 1000);
  const long stock_fails = count_failures<StockBoost>(20'000, &pb);
  std::printf("[ measured ] stock save_state<rounded_arith_std<double>>: %ld of 20000 boxes fail (%ld point boxes)\n",
              stock_fails, pb);
  // Not asserted: whether the stock policy is miscompiled depends on compiler and flags.
  long ours = 0;
  EXPECT_EQ(count_failures<Interval>(20'000, &ours), 0);
}

}  // namespace
