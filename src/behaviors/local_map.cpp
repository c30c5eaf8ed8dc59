#include "quadfuzz/behaviors/local_map.hpp"

#include <cmath>
#include <initializer_list>

namespace quadfuzz::behaviors {
namespace {

void fuse(Landmark& l, double x, double y, double gain) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;  // never let a NaN into the map
  if (l.known) {
    l.x_m += gain * (x - l.x_m);
    l.y_m += gain * (y - l.y_m);
  } else {
    l.x_m = x;
    l.y_m = y;
  }
  l.known = true;
  l.age_s = 0;
}

}  // namespace

double Landmark::bearing_rad() const noexcept {
  return std::atan2(y_m, x_m);
}
double Landmark::distance_m() const noexcept {
  return std::hypot(x_m, y_m);
}

void LocalMap::reset() noexcept {
  ball_ = goal_ = Landmark{};
  num_sightings_ = next_sighting_ = 0;
  ball_z_m_ = p_.ball_z_m;
  ball_in_view_ = ball_held_ = false;
  obstacles_.fill(Obstacle{});
}

bool LocalMap::observe(const VisionFrame& v) noexcept {
  if (!is_valid(v)) {
    ++rejected_;
    return false;
  }
  if (have_frame_) {
    const int64_t back = static_cast<int64_t>(last_frame_) - v.frame;
    if (back >= 0 && back <= kRestartFrames) {
      ++stale_;
      return false;
    }
  }
  have_frame_ = true;
  last_frame_ = v.frame;
  ball_in_view_ = v.ball_seen;
  if (v.ball_seen) ball_held_ = false;
  head_ = v.head;
  if (v.ball_seen) {
    // The ball's centre: along the ray from the camera, at the range its size gives.
    const Direction d = camera_to_body(v.head, v.ball);
    const double range = p_.focal_px * p_.ball_diameter_m / v.ball_px;
    const Point3 c = camera_position(p_.head, v.head);
    const double ground = range * std::cos(d.elevation_rad);
    const double z = c.z + range * std::sin(d.elevation_rad);
    if (z > -0.3 && z < 0.1) ball_z_m_ += 0.2 * (z - ball_z_m_);
    const double bx = c.x + ground * std::cos(d.bearing_rad),
                 by = c.y + ground * std::sin(d.bearing_rad);
    fuse(ball_, bx, by, p_.ball_gain);
    if (std::isfinite(bx) && std::isfinite(by)) {
      sightings_[static_cast<size_t>(next_sighting_)] = {bx, by, clock_s_};
      next_sighting_ = (next_sighting_ + 1) % kSightings;
      if (num_sightings_ < kSightings) ++num_sightings_;
    }
  }
  if (v.goal_seen && v.goal_width_px > 0) {
    const double b = horizon_bearing_to_body(v.head, v.goal_bearing_rad);
    const double dist = p_.focal_px * p_.goal_width_m / v.goal_width_px;
    const Point3 c = camera_position(p_.head, v.head);
    fuse(goal_, c.x + dist * std::cos(b), c.y + dist * std::sin(b), p_.goal_gain);
  }
  for (int i = 0; i < v.num_robots && i < VisionFrame::kMaxRobots; ++i) {
    const RobotSighting& r = v.robots[static_cast<size_t>(i)];
    if (!(r.size_px > 0) || !std::isfinite(r.size_px) || !std::isfinite(r.direction.bearing_rad) ||
        !std::isfinite(r.direction.elevation_rad) || (r.team != 0 && r.team != 1))
      continue;
    // Its centre at the range its width gives.
    const Point3 q = sighting_point(camera_position(p_.head, v.head), v.head, r.direction,
                                    p_.focal_px * p_.robot_width_m / r.size_px);
    const double x = q.x, y = q.y;
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    // The one remembered of its team nearest it (within the merge distance), else a free
    // slot, else the oldest.
    int slot = -1;
    double best = p_.obstacle_merge_m;
    for (int k = 0; k < kMaxObstacles; ++k) {
      const Obstacle& o = obstacles_[static_cast<size_t>(k)];
      const double dist = std::hypot(o.x_m - x, o.y_m - y);
      if (o.known && o.team == r.team && dist < best) {
        best = dist;
        slot = k;
      }
    }
    for (int k = 0; k < kMaxObstacles && slot < 0; ++k)
      if (!obstacles_[static_cast<size_t>(k)].known) slot = k;
    if (slot < 0) {
      double oldest = -1;
      for (int k = 0; k < kMaxObstacles; ++k)
        if (obstacles_[static_cast<size_t>(k)].age_s > oldest) {
          oldest = obstacles_[static_cast<size_t>(k)].age_s;
          slot = k;
        }
    }
    obstacles_[static_cast<size_t>(slot)] = {true, r.team, x, y, 0.0};
  }
  return true;
}

