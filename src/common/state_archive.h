// A byte archive for checkpoints: each stateful block writes its state into a
// StateWriter and reads it back from a StateReader in the same order. Values are
// copied bit for bit (a restored run continues with exactly the same numbers); the
// reader checks every length and every bool's byte and throws StateError rather than read
// past the end, so a truncated or foreign buffer is refused, never half-applied silently.
// Each block's reader checks the indices and counts it restores (GetIndex) and reads a
// vector whose size the block fixes with GetVectorOfSize, so that a refused buffer leaves
// the block's sizes as they were.
// The format is this machine's byte order: a checkpoint moves between runs of the same
// build, not between architectures (the checkpoint header records the build).
#pragma once

#include <cstdint>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "common/types.h"

namespace heavesim {

class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  /// Room for `bytes` more without reallocating (a writer that knows its size).
  void Reserve(std::size_t bytes) { bytes_.reserve(bytes_.size() + bytes); }
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "Put copies bits: give it plain values");
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  // Eigen's fixed-size types are plain data but not trivially copyable by the trait
  template <typename S, int R, int C, int O, int MR, int MC>
  void Put(const Eigen::Matrix<S, R, C, O, MR, MC>& m) {
    static_assert(R > 0 && C > 0, "fixed-size only: PutMatrix writes a dynamic one with its size");
    for (int i = 0; i < R * C; ++i) Put(m.data()[i]);
  }
  void Put(const Quat& q) { Put(q.coeffs()); }
  void Put(const Pose& p) {
    Put(p.position_m);
    Put(p.orientation);
  }
  void Put(const Twist& t) {
    Put(t.linear_mps);
    Put(t.angular_rad_s);
  }
  void Put(const Wrench& w) {
    Put(w.force_N);
    Put(w.moment_Nm);
  }
  template <typename T>
  void PutVector(const std::vector<T>& v) {
    Put<std::uint64_t>(v.size());
    for (const T& x : v) Put(x);
  }
  template <typename A, typename B>
  void PutDeque(const std::deque<std::pair<A, B>>& d) {
    Put<std::uint64_t>(d.size());
    for (const auto& [a, b] : d) {
      Put(a);
      Put(b);
    }
  }
  void PutString(const std::string& s) {
    Put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void PutBytes(const std::vector<std::uint8_t>& b) {
    Put<std::uint64_t>(b.size());
    bytes_.insert(bytes_.end(), b.begin(), b.end());
  }
  template <typename Derived>
  void PutMatrix(const Eigen::PlainObjectBase<Derived>& m) {
    Put<std::int64_t>(m.rows());
    Put<std::int64_t>(m.cols());
    for (Eigen::Index i = 0; i < m.size(); ++i) Put(m.data()[i]);
  }
  /// A section tag: the reader checks it, so a block reading out of step is caught.
  void Tag(std::uint32_t tag) { Put(tag); }

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class StateReader {
 public:
  StateReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  explicit StateReader(const std::vector<std::uint8_t>& b) : StateReader(b.data(), b.size()) {}

  template <typename T>
  T Get() {
    static_assert(std::is_trivially_copyable_v<T>, "Get copies bits: ask for plain values");
    Need(sizeof(T));
    // a bool's byte must be 0 or 1: any other is undefined behaviour once it is read as a bool
    if constexpr (std::is_same_v<T, bool>)
      if (data_[at_] > 1) throw StateError("checkpoint state: a flag of value " + std::to_string(data_[at_]));
    T value;
    std::memcpy(&value, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <typename T>
  void Get(T& value) {
    value = Get<T>();
  }
  template <typename S, int R, int C, int O, int MR, int MC>
  void Get(Eigen::Matrix<S, R, C, O, MR, MC>& m) {
    for (int i = 0; i < R * C; ++i) Get(m.data()[i]);
  }
  void Get(Quat& q) { Get(q.coeffs()); }
  void Get(Pose& p) {
    Get(p.position_m);
    Get(p.orientation);
  }
  void Get(Twist& t) {
    Get(t.linear_mps);
    Get(t.angular_rad_s);
  }
  void Get(Wrench& w) {
    Get(w.force_N);
    Get(w.moment_Nm);
  }
  template <typename T>
  void GetVector(std::vector<T>& v) {
    const std::uint64_t n = Count(sizeof(T));
    v.resize(n);
    for (auto& x : v) Get(x);
  }
  /// A vector that must have the size `v` already has: read aside, then moved in.
  template <typename T>
  void GetVectorOfSize(std::vector<T>& v, const char* what) {
    std::vector<T> read;
    GetVector(read);
    if (read.size() != v.size())
      throw StateError(std::string("checkpoint state: ") + what + " of " + std::to_string(read.size()) + " values where the model has " +
                       std::to_string(v.size()));
    v = std::move(read);
  }
  /// An integer in [lo, hi], named in the error.
  template <typename T>
  T GetIndex(T lo, T hi, const char* what) {
    static_assert(std::is_integral_v<T>);
    const T v = Get<T>();
    if (v < lo || v > hi)
      throw StateError(std::string("checkpoint state: ") + what + " is " + std::to_string(v) + ", outside " + std::to_string(lo) +
                       ".." + std::to_string(hi));
    return v;
  }
  template <typename A, typename B>
  void GetDeque(std::deque<std::pair<A, B>>& d) {
    const std::uint64_t n = Count(sizeof(A) + sizeof(B));
    d.clear();
    for (std::uint64_t i = 0; i < n; ++i) {
      A a = Get<A>();
      B b = Get<B>();
      d.emplace_back(a, b);
    }
  }
  std::string GetString() {
    const std::uint64_t n = Count(1);
    std::string s(reinterpret_cast<const char*>(data_ + at_), n);
    at_ += n;
    return s;
  }
  std::vector<std::uint8_t> GetBytes() {
    const std::uint64_t n = Count(1);
    std::vector<std::uint8_t> b(data_ + at_, data_ + at_ + n);
    at_ += n;
    return b;
  }
  /// Reads a matrix of the size it already has (state restores into a set-up block).
  template <typename Derived>
  void GetMatrix(Eigen::PlainObjectBase<Derived>& m) {
    const auto rows = Get<std::int64_t>(), cols = Get<std::int64_t>();
    if (rows != m.rows() || cols != m.cols())
      throw StateError("checkpoint state: matrix of " + std::to_string(rows) + "x" + std::to_string(cols) +
                       " where the model has " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()));
    for (Eigen::Index i = 0; i < m.size(); ++i) Get(m.data()[i]);
  }
  void ExpectTag(std::uint32_t tag, const char* what) {
    if (Get<std::uint32_t>() != tag) throw StateError(std::string("checkpoint state out of step at ") + what);
  }
  bool AtEnd() const { return at_ == size_; }
  std::size_t remaining() const { return size_ - at_; }

 private:
  void Need(std::size_t n) const {
    if (n > size_ - at_) throw StateError("checkpoint state ends early (truncated?)");
  }
  std::uint64_t Count(std::size_t element_bytes) {
    const auto n = Get<std::uint64_t>();
    if (element_bytes > 0 && n > (size_ - at_) / element_bytes) throw StateError("checkpoint state ends early (truncated?)");
    return n;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace heavesim
