#include "kernel_interpolator.hpp"

#include "wcmps/kernel.hpp"

#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticPointLocator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mpsvof {

namespace {

vtkSmartPointer<vtkStaticPointLocator> buildLocator(const std::vector<Point2>& pts) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) points->SetPoint(static_cast<vtkIdType>(i), pts[i].x, pts[i].y, 0.0);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  auto locator = vtkSmartPointer<vtkStaticPointLocator>::New();
  locator->SetDataSet(data);  // the locator holds a reference to the data set
  locator->BuildLocator();
  return locator;
}

}  // namespace

double latticeNumberDensity(double reOverSpacing) {
  // 32 x 32 positions in the unit cell: the mean converges to ∫W dA far below
  // the 1e-3 that matters for a 0.5 crossing.
  constexpr int kSub = 32;
  const int reach = static_cast<int>(std::ceil(reOverSpacing)) + 1;
  double sum = 0.0;
  for (int a = 0; a < kSub; ++a)
    for (int b = 0; b < kSub; ++b) {
      const double ox = (a + 0.5) / kSub, oy = (b + 0.5) / kSub;
      for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j) sum += wcmps::kernelWeight(std::hypot(i - ox, j - oy), reOverSpacing);
    }
  return sum / (kSub * kSub);
}

double medianNearestNeighbourDistance(const ParticleSet& set) {
  std::vector<Point2> water;
  for (std::size_t i = 0; i < set.size(); ++i)
    if (isWater(set.kind[i])) water.push_back(set.position[i]);
  if (water.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  const auto locator = buildLocator(water);
  // A few thousand particles fix the median well; all of them would cost time for nothing.
  const std::size_t stride = std::max<std::size_t>(1, water.size() / 5000);
  vtkNew<vtkIdList> ids;
  std::vector<double> d;
  for (std::size_t i = 0; i < water.size(); i += stride) {
    const double x[3] = {water[i].x, water[i].y, 0.0};
    locator->FindClosestNPoints(2, x, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      const auto j = static_cast<std::size_t>(ids->GetId(k));
      if (j != i) {
        d.push_back(distance(water[i], water[j]));
        break;
      }
    }
  }
  if (d.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

KernelInterpolator::KernelInterpolator(const ParticleSet& set, double spacing, double reOverSpacing)
    : set_(set), re_(spacing * reOverSpacing), n0_(latticeNumberDensity(reOverSpacing)) {
  if (!(spacing > 0.0)) throw std::invalid_argument("KernelInterpolator: spacing must be > 0");
  lo_[0] = lo_[1] = std::numeric_limits<double>::infinity();
  hi_[0] = hi_[1] = -std::numeric_limits<double>::infinity();
  for (const auto& p : set.position) {
    lo_[0] = std::min(lo_[0], p.x);
    lo_[1] = std::min(lo_[1], p.y);
    hi_[0] = std::max(hi_[0], p.x);
    hi_[1] = std::max(hi_[1], p.y);
  }
  locator_ = buildLocator(set.position);
}

KernelInterpolator::~KernelInterpolator() = default;

PointFields KernelInterpolator::sample(const std::vector<Point2>& points, const SampleRequest& what) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = points.size();
  PointFields f;
  f.fraction.assign(n, 0.0);
  f.u.assign(n, nan);
  f.v.assign(n, nan);
  f.p.assign(n, nan);
  f.inside.assign(n, 0);
  const bool wantVel = what.velocity && !set_.u.empty();
  const bool wantP = what.pressure && !set_.pressure.empty();
  vtkNew<vtkIdList> ids;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& x = points[i];
    // The particles' box grown by r_e, open upward: above the highest particle is
    // air, which a profile through the surface legitimately reaches.
    f.inside[i] = x.x >= lo_[0] - re_ && x.x <= hi_[0] + re_ && x.y >= lo_[1] - re_;
    const double q[3] = {x.x, x.y, 0.0};
    locator_->FindPointsWithinRadius(re_, q, ids);
    double wWater = 0.0, wSolid = 0.0, su = 0.0, sv = 0.0, wp = 0.0, sp = 0.0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      const auto j = static_cast<std::size_t>(ids->GetId(k));
      const double w = wcmps::kernelWeight(distance(x, set_.position[j]), re_);
      if (w <= 0.0) continue;
      const ParticleKind kind = set_.kind[j];
      const bool water = isWater(kind);
      if (water) {
        wWater += w;
        if (wantVel) {
          su += w * set_.u[j];
          sv += w * set_.v[j];
        }
      } else {
        wSolid += w;
      }
      if (wantP && (water || (what.pressureWithWall && kind == ParticleKind::Wall))) {
        wp += w;
        sp += w * set_.pressure[j];
      }
    }
    f.fraction[i] = std::min(1.0, wWater / std::max(n0_ - wSolid, 0.1 * n0_));
    if (wantVel && wWater > 0.0) {
      f.u[i] = su / wWater;
      f.v[i] = sv / wWater;
    }
    if (wantP && wp > 0.0) f.p[i] = sp / wp;
  }
  return f;
}

}  // namespace mpsvof
