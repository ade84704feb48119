// Large per-cell arrays and the cost of first touching memory.
//
// On the project's virtual machines a first-touch page fault costs about
// 20 us per 4 KiB page (measured: 1.2 s to touch 200 MB), so at ten million
// cells the page faults of the plan's grids would cost more than all of its
// computation. Transparent huge pages (enabled as "madvise" there) cut that
// to about 40 ms per 200 MB, but only for memory that asks for them before
// it is touched. These helpers allocate such arrays untouched, advise them,
// and only then fill them. They are a no-op on small arrays and on systems
// without madvise.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include "climbcover/core/huge_pages.hpp"

namespace climbcover::detail {

// v = n copies of `value`, with the storage advised before it is filled.
template <class T>
void assignLarge(std::vector<T>& v, std::size_t n, const T& value) {
  std::vector<T>().swap(v);
  v.reserve(n);  // a fresh block from the allocator, not yet touched
  adviseHugePages(v.data(), n * sizeof(T));
  v.assign(n, value);
}

// v.push_back(x), growing the storage (doubling) into advised memory: for
// buffers that grow to tens of megabytes inside a search, where the copies
// and page faults of ordinary vector growth cost as much as the search.
template <class T>
[[gnu::noinline]] void growLarge(std::vector<T>& v) {
  std::vector<T> bigger;
  const std::size_t n = std::max<std::size_t>(4096, 2 * v.capacity());
  bigger.reserve(n);
  adviseHugePages(bigger.data(), n * sizeof(T));
  bigger.assign(v.begin(), v.end());
  v.swap(bigger);
}
// The growth out of line, so that the common push inlines (the open lists
// call it per node).
template <class T>
inline void pushLarge(std::vector<T>& v, const T& x) {
  if (v.size() == v.capacity()) growLarge(v);
  v.push_back(x);
}

// A zero-filled array of trivial T, advised before it is first touched:
// calloc of a large block maps fresh zero pages without writing them, so
// pages are only faulted in (as huge pages) where the array is used.
// Memory from calloc or malloc, given back with free.
template <class T>
struct FreeDeleter {
  void operator()(T* p) const { std::free(p); }
};
template <class T>
using MallocPtr = std::unique_ptr<T, FreeDeleter<T>>;

template <class T>
class LazyZeroArray {
 public:
  LazyZeroArray() = default;
  explicit LazyZeroArray(std::size_t n) : n_(n), p_(static_cast<T*>(std::calloc(n == 0 ? 1 : n, sizeof(T)))) {
    if (!p_) throw std::bad_alloc();
    adviseHugePages(p_.get(), n * sizeof(T));
  }
  T& operator[](std::size_t k) { return p_.get()[k]; }
  const T& operator[](std::size_t k) const { return p_.get()[k]; }
  std::size_t size() const { return n_; }

 private:
  std::size_t n_ = 0;
  MallocPtr<T> p_;
};

// An array of trivial T left uninitialised, advised before it is first
// touched: for a per-cell record that its user writes in full in one pass,
// where a value fill first would write the whole array twice.
template <class T>
class LargeArray {
 public:
  LargeArray() = default;
  explicit LargeArray(std::size_t n) : n_(n), p_(static_cast<T*>(std::malloc(n == 0 ? 1 : n * sizeof(T)))) {
    static_assert(std::is_trivially_copyable<T>::value && std::is_trivially_destructible<T>::value,
                  "LargeArray holds trivial records only");
    if (!p_) throw std::bad_alloc();
    adviseHugePages(p_.get(), n * sizeof(T));
  }
  T& operator[](std::size_t k) { return p_.get()[k]; }
  const T& operator[](std::size_t k) const { return p_.get()[k]; }
  T* data() { return p_.get(); }
  std::size_t size() const { return n_; }

 private:
  std::size_t n_ = 0;
  MallocPtr<T> p_;
};

}  // namespace climbcover::detail
