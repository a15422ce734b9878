#include "wcmps/particles.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

const char* kindName(Kind kind) noexcept {
  switch (kind) {
    case Kind::Fluid: return "fluid";
    case Kind::Wall: return "wall";
    case Kind::Dummy: return "dummy";
    case Kind::InflowBuffer: return "inflow_buffer";
    case Kind::Storage: return "storage";
    case Kind::InflowFixed: return "inflow_fixed";
  }
  return "unknown";
}

void Particles::add(Kind k, const Vec2& position, const Vec2& velocity) {
  id.push_back(static_cast<std::uint32_t>(x.size()));
  x.push_back(position.x());
  y.push_back(position.y());
  u.push_back(velocity.x());
  v.push_back(velocity.y());
  p.push_back(0.0);
  n.push_back(0.0);
  kind.push_back(k);
  surface.push_back(0);
  nx.push_back(0.0f);
  ny.push_back(0.0f);
  apx.push_back(0.0f);
  apy.push_back(0.0f);
}

void Particles::reserve(std::size_t count) {
  for (auto* a : {&x, &y, &u, &v, &p, &n}) a->reserve(count);
  kind.reserve(count);
  surface.reserve(count);
  id.reserve(count);
  nx.reserve(count);
  ny.reserve(count);
  apx.reserve(count);
  apy.reserve(count);
}

std::size_t Particles::count(Kind k) const noexcept {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

double Particles::largestFluidSpeed() const noexcept {
  double largest = 0.0;
  for (std::size_t i = 0; i < size(); ++i)
    if (isFluid(i)) largest = std::max(largest, std::hypot(u[i], v[i]));
  return largest;
}

double Particles::topFluidY(double atX, double halfWidth) const noexcept {
  double top = -INFINITY;
  for (std::size_t i = 0; i < size(); ++i)
    if (kind[i] == Kind::Fluid && std::abs(x[i] - atX) < halfWidth) top = std::max(top, y[i]);
  return top;
}

std::size_t Particles::bytes() const noexcept {
  std::size_t total = 0;
  for (const auto* a : {&x, &y, &u, &v, &p, &n}) total += a->capacity() * sizeof(double);
  return total + kind.capacity() * sizeof(Kind) + surface.capacity() + id.capacity() * sizeof(std::uint32_t) +
         (nx.capacity() + ny.capacity() + apx.capacity() + apy.capacity()) * sizeof(float);
}

namespace {
template <class T>
void applyOrder(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(a.size());
  const auto n = static_cast<long>(order.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) scratch[static_cast<std::size_t>(i)] = a[order[static_cast<std::size_t>(i)]];
  a.swap(scratch);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  std::vector<double> d;
  for (auto* a : {&x, &y, &u, &v, &p, &n}) applyOrder(*a, order, d);
  std::vector<Kind> k;
  applyOrder(kind, order, k);
  std::vector<std::uint8_t> s;
  applyOrder(surface, order, s);
  std::vector<std::uint32_t> ids;
  applyOrder(id, order, ids);
  std::vector<float> f;
  applyOrder(nx, order, f);
  applyOrder(ny, order, f);
  applyOrder(apx, order, f);
  applyOrder(apy, order, f);
}

}  // namespace wcmps
