#pragma once
// Box spaces: a shape and per-element bounds, as in Gym's Box.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/span.hpp"

namespace lwrl {

struct Box {
  std::vector<int64_t> shape;
  std::vector<float> low, high;  // one bound per element (size() entries)

  // Bounds given once for every element.
  static Box uniform(std::vector<int64_t> shape, float low, float high);
  static Box unbounded(std::vector<int64_t> shape);

  std::size_t size() const;
  bool contains(span<const float> x) const;
  // Clips x into the bounds in place; returns the number of clipped elements.
  std::size_t clip(span<float> x) const;
  // Throws InputError naming `what` and the index when x holds a NaN or has the wrong size.
  void check_finite(span<const float> x, const std::string& what) const;
  std::string describe() const;  // e.g. "Box(167x3)"
};

}  // namespace lwrl