void LocalMap::propagate(const Odometry& o, double dt_s) noexcept {
  // A point fixed in the world, seen from the moved body: translate back, rotate by -dtheta.
  const double c = std::cos(o.dtheta_rad), s = std::sin(o.dtheta_rad);
  auto carry = [&](double& px, double& py) {
    const double x = px - o.dx_m, y = py - o.dy_m;
    px = c * x + s * y;
    py = -s * x + c * y;
  };
  const bool pushable = p_.push_x_m > 0 && ball_.known && !ball_in_view_ &&
                        ball_.x_m >= p_.push_x_m && std::fabs(ball_.y_m) < p_.push_half_width_m;
  for (Landmark* l : {&ball_, &goal_}) {
    if (!l->known) continue;
    carry(l->x_m, l->y_m);
    l->age_s += dt_s;
  }
  // Still in the chest's lane, at or behind push_x_m, after the motion.
  const bool at_chest =
      pushable && ball_.x_m <= p_.push_x_m && std::fabs(ball_.y_m) < p_.push_half_width_m;
  if (at_chest && ball_.x_m < p_.push_x_m) {
    ball_.x_m = p_.push_x_m;  // walked into: pushed ahead of the chest
    ball_held_ = true;
  } else if (!at_chest) {
    ball_held_ = false;  // left behind: the body stepped back or turned away
  }
  for (Obstacle& ob : obstacles_) {
    if (!ob.known) continue;
    carry(ob.x_m, ob.y_m);
    ob.age_s += dt_s;
    if (ob.age_s > p_.obstacle_forget_s) ob.known = false;
  }
  for (int i = 0; i < num_sightings_; ++i)  // the raw ball sightings, the same way
    carry(sightings_[static_cast<size_t>(i)].x_m, sightings_[static_cast<size_t>(i)].y_m);
  clock_s_ += dt_s;
  // A ball held at the chest is where the push keeps it: aged, but not forgotten.
  if (ball_.known && !ball_held_ && ball_.age_s > p_.ball_forget_s) ball_.known = false;
  if (goal_.known && goal_.age_s > p_.goal_forget_s) goal_.known = false;
}

BallMotion LocalMap::ball_motion() const noexcept {
  // Least squares x(t) = x0 + vx (t - now), y likewise, over the window's sightings.
  double n = 0, st = 0, stt = 0, sx = 0, sy = 0, stx = 0, sty = 0;
  double t_min = 0, t_max = 0;
  for (int i = 0; i < num_sightings_; ++i) {
    const Sighting& p = sightings_[static_cast<size_t>(i)];
    const double t = p.t_s - clock_s_;  // <= 0
    if (t < -p_.velocity_window_s) continue;
    if (n == 0 || t < t_min) t_min = t;
    if (n == 0 || t > t_max) t_max = t;
    n += 1;
    st += t;
    stt += t * t;
    sx += p.x_m;
    sy += p.y_m;
    stx += t * p.x_m;
    sty += t * p.y_m;
  }
  BallMotion m;
  m.sightings = static_cast<int>(n);
  const double det = n * stt - st * st;
  if (n < p_.velocity_min_sightings || t_max - t_min < p_.velocity_min_span_s || !(det > 0))
    return m;
  m.vx_m_s = (n * stx - st * sx) / det;
  m.vy_m_s = (n * sty - st * sy) / det;
  m.x_m = (sx - m.vx_m_s * st) / n;  // the fit at t = 0 (now)
  m.y_m = (sy - m.vy_m_s * st) / n;
  double rss = 0;
  for (int i = 0; i < num_sightings_; ++i) {
    const Sighting& p = sightings_[static_cast<size_t>(i)];
    const double t = p.t_s - clock_s_;
    if (t < -p_.velocity_window_s) continue;
    const double ex = p.x_m - (m.x_m + m.vx_m_s * t), ey = p.y_m - (m.y_m + m.vy_m_s * t);
    rss += ex * ex + ey * ey;
  }
  m.velocity_se_m_s = n > 2 ? std::sqrt(rss / (2 * (n - 2)) / (det / n)) : 0.0;
  m.known = std::isfinite(m.vx_m_s) && std::isfinite(m.vy_m_s) && std::isfinite(m.velocity_se_m_s);
  return m;
}

double LocalMap::ball_px() const noexcept {
  if (!ball_.known) return 0;
  return ball_px_at(ball_.x_m, ball_.y_m);
}

double LocalMap::ball_px_at(double x_m, double y_m) const noexcept {
  const Point3 c = camera_position(p_.head, head_);
  const double r = std::sqrt((x_m - c.x) * (x_m - c.x) + (y_m - c.y) * (y_m - c.y) +
                             (ball_z_m_ - c.z) * (ball_z_m_ - c.z));
  return p_.focal_px * p_.ball_diameter_m / std::fmax(r, 1e-3);
}

Direction LocalMap::ball_from_camera(const HeadAngles& head) const noexcept {
  const Point3 c = camera_position(p_.head, head);
  const double dx = ball_.x_m - c.x, dy = ball_.y_m - c.y;
  return {std::atan2(dy, dx), std::atan2(ball_z_m_ - c.z, std::hypot(dx, dy))};
}

}  // namespace quadfuzz::behaviors
