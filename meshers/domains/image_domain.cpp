#include "meshers/domains/image_domain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/errors.hpp"

namespace certimesh {

namespace {

// a + t(b − a), kept within [min(a,b), max(a,b)] whatever the rounding.
inline double lerp_in(double a, double b, double t) {
  const double v = a + t * (b - a);
  return std::clamp(v, std::min(a, b), std::max(a, b));
}

class ImageCutFunction final : public CutFunction {
 public:
  ImageCutFunction(const VolumeImage& im, std::optional<double> iso, std::optional<int64_t> label, bool invert, std::string name)
      : spacing_(im.spacing), origin_(im.origin) {
    for (int a = 0; a < 3; ++a) n_[a] = im.dims[size_t(a)];
    for (int a = 0; a < 3; ++a) p_[a] = n_[a] + 2;
    describe_ = label ? fmt::format("image({}, label {}{})", name, *label, invert ? ", inverted" : "")
                      : fmt::format("image({}, iso {}{})", name, *iso, invert ? ", inverted" : "");
    g_.assign(size_t(p_[0] * p_[1] * p_[2]), 0.0);
    double gmax = 0;
    bool any_inside = false;
    for (int64_t k = 0; k < n_[2]; ++k)
      for (int64_t j = 0; j < n_[1]; ++j)
        for (int64_t i = 0; i < n_[0]; ++i) {
          const size_t v = im.index(i, j, k);
          double g = label ? (im.equals(v, *label) ? 0.5 : -0.5) : im.value(v) - *iso;
          if (invert) g = -g;
          if (!std::isfinite(g)) throw InputError(fmt::format("{}: voxel ({},{},{}) minus the iso-value is not finite", describe_, i, j, k));
          any_inside |= g > 0;
          gmax = std::max(gmax, std::abs(g));
          at(i, j, k) = g;
        }
    if (!any_inside)
      throw InputError(label ? fmt::format("{}: no voxel is inside (label {} does not occur{})", describe_, *label,
                                           invert ? " or fills the image" : "")
                             : fmt::format("{}: no voxel is inside (none {} the iso-value {})", describe_, invert ? "below" : "above", *iso));
    const double delta = label ? 0.5 : std::max(gmax * 1e-6, 1e-300);
    // Padding: the nearest border voxel's value, made negative.
    for (int64_t k = -1; k <= n_[2]; ++k)
      for (int64_t j = -1; j <= n_[1]; ++j)
        for (int64_t i = -1; i <= n_[0]; ++i) {
          if (i >= 0 && i < n_[0] && j >= 0 && j < n_[1] && k >= 0 && k < n_[2]) continue;
          const double g = at(std::clamp<int64_t>(i, 0, n_[0] - 1), std::clamp<int64_t>(j, 0, n_[1] - 1), std::clamp<int64_t>(k, 0, n_[2] - 1));
          at(i, j, k) = std::min(g, -delta);
        }
    // Lipschitz constant from neighbour differences.
    double d[3] = {0, 0, 0};
    for (int64_t k = -1; k <= n_[2]; ++k)
      for (int64_t j = -1; j <= n_[1]; ++j)
        for (int64_t i = -1; i <= n_[0]; ++i) {
          const double g = at(i, j, k);
          if (i < n_[0]) d[0] = std::max(d[0], std::abs(at(i + 1, j, k) - g));
          if (j < n_[1]) d[1] = std::max(d[1], std::abs(at(i, j + 1, k) - g));
          if (k < n_[2]) d[2] = std::max(d[2], std::abs(at(i, j, k + 1) - g));
        }
    double s = 0;
    for (int a = 0; a < 3; ++a) s += (d[a] / std::abs(spacing_[a])) * (d[a] / std::abs(spacing_[a]));
    lipschitz_ = std::sqrt(s) * (1 + 1e-9);
    build_blocks();
    find_seeds(im);
  }

