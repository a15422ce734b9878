#include "wcmps/physics/wall_law.hpp"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <cstdint>

namespace wcmps {

namespace {
// u+ - y+ = 0 on the log law: (1/k) ln y+ + C+ - y+, root above 1.
double crossing(double kappa, double cPlus) {
  auto f = [&](double yPlus) { return std::log(yPlus) / kappa + cPlus - yPlus; };
  std::uintmax_t iterations = 100;
  const auto [lo, hi] = boost::math::tools::toms748_solve(f, 1.0 + 1e-9, 1.0e3, boost::math::tools::eps_tolerance<double>(40), iterations);
  return 0.5 * (lo + hi);
}
}  // namespace

WallLaw::WallLaw(const WallLawSettings& settings) : settings_(settings), crossing_(crossing(settings.kappa, settings.cPlus)) {}

double WallLaw::frictionVelocity(double u, double y, double nu) const {
  if (!(u > 0.0) || !(y > 0.0)) return 0.0;
  const WallLawSettings& s = settings_;
  const double linear = std::sqrt(nu * u / y);  // u+ = y+
  if (y * linear / nu <= crossing_) return linear;
  // g(u_tau) = u/u_tau - (1/k) ln(y u_tau / nu) - C+ falls monotonically in u_tau.
  // Above the crossing the linear law's u_tau gives g > 0 (the log law's u+ is the
  // smaller), and u_tau = u (u+ = 1) gives g < 0: the root lies between.
  auto g = [&](double ut) { return u / ut - std::log(y * ut / nu) / s.kappa - s.cPlus; };
  const double lo = linear, hi = u;
  std::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(g, lo, hi, boost::math::tools::eps_tolerance<double>(45), iterations);
  return 0.5 * (a + b);
}

}  // namespace wcmps
