#include "quadfuzz/gait/paw_trajectory.hpp"

#include <cmath>

namespace quadfuzz::gait {
namespace {

// Trapezoidal speed profile over s in [0, 1]: accelerate for the first quarter, cruise,
// decelerate for the last quarter; the peak speed is 4/3 of the mean (a cosine's would be
// pi/2), which keeps the joints further from their speed limits. Position fraction f and
// its derivative df/ds; both continuous.
inline void ease(double s, double& f, double& df) noexcept {
  constexpr double a = 0.25, peak = 1.0 / (1.0 - a);
  if (s < a) {
    f = 0.5 * peak * s * s / a;
    df = peak * s / a;
  } else if (s < 1.0 - a) {
    f = peak * (s - 0.5 * a);
    df = peak;
  } else {
    const double r = 1.0 - s;
    f = 1.0 - 0.5 * peak * r * r / a;
    df = peak * r / a;
  }
}

// Vertical moves weigh 1.5 times when the swing time is shared out: lifting and lowering
// the paw is the knee's work; with this weight no joint of the default gait reaches its
// speed limit under any one-step command (tests/gait/test_walk_engine.cpp).
constexpr double kVerticalWeight = 1.5;

}  // namespace

PawState paw_at(const LocusParams& cur, const LocusParams& next, double u) noexcept {
  PawState st;
  const double duty = cur.duty;
  const Vec3 stance_start = cur.home - 0.5 * cur.stroke;
  const Vec3 stance_end = cur.home + 0.5 * cur.stroke;
  if (u < duty) {
    const double s = u / duty;
    st.position = stance_start + s * cur.stroke;
    st.velocity = cur.stroke / duty;
    st.on_ground = true;
    return st;
  }
  st.on_ground = false;
  const Vec3 next_start = next.home - 0.5 * next.stroke;
  const Vec3 air = next_start - stance_end;
  const double h = next.step_height_m;
  // Share the swing among lift, air and lower by (weighted) distance.
  const double air_len = air.norm();
  const double total = 2.0 * kVerticalWeight * h + air_len;
  const double swing = 1.0 - duty;
  const double t = (u - duty) / swing;  // 0..1 through the swing
  double t_lift = 0, t_air = 1;
  if (total > 0) {
    t_lift = kVerticalWeight * h / total;
    t_air = air_len / total;
  }
  if (h <= 0 && air_len <= 0) {  // stepping on the spot without lifting: stand
    st.position = stance_end;
    return st;
  }
  const Vec3 up(0, 0, h);
  double f = 0, df = 0;
  if (t < t_lift) {
    ease(t / t_lift, f, df);
    st.position = stance_end + f * up;
    st.velocity = (df / (t_lift * swing)) * up;
  } else if (t < t_lift + t_air) {
    ease((t - t_lift) / t_air, f, df);
    st.position = stance_end + up + f * air;
    st.velocity = (df / (t_air * swing)) * air;
  } else {
    const double t_lower = 1.0 - t_lift - t_air;
    ease((t - t_lift - t_air) / t_lower, f, df);
    st.position = next_start + (1.0 - f) * up;
    st.velocity = -(df / (t_lower * swing)) * up;
  }
  return st;
}

}  // namespace quadfuzz::gait
