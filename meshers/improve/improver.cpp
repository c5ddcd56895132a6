#include "meshers/improve/improver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/improve/contraction.hpp"
#include "meshers/improve/edge_removal.hpp"
#include "meshers/improve/face_removal.hpp"
#include "meshers/improve/flip_with_move.hpp"
#include "meshers/improve/insertion.hpp"
#include "meshers/improve/smoothing.hpp"
#include "meshers/improve/surface_projection.hpp"
#include "meshers/improve/vertex_coloring.hpp"

namespace certimesh::improve {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kCostlyTets = 256;  // the worst tets of a pass that may try contraction, insertion

double deg(double rad) { return rad * (180.0 / kPi); }
double rad(double d) { return d * (kPi / 180.0); }

// What the improver remembers of each tet slot: its quality (radians) and its dihedral
// extremes by the report's formula (degrees), refreshed whenever the tet changes.
struct TetInfo {
  double q = 0;
  double dmin = 0, dmax = 0;
};

class Improver {
 public:
  Improver(TetComplex& c, const ImproveOptions& o) : c_(c), o_(o), goal_(rad(o.goal_deg)) {
    if (o.surface) projector_.emplace(*o.surface, o.projection_tolerance);
    ops_.bias = o.bias;
    ops_.change_boundary = o.change_boundary;
    info_.resize(size_t(c.num_slots()));
    parallel_chunks(c.num_slots(), o.threads, 4096, [&](int64_t b, int64_t e) {
      for (int64_t t = b; t < e; ++t) refresh(int32_t(t));
    });
  }

  ImproveStats run() {
    const auto t0 = Clock::now();
    ImproveStats st;
    st.before = record();
    PassRecord prev = st.before;
    int idle = 0;
    st.stopped = c_.num_tets() == 0 ? "empty" : "pass limit";
    for (int pass = 1; pass <= o_.max_passes && c_.num_tets() > 0; ++pass) {
      if (prev.below_goal == 0) {
        st.stopped = "goal";
        break;
      }
      // This pass's limits: the proven bounds, tightened to the current dihedral extremes
      // so that neither extreme can get worse.
      ops_.limits = o_.limits;
      ops_.limits.min_dihedral = std::isnan(o_.limits.min_dihedral) ? prev.min_dihedral_deg : std::max(o_.limits.min_dihedral, prev.min_dihedral_deg);
      ops_.limits.max_dihedral = std::isnan(o_.limits.max_dihedral) ? prev.max_dihedral_deg : std::min(o_.limits.max_dihedral, prev.max_dihedral_deg);
      int64_t applied = smoothing_pass(st);
      applied += topology_pass(st);
      PassRecord rec = record();
      rec.operations = applied;
      st.history.push_back(rec);
      st.passes = pass;
      const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
      if (o_.progress)
        std::fprintf(stderr, "\rimprove: pass %d, worst quality %.2f deg, dihedral %.2f..%.2f deg, %lld below goal, %.1f s   ", pass,
                     rec.worst_quality_deg, rec.min_dihedral_deg, rec.max_dihedral_deg, (long long)rec.below_goal, secs);
      const bool gained = rec.worst_quality_deg > prev.worst_quality_deg || rec.below_goal < prev.below_goal;
      idle = gained ? 0 : idle + 1;
      prev = rec;
      if (rec.below_goal == 0) {
        st.stopped = "goal";
        break;
      }
      if (applied == 0 || idle >= 2) {
        st.stopped = "no progress";
        break;
      }
      if (o_.max_seconds > 0 && secs > o_.max_seconds) {
        st.stopped = "time limit";
        break;
      }
    }
    if (o_.progress) std::fprintf(stderr, "\n");
    st.after = prev;
    st.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return st;
  }

 private:
  // Not thread-safe when slots were added since the last resize of info_ (callers resize).
  void refresh(int32_t t) {
    if (!c_.alive(t)) return;
    const auto p = c_.corners(t);
    TetInfo& I = info_[size_t(t)];
    I.q = tet_quality(p, o_.bias);
    I.dmin = INFINITY, I.dmax = -INFINITY;
    for (const auto& e : kTetEdges) {
      const double d = dihedral_deg(p[size_t(e[0])], p[size_t(e[1])], p[size_t(e[2])], p[size_t(e[3])]);
      I.dmin = std::min(I.dmin, d);
      I.dmax = std::max(I.dmax, d);
    }
  }

