// MpfrNum: one mpfr_t with value semantics and small-buffer storage.
//
// Up to kInlineBits of precision the significand lives inside the object (MPFR's
// "custom interface"), so creating temporaries in expression-heavy code (the tetrahedron
// measures) does not call malloc. Larger precisions use mpfr_init2/mpfr_clear.
// Copying copies the value at the source's precision (exactly); assignment takes the
// source's precision. A moved-from MpfrNum is a valid zero.
//
// The object never changes its own precision except through assignment, and it is never
// passed to mpfr_set_prec / mpfr_clear by its users (forbidden for custom-storage values).
#pragma once

#include <mpfr.h>

#include <cstring>
#include <utility>

namespace certimesh::verifier::interval_detail {

class MpfrNum {
 public:
  static constexpr mpfr_prec_t kInlineBits = 256;
  static constexpr int kInlineLimbs = static_cast<int>((kInlineBits + GMP_NUMB_BITS - 1) / GMP_NUMB_BITS);

  explicit MpfrNum(mpfr_prec_t prec) { init(prec); }
  MpfrNum(const MpfrNum& o) {
    init(o.prec());
    mpfr_set(v_, o.v_, MPFR_RNDN);  // same precision: exact
  }
  MpfrNum(MpfrNum&& o) noexcept { steal(o); }
  MpfrNum& operator=(const MpfrNum& o) {
    if (this != &o) {
      if (prec() != o.prec()) {
        release();
        init(o.prec());
      }
      mpfr_set(v_, o.v_, MPFR_RNDN);
    }
    return *this;
  }
  MpfrNum& operator=(MpfrNum&& o) noexcept {
    if (this != &o) {
      if (heap_ || o.heap_) {
        release();
        steal(o);
      } else {
        *this = static_cast<const MpfrNum&>(o);
      }
    }
    return *this;
  }
  ~MpfrNum() { release(); }

  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  mpfr_prec_t prec() const { return mpfr_get_prec(v_); }

 private:
  void init(mpfr_prec_t prec) {
    if (prec <= kInlineBits) {
      mpfr_custom_init(buf_, prec);
      mpfr_custom_init_set(v_, MPFR_ZERO_KIND, 0, prec, buf_);
      heap_ = false;
    } else {
      mpfr_init2(v_, prec);
      mpfr_set_zero(v_, 1);
      heap_ = true;
    }
  }
  void release() {
    if (heap_) mpfr_clear(v_);
    heap_ = false;
  }
  // Precondition: *this holds no resources.
  void steal(MpfrNum& o) noexcept {
    if (o.heap_) {
      std::memcpy(static_cast<void*>(v_), static_cast<const void*>(o.v_), sizeof(v_));
      heap_ = true;
      o.heap_ = false;
      o.init(53);
    } else {
      init(o.prec());
      mpfr_set(v_, o.v_, MPFR_RNDN);
    }
  }

  mpfr_t v_;
  mp_limb_t buf_[kInlineLimbs];
  bool heap_ = false;
};

}  // namespace certimesh::verifier::interval_detail
