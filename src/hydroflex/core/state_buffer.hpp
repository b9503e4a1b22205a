/// @file
/// A run's state as a flat list of doubles, for the checkpoint that ResultsWriter::set_checkpoint
/// stores with the records (`hydroflex run --resume`). Each steppable sub-model appends its
/// committed state with StateWriter and reads it back, in the same order, with StateReader; a
/// checkpoint that does not fit (another run, a damaged file) is a core::InputError on the
/// key "checkpoint", never an out-of-range read.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "hydroflex/core/constants.hpp"
#include "hydroflex/core/error.hpp"

namespace hydroflex::core {

class StateWriter {
 public:
  void put(double value) { data_.push_back(value); }
  void put_bool(bool value) { data_.push_back(value ? 1.0 : 0.0); }
  /// The length, then the values.
  void put(const VectorX& values) {
    data_.push_back(static_cast<double>(values.size()));
    data_.insert(data_.end(), values.data(), values.data() + values.size());
  }
  [[nodiscard]] std::vector<double>& data() { return data_; }
  [[nodiscard]] std::vector<double> release() { return std::move(data_); }

 private:
  std::vector<double> data_;
};

class StateReader {
 public:
  /// `file` names the checkpoint's file in errors.
  StateReader(std::span<const double> data, std::string file) : data_(data), file_(std::move(file)) {}
  [[nodiscard]] double get() {
    if (position_ >= data_.size()) fail("it ends early");
    return data_[position_++];
  }
  [[nodiscard]] bool get_bool() { return get() != 0.0; }
  /// A vector written by StateWriter::put(const VectorX&), of `expected` values (negative: any).
  [[nodiscard]] VectorX get_vector(Eigen::Index expected = -1) {
    const double length = get();
    if (!(length >= 0.0) || length != std::floor(length) ||
        length > static_cast<double>(data_.size() - position_))
      fail("a vector length does not fit");
    const auto n = static_cast<Eigen::Index>(length);
    if (expected >= 0 && n != expected)
      fail("a vector of " + std::to_string(n) + " values where the run has " + std::to_string(expected));
    VectorX v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = data_[position_++];
    return v;
  }
  /// Throws unless every value has been read.
  void finish() const {
    if (position_ != data_.size()) fail("it holds more values than the run reads");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_, 0, "checkpoint",
                     "expected the checkpoint of this run, found one that does not fit (" + what +
                         "): run without --resume to start over");
  }
  std::span<const double> data_;
  std::string file_;
  std::size_t position_ = 0;
};

}  // namespace hydroflex::core