  double value(const Vec3d& p) const override {
    int64_t i0[3];
    double t[3];
    for (int a = 0; a < 3; ++a) {
      double u = (p[a] - origin_[a]) / spacing_[a];
      if (!(u == u)) u = -1;  // NaN: treat as outside
      u = std::clamp(u, -1.0, double(n_[a]));
      double f = std::floor(u);
      if (f > double(n_[a] - 1)) f = double(n_[a] - 1);
      i0[a] = int64_t(f);
      t[a] = u - f;
    }
    const size_t b = idx(i0[0], i0[1], i0[2]);
    const size_t sx = 1, sy = size_t(p_[0]), sz = size_t(p_[0] * p_[1]);
    const double* g = g_.data();
    const double c00 = lerp_in(g[b], g[b + sx], t[0]);
    const double c10 = lerp_in(g[b + sy], g[b + sy + sx], t[0]);
    const double c01 = lerp_in(g[b + sz], g[b + sz + sx], t[0]);
    const double c11 = lerp_in(g[b + sz + sy], g[b + sz + sy + sx], t[0]);
    return lerp_in(lerp_in(c00, c10, t[1]), lerp_in(c01, c11, t[1]), t[2]);
  }

  Box3 bounds() const override {
    Box3 b;
    for (int a = 0; a < 3; ++a) {
      const double e0 = origin_[a] - spacing_[a], e1 = origin_[a] + spacing_[a] * double(n_[a]);
      const double lo = std::min(e0, e1), hi = std::max(e0, e1), pad = 1e-9 * (hi - lo);
      b.lo[a] = lo - pad;
      b.hi[a] = hi + pad;
    }
    return b;
  }

  std::vector<Vec3d> seeds() const override { return seeds_; }

  std::optional<Enclosure> range(const Box3& box) const override {
    int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      double u0 = (box.lo[a] - origin_[a]) / spacing_[a], u1 = (box.hi[a] - origin_[a]) / spacing_[a];
      if (!(u0 == u0) || !(u1 == u1)) return std::nullopt;
      if (u0 > u1) std::swap(u0, u1);
      // One voxel of slack each side covers the rounding of u; clamp as value() does.
      // value() interpolates a cell [i0, i0 + 1] with i0 ≤ n − 1, even at the last layer.
      lo[a] = int64_t(std::clamp(std::floor(u0) - 1, -1.0, double(n_[a] - 1)));
      hi[a] = int64_t(std::clamp(std::floor(u1) + 2, -1.0, double(n_[a])));
    }
    double mn = INFINITY, mx = -INFINITY;
    const int64_t cells = (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
    if (cells <= 4096) {
      for (int64_t k = lo[2]; k <= hi[2]; ++k)
        for (int64_t j = lo[1]; j <= hi[1]; ++j)
          for (int64_t i = lo[0]; i <= hi[0]; ++i) {
            const double g = g_[idx(i, j, k)];
            mn = std::min(mn, g);
            mx = std::max(mx, g);
          }
    } else {
      // Blocks covering the range (a superset: still an enclosure).
      int64_t b0[3], b1[3];
      for (int a = 0; a < 3; ++a) {
        b0[a] = (lo[a] + 1) / kBlock;
        b1[a] = (hi[a] + 1) / kBlock;
      }
      for (int64_t k = b0[2]; k <= b1[2]; ++k)
        for (int64_t j = b0[1]; j <= b1[1]; ++j)
          for (int64_t i = b0[0]; i <= b1[0]; ++i) {
            const size_t b = size_t(i + nb_[0] * (j + nb_[1] * k));
            mn = std::min(mn, block_min_[b]);
            mx = std::max(mx, block_max_[b]);
          }
    }
    return Enclosure::widen(mn, mx);
  }

  double lipschitz() const override { return lipschitz_; }
  std::string describe() const override { return describe_; }

 private:
  static constexpr int64_t kBlock = 8;

