#include "wcmps/particle_frame.hpp"

namespace wcmps {

void ParticleFrame::assign(const Particles& ps) {
  std::size_t count = 0;
  for (const Kind k : ps.kind) count += k != Kind::Storage;
  for (auto* a : {&x, &y}) a->resize(count);
  for (auto* a : {&u, &v, &p, &n}) a->resize(count);
  kind.resize(count);
  surface.resize(count);
  id.resize(count);
  std::size_t k = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] == Kind::Storage) continue;
    x[k] = ps.x[i];
    y[k] = ps.y[i];
    u[k] = static_cast<float>(ps.u[i]);
    v[k] = static_cast<float>(ps.v[i]);
    p[k] = static_cast<float>(ps.p[i]);
    n[k] = static_cast<float>(ps.n[i]);
    kind[k] = ps.kind[i];
    surface[k] = ps.surface[i];
    id[k] = ps.id[i];
    ++k;
  }
}

std::size_t ParticleFrame::bytes() const noexcept {
  return (x.capacity() + y.capacity()) * sizeof(double) +
         (u.capacity() + v.capacity() + p.capacity() + n.capacity()) * sizeof(float) + kind.capacity() * sizeof(Kind) +
         surface.capacity() + id.capacity() * sizeof(std::uint32_t);
}

ParticleFrame frameOf(const Particles& ps) {
  ParticleFrame frame;
  frame.assign(ps);
  return frame;
}

}  // namespace wcmps
