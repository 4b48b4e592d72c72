#include "core/spaces.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace lwrl {

Box Box::uniform(std::vector<int64_t> shape, float low, float high) {
  Box b;
  b.shape = std::move(shape);
  b.low.assign(b.size(), low);
  b.high.assign(b.size(), high);
  return b;
}

Box Box::unbounded(std::vector<int64_t> shape) {
  const float inf = std::numeric_limits<float>::infinity();
  return uniform(std::move(shape), -inf, inf);
}

std::size_t Box::size() const {
  std::size_t n = 1;
  for (auto d : shape) n *= static_cast<std::size_t>(d);
  return n;
}

bool Box::contains(span<const float> x) const {
  if (x.size() != low.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!(x[i] >= low[i] && x[i] <= high[i])) return false;
  return true;
}

std::size_t Box::clip(span<float> x) const {
  std::size_t clipped = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < low[i]) { x[i] = low[i]; ++clipped; }
    else if (x[i] > high[i]) { x[i] = high[i]; ++clipped; }
  }
  return clipped;
}

void Box::check_finite(span<const float> x, const std::string& what) const {
  if (x.size() != size()) {
    std::ostringstream os;
    os << what << ": expected " << size() << " values for " << describe() << ", got " << x.size();
    throw InputError(os.str());
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isnan(x[i])) {
      std::ostringstream os;
      os << what << "[" << i << "] is NaN";
      throw InputError(os.str());
    }
}

std::string Box::describe() const {
  std::ostringstream os;
  os << "Box(";
  for (std::size_t i = 0; i < shape.size(); ++i) os << (i ? "x" : "") << shape[i];
  os << ")";
  return os.str();
}

}  // namespace lwrl
