#pragma once
// A per-bond array of 3-vectors in blocks of 8 items, each block its 8 x, then its 8 y, then its
// 8 z components ("array of structures of arrays"): the bond kernel moves 4 or 8 consecutive
// bonds' vectors with whole-vector loads and stores instead of lane by lane, and the array stays
// one stream for the prefetchers (a plain structure of arrays, three streams per vector, was
// tried on the Intel Xeon and was slower: benchmarks/2026-12-17-bond-kernel-simd.md). Of double
// (the bonds' state) or float (their per-step outputs).
//
// Item k's component c is at block_index(k, c); the kernel files compute the same index from
// the raw data() (sim/bond_kernel_impl.hpp, with the block of sim/bond_kernel.hpp).
#include <cstddef>
#include <new>
#include <vector>

#include "sim/bond_kernel.hpp"
#include "sim/types.hpp"

namespace sim {

// Storage on 64-byte lines: a block's component (8 doubles, or 8 floats) then starts on a 32-byte
// boundary, as the kernel's non-temporal stores of the outputs need.
template <class T> struct LineAlignedAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  LineAlignedAllocator() = default;
  template <class U> LineAlignedAllocator(const LineAlignedAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  template <class U> bool operator==(const LineAlignedAllocator<U>&) const { return true; }
  template <class U> bool operator!=(const LineAlignedAllocator<U>&) const { return false; }
};

template <class T> class BlockedVec3Of {
 public:
  static constexpr int kBlock = kBondVectorBlock;
  static long block_index(long k, int c) { return (k / kBlock) * (3 * kBlock) + c * kBlock + k % kBlock; }

  void assign(long n, const Vec3& v) {
    n_ = n;
    d_.assign(static_cast<size_t>((n + kBlock - 1) / kBlock * 3 * kBlock), T(0));
    if (v != Vec3::Zero())
      for (long k = 0; k < n; ++k) set(k, v);
  }
  long size() const { return n_; }
  Vec3 operator[](long k) const {
    const T* b = d_.data() + block_index(k, 0);
    return {double(b[0]), double(b[kBlock]), double(b[2 * kBlock])};
  }
  void set(long k, const Vec3& v) {
    T* b = d_.data() + block_index(k, 0);
    b[0] = static_cast<T>(v.x());
    b[kBlock] = static_cast<T>(v.y());
    b[2 * kBlock] = static_cast<T>(v.z());
  }
  void set_zero(long k) { set(k, Vec3::Zero()); }
  // Adds item k to `to` (the per-particle gather), without building a temporary.
  void add_to(long k, Vec3& to) const {
    const T* b = d_.data() + block_index(k, 0);
    to.x() += double(b[0]);
    to.y() += double(b[kBlock]);
    to.z() += double(b[2 * kBlock]);
  }
  void subtract_from(long k, Vec3& to) const {
    const T* b = d_.data() + block_index(k, 0);
    to.x() -= double(b[0]);
    to.y() -= double(b[kBlock]);
    to.z() -= double(b[2 * kBlock]);
  }
  T* data() { return d_.data(); }
  const T* data() const { return d_.data(); }

 private:
  std::vector<T, LineAlignedAllocator<T>> d_;  // padded to whole blocks (the padding stays zero)
  long n_ = 0;
};

// The bonds' state (the stored forces, moments and normal), which each step updates by
// increments: double.
using BlockedVec3 = BlockedVec3Of<double>;
// The bonds' per-step outputs, written by the kernel and read once by the gather: single
// precision (sim/bonds.hpp, BondState).
using BlockedVec3f = BlockedVec3Of<float>;

}  // namespace sim
