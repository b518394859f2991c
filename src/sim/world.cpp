#include "rover_turn_assist/sim/world.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::sim
{
namespace
{
constexpr double INF = std::numeric_limits<double>::infinity();
constexpr double EPS = 1e-12;

struct Plane
{
  Eigen::Vector3d n;  // outward unit normal; inside: n . p <= d
  double d;
};

// A convex solid as an intersection of half-spaces (boxes and ramps).
struct Polytope
{
  std::vector<Plane> planes;
};

// Plane given in a frame rotated by yaw about z and translated to (cx, cy, 0), moved to the world.
Plane toWorld(const Eigen::Vector3d& n_local, double d_local, double yaw, double cx, double cy)
{
  const double norm = n_local.norm();
  const Eigen::Vector3d n = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * (n_local / norm);
  return Plane{n, d_local / norm + n.dot(Eigen::Vector3d(cx, cy, 0.0))};
}

Polytope boxPolytope(const BoxSpec& b)
{
  Polytope p;
  const double hx = 0.5 * b.size_x_m, hy = 0.5 * b.size_y_m;
  p.planes.push_back(toWorld({1, 0, 0}, hx, b.yaw_rad, b.center_x_m, b.center_y_m));
  p.planes.push_back(toWorld({-1, 0, 0}, hx, b.yaw_rad, b.center_x_m, b.center_y_m));
  p.planes.push_back(toWorld({0, 1, 0}, hy, b.yaw_rad, b.center_x_m, b.center_y_m));
  p.planes.push_back(toWorld({0, -1, 0}, hy, b.yaw_rad, b.center_x_m, b.center_y_m));
  p.planes.push_back(toWorld({0, 0, 1}, b.z_base_m + b.size_z_m, b.yaw_rad, b.center_x_m, b.center_y_m));
  p.planes.push_back(toWorld({0, 0, -1}, -b.z_base_m, b.yaw_rad, b.center_x_m, b.center_y_m));
  return p;
}

Polytope rampPolytope(const RampSpec& r)
{
  Polytope p;
  const double hx = 0.5 * r.length_m, hy = 0.5 * r.width_m;
  p.planes.push_back(toWorld({1, 0, 0}, hx, r.yaw_rad, r.center_x_m, r.center_y_m));
  p.planes.push_back(toWorld({-1, 0, 0}, hx, r.yaw_rad, r.center_x_m, r.center_y_m));
  p.planes.push_back(toWorld({0, 1, 0}, hy, r.yaw_rad, r.center_x_m, r.center_y_m));
  p.planes.push_back(toWorld({0, -1, 0}, hy, r.yaw_rad, r.center_x_m, r.center_y_m));
  p.planes.push_back(toWorld({0, 0, -1}, -r.z_base_m, r.yaw_rad, r.center_x_m, r.center_y_m));
  // top: z <= z_base + h * (x + L/2) / L  <=>  -h/L x + z <= z_base + h/2
  const double slope = r.height_m / r.length_m;
  p.planes.push_back(toWorld({-slope, 0, 1}, r.z_base_m + 0.5 * r.height_m, r.yaw_rad, r.center_x_m, r.center_y_m));
  return p;
}

// Cyrus-Beck clipping. @return entry distance (>= 0) or INF; normal = the entry face's normal.
double hitPolytope(const Polytope& p, const Eigen::Vector3d& o, const Eigen::Vector3d& dir, Eigen::Vector3d& normal)
{
  double t_in = -INF, t_out = INF;
  Eigen::Vector3d n_in = Eigen::Vector3d::UnitZ();
  for (const auto& pl : p.planes)
  {
    const double denom = pl.n.dot(dir);
    const double dist = pl.d - pl.n.dot(o);
    if (std::abs(denom) < EPS)
    {
      if (dist < 0.0)
        return INF;
      continue;
    }
    const double t = dist / denom;
    if (denom < 0.0)
    {
      if (t > t_in)
      {
        t_in = t;
        n_in = pl.n;
      }
    }
    else
      t_out = std::min(t_out, t);
  }
  if (t_in > t_out || t_out < 0.0)
    return INF;
  normal = n_in;
  // A ray starting inside the solid sees it at once (the sensor is buried in it).
  return std::max(t_in, 0.0);
}

double hitCylinder(const CylinderSpec& c, const Eigen::Vector3d& o, const Eigen::Vector3d& dir, Eigen::Vector3d& normal)
{
  double t_in = -INF, t_out = INF;
  Eigen::Vector3d n_in = Eigen::Vector3d::UnitZ();
  // lateral surface
  const double ox = o.x() - c.center_x_m, oy = o.y() - c.center_y_m;
  const double a = dir.x() * dir.x() + dir.y() * dir.y();
  const double b = 2.0 * (ox * dir.x() + oy * dir.y());
  const double cc = ox * ox + oy * oy - c.radius_m * c.radius_m;
  if (a < EPS)
  {
    if (cc > 0.0)
      return INF;
  }
  else
  {
    const double disc = b * b - 4.0 * a * cc;
    if (disc < 0.0)
      return INF;
    const double s = std::sqrt(disc);
    t_in = (-b - s) / (2.0 * a);
    t_out = (-b + s) / (2.0 * a);
    n_in = Eigen::Vector3d(ox + t_in * dir.x(), oy + t_in * dir.y(), 0.0).normalized();
  }
  // caps
  const double z0 = c.z_base_m, z1 = c.z_base_m + c.height_m;
  if (std::abs(dir.z()) < EPS)
  {
    if (o.z() < z0 || o.z() > z1)
      return INF;
  }
  else
  {
    double ta = (z0 - o.z()) / dir.z(), tb = (z1 - o.z()) / dir.z();
    const Eigen::Vector3d n_cap(0.0, 0.0, dir.z() > 0.0 ? -1.0 : 1.0);
    if (ta > tb)
      std::swap(ta, tb);
    if (ta > t_in)
    {
      t_in = ta;
      n_in = n_cap;
    }
    t_out = std::min(t_out, tb);
  }
  if (t_in > t_out || t_out < 0.0)
    return INF;
  normal = n_in;
  return std::max(t_in, 0.0);
}

// Oriented rectangle in the plane: centre, unit axes, half extents.
struct Rect
{
  Eigen::Vector2d c, ax, ay;
  double hx, hy;
};

bool rectsOverlap(const Rect& a, const Rect& b)
{
  // Separating axis theorem on the four face normals.
  for (const Eigen::Vector2d& axis : {a.ax, a.ay, b.ax, b.ay})
  {
    const double ra = a.hx * std::abs(a.ax.dot(axis)) + a.hy * std::abs(a.ay.dot(axis));
    const double rb = b.hx * std::abs(b.ax.dot(axis)) + b.hy * std::abs(b.ay.dot(axis));
    if (std::abs((b.c - a.c).dot(axis)) >= ra + rb)
      return false;
  }
  return true;
}

bool rectCircleOverlap(const Rect& r, const Eigen::Vector2d& centre, double radius)
{
  const Eigen::Vector2d d = centre - r.c;
  const double lx = std::clamp(d.dot(r.ax), -r.hx, r.hx);
  const double ly = std::clamp(d.dot(r.ay), -r.hy, r.hy);
  return (d - lx * r.ax - ly * r.ay).norm() < radius;
}

Rect rectFromYaw(double cx, double cy, double hx, double hy, double yaw)
{
  return Rect{{cx, cy}, {std::cos(yaw), std::sin(yaw)}, {-std::sin(yaw), std::cos(yaw)}, hx, hy};
}
}  // namespace

struct World::Impl
{
  Scene scene;
  common::VehicleGeometry geometry;
  cv::Mat heights;  // CV_64F, metres, row 0 = highest y
  double max_ground_m = 0.0;
  std::vector<Polytope> box_solids;
  std::vector<Polytope> ramp_solids;
  std::vector<Rect> box_rects;

  double pixel(int col, int row) const
  {
    col = std::clamp(col, 0, heights.cols - 1);
    row = std::clamp(row, 0, heights.rows - 1);
    return heights.at<double>(row, col);
  }

  double ground(double x, double y) const
  {
    const GroundSpec& g = scene.ground;
    if (g.type == GroundSpec::Type::Flat)
      return g.z_m;
    // Continuous pixel coordinates of the pixel centres; rows count down from the top (highest y).
    const double fc = (x - g.origin_x_m) / g.resolution_m - 0.5;
    const double fr = (heights.rows - 0.5) - (y - g.origin_y_m) / g.resolution_m;
    if (std::isnan(fc) || std::isnan(fr))
      return std::numeric_limits<double>::quiet_NaN();  // a NaN pose: no pixel, and no UB in the casts below
    const double c0 = std::floor(fc), r0 = std::floor(fr);
    const double u = fc - c0, v = fr - r0;
    // Clamp before converting: a point far outside must not overflow int.
    const int ci = static_cast<int>(std::clamp(c0, -1.0, static_cast<double>(heights.cols)));
    const int ri = static_cast<int>(std::clamp(r0, -1.0, static_cast<double>(heights.rows)));
    return (1 - u) * (1 - v) * pixel(ci, ri) + u * (1 - v) * pixel(ci + 1, ri) + (1 - u) * v * pixel(ci, ri + 1) +
           u * v * pixel(ci + 1, ri + 1);
  }

  double rampTop(const RampSpec& r, double x, double y) const
  {
    const double dx = x - r.center_x_m, dy = y - r.center_y_m;
    const double c = std::cos(r.yaw_rad), s = std::sin(r.yaw_rad);
    const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
    if (std::abs(lx) > 0.5 * r.length_m || std::abs(ly) > 0.5 * r.width_m)
      return -INF;
    return r.z_base_m + r.height_m * (lx + 0.5 * r.length_m) / r.length_m;
  }

  double support(double x, double y) const
  {
    double h = ground(x, y);
    for (const auto& r : scene.ramps)
      h = std::max(h, rampTop(r, x, y));
    return h;
  }

  double castGround(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double max_range,
                    Eigen::Vector3d& normal) const
  {
    const GroundSpec& g = scene.ground;
    if (g.type == GroundSpec::Type::Flat)
    {
      if (o.z() < g.z_m)
      {
        normal = Eigen::Vector3d::UnitZ();
        return 0.0;
      }
      if (dir.z() >= -EPS)
        return INF;
      normal = Eigen::Vector3d::UnitZ();
      const double t = (g.z_m - o.z()) / dir.z();
      return t <= max_range ? t : INF;
    }
    // Heightmap: march from where the ray drops below the highest ground point, then bisect.
    double t0 = 0.0;
    if (o.z() > max_ground_m)
    {
      if (dir.z() >= -EPS)
        return INF;
      t0 = (max_ground_m - o.z()) / dir.z();
    }
    if (t0 > max_range)
      return INF;
    auto above = [&](double t) {
      const Eigen::Vector3d p = o + t * dir;
      return p.z() - ground(p.x(), p.y());
    };
    // Half a pixel, but never coarser than 5 cm so that a large-pixel map is still sampled finely.
    const double step = std::clamp(0.5 * g.resolution_m, 0.0005, 0.05);
    double prev_t = t0;
    if (t0 == 0.0 && above(0.0) <= 0.0)
    {
      // The sensor is below the ground surface: it sees the ground at once.
      normal = Eigen::Vector3d::UnitZ();
      return 0.0;
    }
    for (double t = t0 + step;; t += step)
    {
      const double tc = std::min(t, max_range);
      if (above(tc) <= 0.0)
      {
        double lo = prev_t, hi = tc;
        for (int i = 0; i < 30; ++i)
        {
          const double mid = 0.5 * (lo + hi);
          (above(mid) > 0.0 ? lo : hi) = mid;
        }
        const Eigen::Vector3d p = o + hi * dir;
        const double e = 0.5 * g.resolution_m;
        const double gx = (ground(p.x() + e, p.y()) - ground(p.x() - e, p.y())) / (2 * e);
        const double gy = (ground(p.x(), p.y() + e) - ground(p.x(), p.y() - e)) / (2 * e);
        normal = Eigen::Vector3d(-gx, -gy, 1.0).normalized();
        return hi;
      }
      prev_t = tc;
      if (tc >= max_range)
        return INF;
    }
  }
};

World::World(const Scene& scene, const common::VehicleGeometry& geometry) : impl_(std::make_unique<Impl>())
{
  impl_->scene = scene;
  impl_->geometry = geometry;
  const GroundSpec& g = scene.ground;
  if (g.type == GroundSpec::Type::Heightmap)
  {
    // Checked first so that a missing file is reported by us, not as an OpenCV warning.
    if (!std::ifstream(g.image_path))
      throw ConfigError("scene '" + scene.source + "': key 'ground.image': cannot open '" + g.image_path + "'");
    const cv::Mat img = cv::imread(g.image_path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
    if (img.empty())
      throw ConfigError("scene '" + scene.source + "': key 'ground.image': cannot read image '" + g.image_path + "'");
    if (img.rows < 2 || img.cols < 2)
      throw ConfigError("scene '" + scene.source + "': key 'ground.image': needs at least 2 x 2 pixels");
    double full_scale = 255.0;
    if (img.depth() == CV_16U)
      full_scale = 65535.0;
    else if (img.depth() != CV_8U)
      throw ConfigError("scene '" + scene.source + "': key 'ground.image': must be 8- or 16-bit greyscale");
    img.convertTo(impl_->heights, CV_64F, g.height_scale_m / full_scale, g.z_m);
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(impl_->heights, &lo, &hi);
    impl_->max_ground_m = hi;
  }
  else
    impl_->max_ground_m = g.z_m;
  for (const auto& b : scene.boxes)
  {
    impl_->box_solids.push_back(boxPolytope(b));
    impl_->box_rects.push_back(rectFromYaw(b.center_x_m, b.center_y_m, 0.5 * b.size_x_m, 0.5 * b.size_y_m, b.yaw_rad));
  }
  for (const auto& r : scene.ramps)
    impl_->ramp_solids.push_back(rampPolytope(r));
}

World::~World() = default;

std::unique_ptr<World> World::load(const std::string& name_or_path, const common::VehicleGeometry& geometry)
{
  return std::make_unique<World>(loadScene(name_or_path), geometry);
}

const Scene& World::scene() const { return impl_->scene; }

void World::addCylinder(const CylinderSpec& c)
{
  if (!std::isfinite(c.center_x_m) || !std::isfinite(c.center_y_m) || !std::isfinite(c.z_base_m) ||
      !(c.radius_m > 0.0) || !(c.height_m > 0.0) || !std::isfinite(c.radius_m) || !std::isfinite(c.height_m))
    throw ConfigError("world: cylinder '" + c.name + "' needs a finite centre and base, positive radius and height");
  impl_->scene.cylinders.push_back(c);
}
const common::VehicleGeometry& World::geometry() const { return impl_->geometry; }
double World::groundHeight(double x_m, double y_m) const { return impl_->ground(x_m, y_m); }
double World::supportHeight(double x_m, double y_m) const { return impl_->support(x_m, y_m); }

GroundContact World::groundContact(const Pose2& pose) const
{
  const auto& g = impl_->geometry;
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  auto at = [&](double bx, double by) {
    return impl_->support(pose.x_m + c * bx - s * by, pose.y_m + s * bx + c * by);
  };
  const double half = 0.5 * g.track_m;
  const double rl = at(0.0, half), rr = at(0.0, -half);
  const double fl = at(g.wheelbase_m, half), fr = at(g.wheelbase_m, -half);
  GroundContact contact;
  contact.z_m = 0.5 * (rl + rr);
  contact.pitch_rad = std::atan2(0.5 * (rl + rr) - 0.5 * (fl + fr), g.wheelbase_m);  // front higher: nose up (< 0)
  contact.roll_rad = std::atan2(0.5 * (rl + fl) - 0.5 * (rr + fr), g.track_m);       // left higher: > 0
  return contact;
}

bool World::footprintCollides(const Pose2& pose) const
{
  const auto& g = impl_->geometry;
  const double z0 = groundContact(pose).z_m;
  const double band_lo = z0 + g.ground_clearance_m, band_hi = z0 + g.height_m;
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const double mid_x = 0.5 * (g.footprint_min_x_m + g.footprint_max_x_m);
  const Rect footprint = rectFromYaw(pose.x_m + c * mid_x, pose.y_m + s * mid_x, 0.5 * g.lengthM(),
                                     g.footprint_half_width_m, pose.yaw_rad);
  auto in_band = [&](double zb, double h) { return zb < band_hi && zb + h > band_lo; };
  const auto& scene = impl_->scene;
  for (std::size_t i = 0; i < scene.boxes.size(); ++i)
    if (in_band(scene.boxes[i].z_base_m, scene.boxes[i].size_z_m) && rectsOverlap(footprint, impl_->box_rects[i]))
      return true;
  for (const auto& cyl : scene.cylinders)
    if (in_band(cyl.z_base_m, cyl.height_m) &&
        rectCircleOverlap(footprint, Eigen::Vector2d(cyl.center_x_m, cyl.center_y_m), cyl.radius_m))
      return true;
  return false;
}

double World::castRay(const Eigen::Vector3d& origin_w, const Eigen::Vector3d& dir_w, double max_range_m,
                      double& incidence_rad) const
{
  const double len = dir_w.norm();
  if (!(len > 0.0) || !std::isfinite(len) || !origin_w.allFinite() || !(max_range_m > 0.0))
    return -1.0;
  const Eigen::Vector3d dir = dir_w / len;
  Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ(), n;
  double best = impl_->castGround(origin_w, dir, max_range_m, best_n);
  auto consider = [&](double t) {
    if (t < best)
    {
      best = t;
      best_n = n;
    }
  };
  for (const auto& p : impl_->box_solids)
    consider(hitPolytope(p, origin_w, dir, n));
  for (const auto& p : impl_->ramp_solids)
    consider(hitPolytope(p, origin_w, dir, n));
  for (const auto& cyl : impl_->scene.cylinders)
    consider(hitCylinder(cyl, origin_w, dir, n));
  if (!(best <= max_range_m))
    return -1.0;
  incidence_rad = std::acos(std::min(1.0, std::abs(best_n.dot(dir))));
  return best;
}

Eigen::Isometry3d World::baseTransform(const Pose2& pose) const
{
  return sim::baseTransform(pose, groundContact(pose));
}

Eigen::Isometry3d baseTransform(const Pose2& pose, const GroundContact& contact)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pose.x_m, pose.y_m, contact.z_m);
  T.linear() = (Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(contact.pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(contact.roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}
}  // namespace rover_turn_assist::sim
