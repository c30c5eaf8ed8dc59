#include "quadfuzz/localisation/particle_filter.hpp"

#include <algorithm>
#include <cmath>

namespace quadfuzz::localisation {
namespace {

constexpr float kPi = 3.14159265358979f;

float wrap(float a) noexcept {
  while (a > kPi)
    a -= 2 * kPi;
  while (a < -kPi)
    a += 2 * kPi;
  return a;
}

bool finite(float v) noexcept {
  return std::isfinite(v);
}

}  // namespace

uint64_t ParticleFilter::Rng::next() noexcept {
  uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

float ParticleFilter::Rng::uniform() noexcept {
  return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f);
}

float ParticleFilter::Rng::normal() noexcept {
  const float u1 = 1.0f - uniform(), u2 = uniform();  // u1 in (0, 1]
  return std::sqrt(-2.0f * std::log(u1)) * std::cos(2 * kPi * u2);
}

ParticleFilter::ParticleFilter(const FieldMap& map, const FilterParams& params) noexcept
    : map_(map),
      params_(params),
      n_(std::clamp(params.particles, 1, kMaxParticles)),
      rng_{params.seed} {
  if (params_.lines && (map_.num_lines > 0 || map_.circle_radius_m > 0)) build_line_table();
  reset_uniform();
}

void ParticleFilter::build_line_table() noexcept {
  constexpr float kBeyond = 1.0f;
  const float w = static_cast<float>(map_.length_m) + 2 * kBeyond;
  const float h = static_cast<float>(map_.width_m) + 2 * kBeyond;
  // 5 cm cells, coarser where the pitch would not fit the table.
  table_cell_ = std::max(0.05f, std::sqrt(w * h / static_cast<float>(kMaxTableCells)) * 1.01f);
  table_nx_ = std::max(1, static_cast<int>(std::ceil(w / table_cell_)));
  table_ny_ = std::max(1, static_cast<int>(std::ceil(h / table_cell_)));
  while (table_nx_ * table_ny_ > kMaxTableCells) {  // rounding's last cell
    table_cell_ *= 1.01f;
    table_nx_ = static_cast<int>(std::ceil(w / table_cell_));
    table_ny_ = static_cast<int>(std::ceil(h / table_cell_));
  }
  table_x0_ = -w / 2;
  table_y0_ = -h / 2;
  for (int i = 0; i < table_nx_; ++i)
    for (int j = 0; j < table_ny_; ++j) {
      const double x = table_x0_ + (static_cast<float>(i) + 0.5f) * table_cell_;
      const double y = table_y0_ + (static_cast<float>(j) + 0.5f) * table_cell_;
      const double cm = std::round(100 * map_.distance_to_line(x, y));
      table_[static_cast<size_t>(i * table_ny_ + j)] =
          static_cast<uint8_t>(std::clamp(cm, 0.0, 255.0));
    }
}

float ParticleFilter::spread() const noexcept {
  float w = 0, mx = 0, my = 0;
  for (int i = 0; i < n_; ++i) {
    const Particle& p = p_[static_cast<size_t>(i)];
    w += p.w;
    mx += p.w * p.x;
    my += p.w * p.y;
  }
  if (!(w > 0)) return 1e9f;
  mx /= w;
  my /= w;
  float var = 0;
  for (int i = 0; i < n_; ++i) {
    const Particle& p = p_[static_cast<size_t>(i)];
    var += p.w * ((p.x - mx) * (p.x - mx) + (p.y - my) * (p.y - my));
  }
  return std::sqrt(var / w);
}

float ParticleFilter::line_distance(float x, float y) const noexcept {
  if (table_nx_ == 0 || !finite(x) || !finite(y)) return 1e9f;
  // Clamped as floats first: a cast of a float beyond int's range is undefined.
  const float fi =
      std::clamp((x - table_x0_) / table_cell_, 0.0f, static_cast<float>(table_nx_ - 1));
  const float fj =
      std::clamp((y - table_y0_) / table_cell_, 0.0f, static_cast<float>(table_ny_ - 1));
  const int i = static_cast<int>(fi), j = static_cast<int>(fj);
  return 0.01f * static_cast<float>(table_[static_cast<size_t>(i * table_ny_ + j)]);
}

void ParticleFilter::uniform_particle(Particle& p) noexcept {
  p.x = (rng_.uniform() - 0.5f) * static_cast<float>(map_.length_m);
  p.y = (rng_.uniform() - 0.5f) * static_cast<float>(map_.width_m);
  p.h = (rng_.uniform() * 2 - 1) * kPi;
}

void ParticleFilter::reset_uniform() noexcept {
  for (int i = 0; i < n_; ++i) {
    uniform_particle(p_[static_cast<size_t>(i)]);
    p_[static_cast<size_t>(i)].w = 1.0f / static_cast<float>(n_);
  }
  w_slow_ = w_fast_ = 0;
  fit_streak_ = 0;
}

void ParticleFilter::reset_to(float x, float y, float h, float sigma_m, float sigma_rad) noexcept {
  for (int i = 0; i < n_; ++i) {
    Particle& p = p_[static_cast<size_t>(i)];
    p = {x + sigma_m * rng_.normal(), y + sigma_m * rng_.normal(),
         wrap(h + sigma_rad * rng_.normal()), 1.0f / static_cast<float>(n_)};
  }
  w_slow_ = w_fast_ = 0;
  fit_streak_ = params_.line_after_fits;  // told where it is
}

void ParticleFilter::predict(float dx, float dy, float dth) noexcept {
  if (!finite(dx) || !finite(dy) || !finite(dth)) return;
  const float rel = params_.odo_sigma_rel;
  const float sx = rel * std::fabs(dx) + params_.odo_floor_m;
  const float sy = rel * std::fabs(dy) + params_.odo_floor_m;
  const float sh = rel * std::fabs(dth) + params_.odo_floor_rad;
  for (int i = 0; i < n_; ++i) {
    Particle& p = p_[static_cast<size_t>(i)];
    const float mx = dx + sx * rng_.normal(), my = dy + sy * rng_.normal();
    const float mh = dth + sh * rng_.normal();
    const float c = std::cos(p.h + mh / 2), s = std::sin(p.h + mh / 2);
    p.x += c * mx - s * my;
    p.y += s * mx + c * my;
    p.h = wrap(p.h + mh);
  }
}

bool ParticleFilter::from_reading(const Observation* obs, int n, Particle& p) noexcept {
  // A beacon seeds; a post only with its goal's other post in the same frame (one post and
  // the goal's bearing fit two poses; two posts' ranges one on the pitch), or when told.
  auto kind_of = [&](const Observation& o) {
    return map_.landmarks[static_cast<size_t>(o.landmark)].kind;
  };
  auto seeds = [&](const Observation& o) {
    if (!(o.range_m > 0)) return false;
    const LandmarkKind k = kind_of(o);
    if (k == LandmarkKind::kBeacon || params_.reset_from_posts) return true;
    if (!is_post(k)) return false;
    const Colour goal = map_.landmarks[static_cast<size_t>(o.landmark)].top;
    for (int i = 0; i < n; ++i) {
      const LandmarkKind other = kind_of(obs[i]);
      if (obs[i].range_m > 0 && other != k && is_post(other) &&
          map_.landmarks[static_cast<size_t>(obs[i].landmark)].top == goal)
        return true;
    }
    return false;
  };
  int ranged = 0;
  for (int i = 0; i < n; ++i)
    ranged += seeds(obs[i]) ? 1 : 0;
  if (ranged == 0) return false;
  int pick = static_cast<int>(rng_.uniform() * static_cast<float>(ranged));
  const Observation* o = obs;
  for (int i = 0; i < n; ++i)
    if (seeds(obs[i]) && pick-- == 0) o = &obs[i];
  const Landmark& l = map_.landmarks[static_cast<size_t>(o->landmark)];
  const float hx = static_cast<float>(map_.length_m) / 2 + params_.margin_m;
  const float hy = static_cast<float>(map_.width_m) / 2 + params_.margin_m;
  for (int tries = 0; tries < 8; ++tries) {
    const float r = o->range_m * (1 + params_.range_sigma_rel * rng_.normal());
    const float phi = (rng_.uniform() * 2 - 1) * kPi;  // field direction, robot -> landmark
    const float x = static_cast<float>(l.x_m) - r * std::cos(phi);
    const float y = static_cast<float>(l.y_m) - r * std::sin(phi);
    if (r > 0 && std::fabs(x) <= hx && std::fabs(y) <= hy) {
      p.x = x;
      p.y = y;
      p.h = wrap(phi - o->bearing_rad + params_.bearing_sigma_rad * rng_.normal());
      return true;
    }
  }
  return false;
}

int ParticleFilter::update(const Observation* in, int n, const LinePoint* line_in,
                           int num_lines) noexcept {
  // The usable readings, copied (at most the map's size: one per landmark and frame).
  std::array<Observation, FieldMap::kMaxLandmarks> obs;
  int m = 0;
  for (int i = 0; i < n && m < FieldMap::kMaxLandmarks; ++i) {
    const Observation& o = in[i];
    if (o.landmark < 0 || o.landmark >= map_.count || !finite(o.bearing_rad) || !finite(o.range_m))
      continue;
    obs[static_cast<size_t>(m++)] = o;
  }
  // The usable line points, at most max_line_points, spread over those given; each with the
  // sigma its range gives it.
  constexpr int kMaxLines = 16;
  std::array<LinePoint, kMaxLines> lines;
  std::array<float, kMaxLines> line_k{};  // -1 / (2 sigma^2)
  int k = 0;
  // Line points alone count only once the landmarks have found the pose right for a while
  // (the streak changes only on the landmarks' frames): otherwise they are not looked at.
  const bool lines_may_count = m > 0 || fit_streak_ >= params_.line_after_fits;
  if (table_nx_ > 0 && line_in != nullptr && num_lines > 0 && lines_may_count &&
      spread() <= params_.line_gate_m) {
    std::array<int, kMaxLines> ok{};
    int usable = 0;
    for (int i = 0; i < num_lines && usable < kMaxLines; ++i)
      if (finite(line_in[i].x_m) && finite(line_in[i].y_m)) ok[static_cast<size_t>(usable++)] = i;
    const int want = std::clamp(params_.max_line_points, 0, kMaxLines);
    const int take = usable >= params_.min_line_points ? std::min(usable, want) : 0;
    for (int i = 0; i < take; ++i) {
      const LinePoint& p = line_in[ok[static_cast<size_t>(i * usable / take)]];
      const float sigma = params_.line_sigma_m +
                          params_.line_sigma_per_m * std::sqrt(p.x_m * p.x_m + p.y_m * p.y_m);
      lines[static_cast<size_t>(k)] = p;
      line_k[static_cast<size_t>(k++)] = -0.5f / (sigma * sigma);
    }
  }
  if (m == 0 && k == 0) return 0;
  const float inv_b2 = 1.0f / (params_.bearing_sigma_rad * params_.bearing_sigma_rad);
  const float hx = static_cast<float>(map_.length_m) / 2 + params_.margin_m;
  const float hy = static_cast<float>(map_.width_m) / 2 + params_.margin_m;
  float total = 0, total2 = 0, per_reading_sum = 0;
  for (int i = 0; i < n_; ++i) {
    Particle& p = p_[static_cast<size_t>(i)];
    float like = 1;
    for (int r = 0; r < m; ++r) {
      const Observation& o = obs[static_cast<size_t>(r)];
      const Landmark& l = map_.landmarks[static_cast<size_t>(o.landmark)];
      const float ex = static_cast<float>(l.x_m) - p.x, ey = static_cast<float>(l.y_m) - p.y;
      const float db = wrap(std::atan2(ey, ex) - p.h - o.bearing_rad);
      float e2 = db * db * inv_b2;
      if (o.range_m > 0) {
        const float want = std::sqrt(ex * ex + ey * ey);
        const float sr = params_.range_sigma_rel * want + 0.05f;
        const float dr = (o.range_m - want) / sr;
        e2 += dr * dr;
      }
      like *= params_.outlier + (1 - params_.outlier) * std::exp(-0.5f * e2);
    }
    if (std::fabs(p.x) > hx || std::fabs(p.y) > hy) like *= params_.outlier;  // off the carpet
    // The averages take each landmark reading's share (the geometric mean), so that how many
    // landmarks happen to be in view does not read as being lost.
    if (m > 0) per_reading_sum += m == 1 ? like : std::pow(like, 1.0f / static_cast<float>(m));
    p.w *= like;
    total += p.w;
    total2 += p.w * p.w;
  }
  // Thrun's averages of the landmarks' likelihood: lost when the fast one drops below the
  // slow. A frame of line points alone moves neither, and resets nothing.
  float reset = 0;
  if (m > 0) {
    const float w_avg = per_reading_sum / static_cast<float>(n_);
    w_slow_ = w_slow_ == 0 ? w_avg : w_slow_ + params_.alpha_slow * (w_avg - w_slow_);
    w_fast_ = w_fast_ == 0 ? w_avg : w_fast_ + params_.alpha_fast * (w_avg - w_fast_);
    // Lost, two ways: the readings fit much worse than they used to (a kidnap), or worse
    // than a right pose makes them fit at all (a filter that settled on a wrong pose from
    // the start, whose slow average never knew better).
    const float relative = w_slow_ > 0 ? 1 - w_fast_ / (params_.lost_ratio * w_slow_) : 0.0f;
    const float absolute = 1 - w_fast_ / params_.lost_likelihood;
    reset = std::clamp(std::max(relative, absolute), 0.0f, params_.max_reset);
    fit_streak_ = reset <= 0 ? std::min(fit_streak_ + 1, params_.line_after_fits) : 0;
  }
  // The line points, once the landmarks have found the pose right for a while.
  if (k > 0 && fit_streak_ >= params_.line_after_fits) {
    total = total2 = 0;
    for (int i = 0; i < n_; ++i) {
      Particle& p = p_[static_cast<size_t>(i)];
      const float c = std::cos(p.h), s = std::sin(p.h);
      float like = 1;
      for (int j = 0; j < k; ++j) {
        const LinePoint& q = lines[static_cast<size_t>(j)];
        const float d = line_distance(p.x + c * q.x_m - s * q.y_m, p.y + s * q.x_m + c * q.y_m);
        like *= params_.line_outlier +
                (1 - params_.line_outlier) * std::exp(line_k[static_cast<size_t>(j)] * d * d);
      }
      p.w *= like;
      total += p.w;
      total2 += p.w * p.w;
    }
  } else {
    k = 0;  // not used this frame
  }
  if ((!(total > 0) || !finite(total)) && m == 0) {  // lines alone never start again
    for (int i = 0; i < n_; ++i)
      p_[static_cast<size_t>(i)].w = 1.0f / static_cast<float>(n_);
    return k;
  }
  if (!(total > 0) || !finite(total)) {  // nothing fits at all: start again from the readings
    fit_streak_ = 0;
    for (int i = 0; i < n_; ++i) {
      Particle& p = p_[static_cast<size_t>(i)];
      if (!from_reading(obs.data(), m, p)) uniform_particle(p);
      p.w = 1.0f / static_cast<float>(n_);
    }
    reset_particles_ += n_;
    return m + k;
  }
  // Resample when the weights have gathered on few particles (effective size below half) or
  // when lost; otherwise keep the weights (renormalised) and the particles' variety.
  const float effective = total * total / total2;
  if (effective >= 0.5f * static_cast<float>(n_) && reset <= 0) {
    for (int i = 0; i < n_; ++i)
      p_[static_cast<size_t>(i)].w /= total;
    return m + k;
  }
  // Low-variance resampling, a share `reset` drawn from the readings instead.
  const float step = total / static_cast<float>(n_);
  float target = rng_.uniform() * step, cum = p_[0].w;
  int j = 0;
  for (int i = 0; i < n_; ++i, target += step) {
    while (cum < target && j < n_ - 1)
      cum += p_[static_cast<size_t>(++j)].w;
    Particle q = p_[static_cast<size_t>(j)];
    if (reset > 0 && rng_.uniform() < reset && from_reading(obs.data(), m, q)) ++reset_particles_;
    q.w = 1.0f / static_cast<float>(n_);
    next_[static_cast<size_t>(i)] = q;
  }
  std::copy(next_.begin(), next_.begin() + n_, p_.begin());
  return m + k;
}

PoseEstimate ParticleFilter::estimate() const noexcept {
  // The mode's neighbourhood, not the mean of every particle (which sits between the
  // hypotheses while there are two): the weights binned in 0.5 m cells and eight heading
  // sectors, the heaviest cell found, then the weighted mean of the particles within one
  // cell and one sector of it.
  constexpr float kCell = 0.5f, kSector = 2 * kPi / 8;
  constexpr int kMaxBins = 1024;
  const float hx = static_cast<float>(map_.length_m) / 2 + params_.margin_m;
  const float hy = static_cast<float>(map_.width_m) / 2 + params_.margin_m;
  const int nx = std::clamp(static_cast<int>(2 * hx / kCell) + 1, 1, 32);
  const int ny = std::clamp(static_cast<int>(2 * hy / kCell) + 1, 1, kMaxBins / (8 * nx));
  std::array<float, kMaxBins> bins{};
  struct Bin {
    int x, y, h;
  };
  auto bin_of = [&](const Particle& p) {
    return Bin{std::clamp(static_cast<int>((p.x + hx) / kCell), 0, nx - 1),
               std::clamp(static_cast<int>((p.y + hy) / kCell), 0, ny - 1),
               std::clamp(static_cast<int>((p.h + kPi) / kSector), 0, 7)};
  };
  int best = 0;
  for (int i = 0; i < n_; ++i) {
    const Particle& p = p_[static_cast<size_t>(i)];
    const Bin b = bin_of(p);
    const int k = (b.x * ny + b.y) * 8 + b.h;
    bins[static_cast<size_t>(k)] += p.w;
    if (bins[static_cast<size_t>(k)] > bins[static_cast<size_t>(best)]) best = k;
  }
  const Bin c{best / 8 / ny, best / 8 % ny, best % 8};
  float sw = 0, sx = 0, sy = 0, sc = 0, ss = 0;
  for (int i = 0; i < n_; ++i) {
    const Particle& p = p_[static_cast<size_t>(i)];
    const Bin b = bin_of(p);
    const int dh = std::abs(b.h - c.h);
    if (std::abs(b.x - c.x) > 1 || std::abs(b.y - c.y) > 1 || (dh > 1 && dh < 7)) continue;
    sw += p.w;
    sx += p.w * p.x;
    sy += p.w * p.y;
    sc += p.w * std::cos(p.h);
    ss += p.w * std::sin(p.h);
  }
  PoseEstimate e;
  if (!(sw > 0)) return e;
  e.x_m = sx / sw;
  e.y_m = sy / sw;
  e.heading_rad = std::atan2(ss, sc);
  // The spread of all of them about it: large while the particles disagree.
  float var = 0, all = 0, ac = 0, as = 0;
  for (int i = 0; i < n_; ++i) {
    const Particle& p = p_[static_cast<size_t>(i)];
    all += p.w;
    var += p.w * ((p.x - e.x_m) * (p.x - e.x_m) + (p.y - e.y_m) * (p.y - e.y_m));
    ac += p.w * std::cos(p.h - e.heading_rad);
    as += p.w * std::sin(p.h - e.heading_rad);
  }
  e.sigma_m = std::sqrt(var / all);
  const float r = std::clamp(std::sqrt(ac * ac + as * as) / all, 1e-6f, 1.0f);
  e.sigma_heading_rad = std::sqrt(-2 * std::log(r));
  return e;
}

}  // namespace quadfuzz::localisation