  PassRecord record() const {
    PassRecord r{INFINITY, INFINITY, -INFINITY, 0, c_.num_tets(), 0};
    for (int32_t t = 0; t < c_.num_slots(); ++t) {
      if (!c_.alive(t)) continue;
      const TetInfo& I = info_[size_t(t)];
      r.worst_quality_deg = std::min(r.worst_quality_deg, deg(I.q));
      r.min_dihedral_deg = std::min(r.min_dihedral_deg, I.dmin);
      r.max_dihedral_deg = std::max(r.max_dihedral_deg, I.dmax);
      r.below_goal += I.q < goal_;
    }
    return r;
  }

  // Live tets below the goal, worst first (ties by slot).
  std::vector<int32_t> bad_tets() const {
    std::vector<int32_t> bad;
    for (int32_t t = 0; t < c_.num_slots(); ++t)
      if (c_.alive(t) && info_[size_t(t)].q < goal_) bad.push_back(t);
    std::sort(bad.begin(), bad.end(), [&](int32_t a, int32_t b) {
      const double qa = info_[size_t(a)].q, qb = info_[size_t(b)].q;
      return qa != qb ? qa < qb : a < b;
    });
    return bad;
  }

  int64_t smoothing_pass(ImproveStats& st) {
    std::vector<int32_t> verts;
    for (int32_t t : bad_tets())
      for (int32_t v : c_.tet(t)) verts.push_back(v);
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    SmoothSettings ss;
    ss.bias = o_.bias;
    ss.limits = ops_.limits;
    ss.surface = projector_ ? &*projector_ : nullptr;
    int64_t moved = 0;
    for (const auto& cls : color_vertices(c_, verts)) {
      std::vector<SmoothOutcome> out(cls.size());
      parallel_chunks(int64_t(cls.size()), o_.threads, 8, [&](int64_t b, int64_t e) {
        thread_local SmoothScratch scratch;
        for (int64_t i = b; i < e; ++i) {
          out[size_t(i)] = smooth_vertex(c_, cls[size_t(i)], ss, scratch);
          if (out[size_t(i)].moved)
            for (int32_t t : scratch.star) refresh(t);
        }
      });
      for (const SmoothOutcome& r : out) {
        moved += r.moved;
        st.cut_function_evaluations += r.evaluations;
        st.volume_change += r.volume_change;
      }
    }
    st.operations[size_t(OpKind::Smoothing)] += moved;
    return moved;
  }

  // The best proposal among the removals of t's six edges and the face removals from its
  // four faces; failing those and if `costly`, the best contraction of one of its edges;
  // failing that, an insertion in it.
  bool propose_best(int32_t t, Operation& best, int64_t* evaluations, bool costly) const {
    Operation cand;
    bool found = false;
    const Tet T = c_.tet(t);
    const auto take = [&](bool ok) {
      if (ok && (!found || cand.new_worst > best.new_worst)) best = cand, found = true;
    };
    for (const auto& e : kTetEdges) take(propose_edge_removal(c_, T[size_t(e[0])], T[size_t(e[1])], t, ops_, cand));
    for (int i = 0; i < 4; ++i) take(propose_face_removal(c_, t, i, ops_, cand));
    if (found || !costly) return found;
    // The same flips with a vertex move that repairs them (flip_with_move.hpp).
    const OpSettings raw = raw_settings(ops_);
    Operation flip;
    for (const auto& e : kTetEdges)
      if (propose_edge_removal(c_, T[size_t(e[0])], T[size_t(e[1])], t, raw, flip)) take(propose_flip_with_move(c_, flip, ops_, cand));
    for (int i = 0; i < 4; ++i)
      if (propose_face_removal(c_, t, i, raw, flip)) take(propose_flip_with_move(c_, flip, ops_, cand));
    if (found) return true;
    const SurfaceProjector* proj = projector_ ? &*projector_ : nullptr;
    for (const auto& e : kTetEdges) take(propose_contraction(c_, T[size_t(e[0])], T[size_t(e[1])], ops_, proj, cand, evaluations));
    if (found) return true;
    take(propose_insertion(c_, t, ops_, cand));
    return found;
  }

