#include "verifier/certificate/theorem14_certificate.hpp"

#include <stdexcept>

#include "verifier/certificate/format.hpp"
#include "verifier/lattice/theorem14_functions.hpp"
#include "verifier/lattice/theorem14_geometry.hpp"

namespace certimesh::verifier::certificate {
namespace {

uint8_t test_code(bnb::Closure c) {
  switch (c) {
    case bnb::Closure::EnclosureBound: return uint8_t(LeafTest::EnclosureBound);
    case bnb::Closure::QueuedBound: return uint8_t(LeafTest::QueuedBound);
    case bnb::Closure::Conjunction: return uint8_t(LeafTest::Conjunction);
    case bnb::Closure::Undecided: return uint8_t(LeafTest::Undecided);
    case bnb::Closure::ExactCorner: return uint8_t(LeafTest::ExactCorner);
    case bnb::Closure::ExactSegment: return uint8_t(LeafTest::ExactSegment);
    case bnb::Closure::Counterexample: return uint8_t(LeafTest::Counterexample);
    default: break;
  }
  throw std::logic_error(std::string("certificate: a Theorem 14 leaf closed by ") + bnb::closure_name(c));
}

template <class L>
void put_leaf_head(ByteWriter& w, const std::array<double, 3>& rlo, const std::array<double, 3>& rhi, const L& leaf) {
  if (leaf.pins.count != 0) throw std::logic_error("certificate: a pinned Theorem 14 leaf");
  w.varint(uint64_t(leaf.component));
  w.u8(test_code(leaf.closure));
  for (int i = 0; i < 3; ++i) {
    const auto [d, k] = bisection_index(rlo[i], rhi[i], leaf.region.lo[i], leaf.region.hi[i], leaf.depth[i]);
    w.varint(uint64_t(d));
    w.varint(k);
  }
}

}  // namespace

std::pair<int, uint64_t> bisection_index(double lo, double hi, double rlo, double rhi, int depth) {  // root [lo, hi], region [rlo, rhi]
  if (depth < 0 || depth > 62) throw std::logic_error("certificate: bisection depth out of range");
  uint64_t k = 0;
  for (int l = 0; l < depth; ++l) {
    const double m = 0.5 * (lo + hi);
    if (rlo >= m) k = 2 * k + 1, lo = m;
    else k = 2 * k, hi = m;
  }
  if (lo != rlo || hi != rhi) throw std::logic_error("certificate: a Theorem 14 leaf region is not a bisection part of the root");
  return {depth, k};
}

Theorem14Certificate::Theorem14Certificate(const lattice::Theorem14Options& o) : file_(Kind::Theorem14, "certimesh prove theorem-14") {
  file_.meta("max_depth", std::to_string(o.max_depth));
  file_.meta("sigma_scale", std::to_string(o.sigma_scale));
}

Theorem14Certificate::PerCase& Theorem14Certificate::at(int case_id) {
  auto it = cases_.find(case_id);
  if (it != cases_.end()) return it->second;
  PerCase& c = cases_[case_id];
  const lattice::t14::Geometry g = lattice::t14::build_geometry(case_id);
  const bnb::Box<3> root = lattice::t14::p_box(g);
  c.lo = root.lo;
  c.hi = root.hi;
  return c;
}

void Theorem14Certificate::objective_closed(int case_id, lattice::Objective objective, const bnb::Leaf<3>& leaf) {
  PerCase& c = at(case_id);
  ByteWriter& w = c.objective[size_t(objective)];
  put_leaf_head(w, c.lo, c.hi, leaf);
  w.f64(leaf.bound);
  ++c.objective_leaves[size_t(objective)];
}

void Theorem14Certificate::min_angle_30_closed(int case_id, const bnb::Leaf<3, lattice::MinAngle30Evidence>& leaf) {
  PerCase& c = at(case_id);
  put_leaf_head(c.min30, c.lo, c.hi, leaf);
  if (leaf.closure == bnb::Closure::Conjunction)
    for (const lattice::EdgeTest& e : leaf.evidence) {
      c.min30.u8(test_code(e.closure));
      c.min30.u8(e.corner);
      c.min30.i8(e.segment_axis);
      c.min30.i8(e.segment_log2);
    }
  ++c.min30_leaves;
}

size_t Theorem14Certificate::write(const std::string& path, const lattice::Theorem14Result& result) {
  for (const auto& rc : result.cases) {
    PerCase& c = at(rc.id);
    const lattice::t14::Geometry g = lattice::t14::build_geometry(rc.id);
    ByteWriter w;
    w.u8(unsigned(rc.id));
    for (int i = 0; i < 3; ++i) w.f64(c.lo[i]), w.f64(c.hi[i]);
    w.varint(g.star.size());
    for (const auto& s : g.star)
      for (const Vec3i& v : {s.a, s.b, s.c})
        for (int i = 0; i < 3; ++i) w.i8(int(v[i]));
    for (int o = 0; o < 3; ++o) {
      w.varint(uint64_t(c.objective_leaves[size_t(o)]));
      w.bytes(c.objective[size_t(o)].data());
    }
    w.u8(c.min30_leaves > 0 ? 1 : 0);
    if (c.min30_leaves > 0) {
      w.varint(uint64_t(c.min30_leaves));
      w.bytes(c.min30.data());
    }
    for (const lattice::Extremum* e : {&rc.min_dih, &rc.max_dih, &rc.max_ratio}) w.f64(e->lo), w.f64(e->hi);
    w.u8(rc.connectivity == lattice::Outcome::Proven ? 1 : 0);
    w.u8(rc.angles == lattice::Outcome::Proven ? 1 : 0);
    w.varint(uint64_t(rc.lattice_spheres));
    w.varint(uint64_t(rc.lattice_tetrahedra));
    file_.section(Tag::Theorem14Case, w.take());
  }
  return file_.write(path);
}

}  // namespace certimesh::verifier::certificate
