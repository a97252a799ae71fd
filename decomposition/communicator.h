#pragma once
// The communication sid's parts need, without MPI in sight: reductions over arrays (sum, min, max, and an
// exact fixed-point sum whose bits do not depend on the rank count), any-rank flags, and gathers to rank 0.
// SerialCommunicator is the one-rank implementation; decomposition/mpi_communicator.h the MPI one. Sensor
// reducers and every global decision go through this interface.
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <vector>

namespace sid {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // In-place element-wise reductions over all ranks; every rank gets the result.
  virtual void sum(std::span<double> v) = 0;
  virtual void sum(std::span<std::int64_t> v) = 0;
  virtual void min(std::span<double> v) = 0;
  virtual void max(std::span<double> v) = 0;
  // Every rank's bytes concatenated in rank order, on rank 0 (the other ranks get nothing back).
  virtual std::vector<char> gather_bytes(std::span<const char> mine) = 0;

  // Scalars.
  double max_all(double v) {
    max(std::span<double>(&v, 1));
    return v;
  }
  double min_all(double v) {
    min(std::span<double>(&v, 1));
    return v;
  }
  double sum_all_double(double v) {
    sum(std::span<double>(&v, 1));
    return v;
  }
  std::int64_t sum_all(std::int64_t v) {
    sum(std::span<std::int64_t>(&v, 1));
    return v;
  }
  // True on every rank when any rank's flag is set.
  bool any(bool flag) { return max_all(flag ? 1.0 : 0.0) > 0.0; }

  // Exact sum: each value becomes a whole number of `quantum` (rounded), the integers are summed, the result
  // is converted back. Integer addition is associative, so the bits are the same on any rank count and in
  // any order; the price is a resolution of `quantum`. Throws if a value does not fit in 2^62 quanta.
  void exact_sum(std::span<double> v, double quantum) {
    std::vector<std::int64_t> q(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) {
      const double n = v[k] / quantum;
      if (!(n > -4.6e18 && n < 4.6e18))
        throw std::overflow_error("exact_sum: value out of fixed-point range");
      q[k] = static_cast<std::int64_t>(n < 0 ? n - 0.5 : n + 0.5);
    }
    sum(std::span<std::int64_t>(q));
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<double>(q[k]) * quantum;
  }
  // Every rank's items concatenated in rank order, on rank 0 (trivially copyable T).
  template <class T>
  std::vector<T> gather(const std::vector<T>& mine) {
    const std::vector<char> b = gather_bytes(
        std::span<const char>(reinterpret_cast<const char*>(mine.data()), mine.size() * sizeof(T)));
    std::vector<T> all(b.size() / sizeof(T));
    if (!b.empty()) std::memcpy(static_cast<void*>(all.data()), b.data(), b.size());
    return all;
  }
};

// One rank: every reduction is the identity, a gather returns this rank's data.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void sum(std::span<double>) override {}
  void sum(std::span<std::int64_t>) override {}
  void min(std::span<double>) override {}
  void max(std::span<double>) override {}
  std::vector<char> gather_bytes(std::span<const char> mine) override { return {mine.begin(), mine.end()}; }
};

}  // namespace sid