  int64_t topology_pass(ImproveStats& st) {
    const std::vector<int32_t> bad = bad_tets();
    // Contraction and insertion cost far more to propose than flips and rarely pay: only the
    // worst tets try them (a fixed count, so the choice does not depend on the threads).
    const size_t costly = std::max<size_t>(kCostlyTets, bad.size() / 8);
    std::vector<Operation> props(bad.size());
    std::vector<uint8_t> has(bad.size(), 0);
    std::vector<int64_t> evaluations(bad.size(), 0);
    parallel_chunks(int64_t(bad.size()), o_.threads, 16, [&](int64_t b, int64_t e) {
      for (int64_t i = b; i < e; ++i) has[size_t(i)] = propose_best(bad[size_t(i)], props[size_t(i)], &evaluations[size_t(i)], size_t(i) < costly);
    });
    for (int64_t n : evaluations) st.cut_function_evaluations += n;
    int64_t applied = 0;
    std::vector<int32_t> created;
    for (size_t i = 0; i < bad.size(); ++i) {
      if (!has[i] || !still_valid(c_, props[i])) continue;
      Operation& op = props[i];
      // A boundary change also depends on edges outside its tets (the new boundary edge
      // must not exist): propose it again on the current mesh.
      if (op.boundary_changes && !propose_best(bad[i], op, &st.cut_function_evaluations, i < costly)) continue;
      created.clear();
      if (!commit(c_, op, &created)) continue;
      info_.resize(size_t(c_.num_slots()));
      for (int32_t t : created) refresh(t);
      if (o_.check_each_operation) {
        const std::string msg = c_.check();
        if (!msg.empty()) throw std::logic_error("improve: after " + std::string(op_name(op.kind)) + ": " + msg);
      }
      ++st.operations[size_t(op.kind)];
      st.volume_change += op.volume_change;
      ++applied;
    }
    return applied;
  }

  TetComplex& c_;
  const ImproveOptions& o_;
  const double goal_;
  std::optional<SurfaceProjector> projector_;
  OpSettings ops_;
  std::vector<TetInfo> info_;
};

}  // namespace

ImproveResult improve_mesh(const TetMesh& mesh, const ImproveOptions& options) {
  for (int8_t r : mesh.tet_region)
    if (r != 1) throw InputError("improve: the mesh has several regions (double-sided); improvement needs one");
  if (!(options.goal_deg > 0 && options.goal_deg < 90)) throw InputError("improve: the goal must be between 0 and 90 degrees");
  if (!(options.bias > 0)) throw InputError("improve: the bias must be positive");
  if (options.surface && !(options.projection_tolerance > 0)) throw InputError("improve: the projection tolerance must be positive");
  TetComplex c = TetComplex::from_mesh(mesh, "improve");
  Improver imp(c, options);
  ImproveResult r;
  r.stats = imp.run();
  int64_t applied = 0;
  for (int64_t n : r.stats.operations) applied += n;
  r.mesh = applied == 0 ? mesh : c.to_mesh();
  return r;
}

nlohmann::json improvement_to_json(const ImproveStats& s, const ImproveOptions& o) {
  nlohmann::json ops = nlohmann::json::object();
  for (int k = 0; k < kOpKinds; ++k) ops[std::string(op_name(OpKind(k)))] = s.operations[size_t(k)];
  const auto rec = [](const PassRecord& r) {
    return nlohmann::json{{"worst_quality_deg", r.worst_quality_deg}, {"min_dihedral_deg", r.min_dihedral_deg},
                          {"max_dihedral_deg", r.max_dihedral_deg}, {"below_goal", r.below_goal},
                          {"tetrahedra", r.tetrahedra}, {"operations", r.operations}};
  };
  nlohmann::json hist = nlohmann::json::array();
  for (const auto& h : s.history) hist.push_back(rec(h));
  return {{"passes", s.passes},
          {"operations", ops},
          {"seconds", s.seconds},
          {"stopped", s.stopped},
          {"goal_deg", o.goal_deg},
          {"bias", o.bias},
          {"cut_function_evaluations", s.cut_function_evaluations},
          {"volume_change", s.volume_change},
          {"before", rec(s.before)},
          {"after", rec(s.after)},
          {"history", hist}};
}

}  // namespace certimesh::improve