  size_t idx(int64_t i, int64_t j, int64_t k) const { return size_t((i + 1) + p_[0] * ((j + 1) + p_[1] * (k + 1))); }
  double& at(int64_t i, int64_t j, int64_t k) { return g_[idx(i, j, k)]; }
  double at(int64_t i, int64_t j, int64_t k) const { return g_[idx(i, j, k)]; }

  void build_blocks() {
    for (int a = 0; a < 3; ++a) nb_[a] = (p_[a] + kBlock - 1) / kBlock;
    block_min_.assign(size_t(nb_[0] * nb_[1] * nb_[2]), INFINITY);
    block_max_.assign(block_min_.size(), -INFINITY);
    for (int64_t k = 0; k < p_[2]; ++k)
      for (int64_t j = 0; j < p_[1]; ++j)
        for (int64_t i = 0; i < p_[0]; ++i) {
          const double g = g_[size_t(i + p_[0] * (j + p_[1] * k))];
          const size_t b = size_t(i / kBlock + nb_[0] * (j / kBlock + nb_[1] * (k / kBlock)));
          block_min_[b] = std::min(block_min_[b], g);
          block_max_[b] = std::max(block_max_[b], g);
        }
  }

  void find_seeds(const VolumeImage& im) {
    std::vector<uint8_t> seen(g_.size(), 0);
    std::vector<size_t> stack;
    const int64_t off[6] = {1, -1, p_[0], -p_[0], p_[0] * p_[1], -p_[0] * p_[1]};
    for (int64_t k = 0; k < n_[2]; ++k)
      for (int64_t j = 0; j < n_[1]; ++j)
        for (int64_t i = 0; i < n_[0]; ++i) {
          const size_t s = idx(i, j, k);
          if (seen[s] || !(g_[s] > 0)) continue;
          size_t best = s;
          seen[s] = 1;
          stack.push_back(s);
          while (!stack.empty()) {
            const size_t c = stack.back();
            stack.pop_back();
            if (g_[c] > g_[best]) best = c;
            // Padding voxels are negative, so the walk never leaves the padded grid.
            for (int64_t o : off) {
              const size_t nbr = size_t(int64_t(c) + o);
              if (!seen[nbr] && g_[nbr] > 0) {
                seen[nbr] = 1;
                stack.push_back(nbr);
              }
            }
          }
          const int64_t bi = int64_t(best % size_t(p_[0])) - 1, bj = int64_t(best / size_t(p_[0]) % size_t(p_[1])) - 1,
                        bk = int64_t(best / size_t(p_[0] * p_[1])) - 1;
          seeds_.push_back(im.centre(bi, bj, bk));
        }
  }

  Vec3d spacing_, origin_;
  int64_t n_[3], p_[3], nb_[3];
  std::vector<double> g_;
  std::vector<double> block_min_, block_max_;
  std::vector<Vec3d> seeds_;
  double lipschitz_ = 0;
  std::string describe_;
};

}  // namespace

CutFunctionPtr make_image_cut_function(const VolumeImage& image, std::optional<double> iso, std::optional<int64_t> label, bool invert,
                                       const std::string& name) {
  if (iso.has_value() == label.has_value())
    throw InputError(fmt::format("{}: give exactly one of an iso-value (--iso) and a label (--label)", name));
  if (iso && !std::isfinite(*iso)) throw InputError(fmt::format("{}: the iso-value must be finite", name));
  if (image.data.size() != image.voxel_count() * scalar_size(image.type))
    throw InputError(fmt::format("{}: image data size does not match its dimensions", name));
  return std::make_shared<ImageCutFunction>(image, iso, label, invert, name);
}

CutFunctionPtr make_image_cut_function(const std::string& path, std::optional<double> iso, std::optional<int64_t> label, bool invert) {
  if (iso.has_value() == label.has_value())
    throw InputError(fmt::format("{}: give exactly one of an iso-value (--iso) and a label (--label)", path));
  return make_image_cut_function(read_volume_image(path), iso, label, invert, path);
}

}  // namespace certimesh
