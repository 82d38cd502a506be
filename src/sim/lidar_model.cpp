#include "lion/sim/lidar_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lion/core/so3.h"
#include "lion/sim/livox_pattern.h"

namespace lion::sim {
namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
constexpr std::size_t kPacket = 16;  // columns per ray block (World::castRays packets: 16 or 8 rays)

/// Distance along the ray to the entry into the box, or a negative value when it misses.
double rayBoxEntry(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi) {
  double t0 = 0.0, t1 = 1e30;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < lo[i] || o[i] > hi[i]) return -1.0;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return -1.0;
  }
  return t0;
}

/// Fraction of a circular top-hat footprint of radius 1 beyond a chord at distance u from
/// its centre (u >= 1: none; u = 0: half).
double chordFraction(double u) {
  if (u >= 1.0) return 0.0;
  u = std::max(u, 0.0);
  return (std::acos(u) - u * std::sqrt(1.0 - u * u)) / 3.14159265358979323846;
}

std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// A point of the value-noise lattice: unit cells rotated and shifted against the world axes
/// (so that axis-aligned floors and walls cut the cells at every phase and see the noise's
/// volume statistics); its cell and the smoothstep of its position in the cell.
struct NoisePoint {
  long long ix, iy, iz;
  double sx, sy, sz;
};
NoisePoint noisePoint(const Vec3& p_in) {
  static const Mat3 R = expSO3(Vec3(0.61, -0.37, 0.83));
  const Vec3 p = R * p_in + Vec3(0.317, 0.593, 0.771);
  const Vec3 f(std::floor(p.x()), std::floor(p.y()), std::floor(p.z()));
  const Vec3 t = p - f;
  const auto smooth = [](double x) { return x * x * (3.0 - 2.0 * x); };
  return {static_cast<long long>(f.x()), static_cast<long long>(f.y()), static_cast<long long>(f.z()), smooth(t.x()), smooth(t.y()), smooth(t.z())};
}

/// Value noise in [0, 1) at q: lattice values hashed from (seed, cell), trilinear with
/// smoothstep. `cache` holds the corners of the last cell (consecutive hits mostly share a cell).
double valueNoise(const NoisePoint& q, std::uint64_t seed, NoiseCell& cache) {
  if (!cache.valid || cache.ix != q.ix || cache.iy != q.iy || cache.iz != q.iz) {
    const std::uint32_t s32 = static_cast<std::uint32_t>(seed ^ (seed >> 32));
    const auto lattice = [s32](long long x, long long y, long long z) {
      // A 32-bit integer hash of the cell (Wang-style finaliser): cheap, well mixed.
      std::uint32_t h = s32 ^ (static_cast<std::uint32_t>(x) * 73856093u) ^ (static_cast<std::uint32_t>(y) * 19349663u) ^
                        (static_cast<std::uint32_t>(z) * 83492791u);
      h ^= h >> 16;
      h *= 0x7feb352du;
      h ^= h >> 15;
      h *= 0x846ca68bu;
      h ^= h >> 16;
      return static_cast<double>(h) * (1.0 / 4294967296.0);
    };
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < 2; ++c) cache.v[a][b][c] = lattice(q.ix + a, q.iy + b, q.iz + c);
    cache.ix = q.ix;
    cache.iy = q.iy;
    cache.iz = q.iz;
    cache.valid = true;
  }
  const auto& v = cache.v;
  const double sx = q.sx, sy = q.sy, sz = q.sz;
  const auto lerp = [](double x0, double x1, double u) { return x0 + (x1 - x0) * u; };
  const double y0 = lerp(lerp(v[0][0][0], v[1][0][0], sx), lerp(v[0][1][0], v[1][1][0], sx), sy);
  const double y1 = lerp(lerp(v[0][0][1], v[1][0][1], sx), lerp(v[0][1][1], v[1][1][1], sx), sy);
  return lerp(y0, y1, sz);
}
double valueNoise(const Vec3& p_in, std::uint64_t seed, NoiseCell& cache) { return valueNoise(noisePoint(p_in), seed, cache); }

/// The noise level exceeded on a fraction `fraction` of space (quantile of 20000 samples).
double noiseThreshold(double fraction, std::uint64_t seed) {
  if (fraction <= 0.0) return 2.0;
  if (fraction >= 1.0) return -1.0;
  Rng rng(seed ^ 0x5bd1e995u);
  std::vector<double> v(20000);
  NoiseCell cache;
  for (double& x : v) x = valueNoise(Vec3(rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0)), seed, cache);
  const std::size_t k = static_cast<std::size_t>((1.0 - fraction) * static_cast<double>(v.size()));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

/// Range-noise factor of the Ouster OS1 repeatability table (1.5 / 3 / 10 cm at SNR 250 /
/// 100 / 12), relative to its high-SNR value: piecewise linear in log SNR, log-log beyond 12.
double snrNoiseFactor(double snr) {
  if (snr >= 250.0) return 1.0;
  if (snr >= 100.0) return 1.0 + (2.0 - 1.0) * std::log(250.0 / snr) / std::log(250.0 / 100.0);
  if (snr >= 12.0) return 2.0 + (10.0 / 1.5 - 2.0) * std::log(100.0 / snr) / std::log(100.0 / 12.0);
  return (10.0 / 1.5) * std::pow(12.0 / std::max(snr, 1.0), std::log(10.0 / 3.0) / std::log(100.0 / 12.0));
}

/// Poisson draw (Knuth for small means, normal approximation above 30).
int poisson(Rng& rng, double mean) {
  if (mean <= 0.0) return 0;
  if (mean > 30.0) return std::max(0, static_cast<int>(std::lround(mean + std::sqrt(mean) * rng.normal())));
  const double l = std::exp(-mean);
  int k = 0;
  double p = rng.uniform();
  while (p > l) {
    ++k;
    p *= rng.uniform();
  }
  return k;
}
}  // namespace

bool LidarModel::inDarkPatch(const Vec3& p_M) const {
  return dark_threshold_ <= 1.0 && valueNoise(p_M / config_.surface_patch_size, dark_seed_, dark_cache_) > dark_threshold_;
}
bool LidarModel::inWetPatch(const Vec3& p_M) const {
  return wet_threshold_ <= 1.0 && valueNoise(p_M / config_.surface_patch_size, wet_seed_, wet_cache_) > wet_threshold_;
}
std::uint8_t LidarModel::patchFlags(const Ray& ray, const RayHit& h, double cos_wet_max) const {
  if (!h.hit) return 0;
  const Vec3 p_M = (ray.origin_W + ray.dir_W * h.range).cast<double>();
  // The lattice point once for both fields (inWetPatch and inDarkPatch in one).
  const NoisePoint q = noisePoint(p_M / config_.surface_patch_size);
  std::uint8_t flags = 0;
  if (wet_threshold_ <= 1.0 && h.normal_W.z() > 0.7f) {
    const double cos_inc = std::clamp(static_cast<double>(-h.normal_W.dot(ray.dir_W)), 0.0, 1.0);
    if (cos_inc < cos_wet_max && valueNoise(q, wet_seed_, wet_cache_) > wet_threshold_) flags |= kWetPatch;
  }
  if (dark_threshold_ <= 1.0 && valueNoise(q, dark_seed_, dark_cache_) > dark_threshold_) flags |= kDarkPatch;
  return flags;
}
double LidarModel::packetJitter(long long k) const {
  if (config_.stamp_jitter <= 0.0) return 0.0;
  const int per_packet = config_.packet_columns > 0 ? config_.packet_columns : spec_.packet_columns;
  const long long packet = k >= 0 ? k / per_packet : -((-k + per_packet - 1) / per_packet);
  Rng r(mix64(clock_seed_ ^ (static_cast<std::uint64_t>(packet) * 0x9E3779B97F4A7C15ull)));
  return config_.stamp_jitter * r.normal();
}

LidarModel::LidarModel(const LidarModelConfig& config, const Pose& T_B_L, std::uint64_t seed, double t_start)
    : config_(config),
      spec_(lidarSpec(config.model, config.rate, config.columns)),
      T_B_L_(T_B_L),
      rng_(deriveSeed(seed, "lidar")),
      seed_(seed),
      mixed_rng_(deriveSeed(seed, "lidar-mixed-pixels")),
      dust_rng_(deriveSeed(seed, "lidar-dust")) {
  max_range_ = config_.max_range > 0.0 ? config_.max_range : spec_.max_range;
  t_ref_ = t_start;
  phase_ = rng_.uniform(0.0, spec_.firing_period);
  r0_ = rng_.uniform();
  rev_rate_ = config_.rate * (1.0 + rng_.normal(config_.rate_error_sigma));
  if (config_.mask_body) {
    const Vec3 o = T_B_L_.translation();
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      inside = inside && o[i] > config_.body_min[static_cast<std::size_t>(i)] && o[i] < config_.body_max[static_cast<std::size_t>(i)];
    }
    if (inside) throw std::invalid_argument("lidar: the lidar origin (T_B_L) lies inside the robot body box; move body_min/body_max or set mask_body: false");
  }
  // lidar-intrinsics: per-laser errors, drawn once per run from their own stream.
  const std::size_t n_rings = spec_.elevations.size();
  d_el_.assign(n_rings, 0.0);
  d_az_.assign(n_rings, 0.0);
  d_range_.assign(n_rings, 0.0);
  if (config_.laser_elevation_error_deg > 0.0 || config_.laser_azimuth_error_deg > 0.0 || config_.laser_range_offset > 0.0) {
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    Rng intr(deriveSeed(seed, "lidar-intrinsics"));
    for (std::size_t r = 0; r < n_rings; ++r) {
      d_el_[r] = intr.normal(config_.laser_elevation_error_deg * kDeg);
      d_az_[r] = intr.normal(config_.laser_azimuth_error_deg * kDeg);
      d_range_[r] = intr.normal(config_.laser_range_offset);
    }
  }
  dark_seed_ = deriveSeed(seed, "lidar-dark-surfaces");
  wet_seed_ = deriveSeed(seed, "lidar-wet-surfaces");
  clock_seed_ = deriveSeed(seed, "lidar-clock");
  dark_threshold_ = noiseThreshold(config_.dark_patch_fraction, dark_seed_);
  wet_threshold_ = noiseThreshold(config_.wet_patch_fraction, wet_seed_);
}

long long LidarModel::firstColumnOf(long long sweep) const {
  const double denom = rev_rate_ * spec_.firing_period;
  long long k = static_cast<long long>(std::ceil((static_cast<double>(sweep) - r0_ - rev_rate_ * phase_) / denom));
  while (k > 0 && revolutions(k - 1) >= static_cast<double>(sweep)) --k;
  while (revolutions(k) < static_cast<double>(sweep)) ++k;
  return k;
}

double LidarModel::nextStamp() const {
  const long long k = firstColumnOf(sweep_);
  if (config_.time_offset == 0.0 && config_.stamp_jitter <= 0.0) return firingTime(k);
  return firingTime(k) + config_.time_offset + packetJitter(k);
}
double LidarModel::nextSweepEnd() const { return firingTime(firstColumnOf(sweep_ + 1) - 1); }

LidarScan LidarModel::nextSweep(const World& world, const std::function<Pose(double)>& T_M_B) {
  const long long k_begin = firstColumnOf(sweep_), k_end = firstColumnOf(sweep_ + 1);
  ++sweep_;
  const std::size_t n_rings = spec_.elevations.size();
  const std::size_t n_cols = static_cast<std::size_t>(k_end - k_begin);
  const bool noisy = !config_.noiseless;
  const bool clock = config_.time_offset != 0.0 || config_.stamp_jitter > 0.0;
  LidarScan scan;
  scan.stamp = firingTime(k_begin);
  const double t_first = scan.stamp;  // true firing time of the first column
  // lidar-clock: the header stamp is the (host-receipt) stamp of the first packet; each
  // point's time is its packet's stamp plus its firing offset in the packet.
  if (clock) scan.stamp = t_first + config_.time_offset + packetJitter(k_begin);
  scan.time_source = PointTimeSource::kMeasured;
  const bool compensate = config_.motion_compensated;
  Pose T_L0_M = Pose::Identity();
  if (compensate) {
    scan.time_source = PointTimeSource::kNone;
    T_L0_M = (T_M_B(t_first) * T_B_L_).inverse();
    col_T_L0_L_.resize(n_cols);
  }

  // Nominal beam directions in L of every ray (the reported direction), and the rays cast
  // in M (jittered direction, from the lidar pose at the column's firing time).
  // Ray i = c * n_rings + r (column c, ring r) is cast as rays_[castIndex(c, r)]: blocks of
  // kPacket adjacent columns, ring by ring, so a packet of World::castRays holds one ring
  // over adjacent columns: nearly parallel rays, which Embree traces 2.3x faster (8-wide)
  // than the rings of one column (a fan over 30 deg) and 16-wide faster still.
  auto castIndex = [n_cols, n_rings](std::size_t c, std::size_t r) {
    const std::size_t b = c - c % kPacket, width = std::min(kPacket, n_cols - b);
    return b * n_rings + r * width + (c - b);
  };
  std::vector<Eigen::Vector3f>& dir_L = dir_L_;
  std::vector<float>& col_dt = col_dt_;
  dir_L.resize(n_cols * n_rings);
  col_dt.resize(n_cols);
  rays_.resize(n_cols * n_rings);
  const Mat3 R_B_L = T_B_L_.linear();
  const double jitter_half_width = noisy ? std::sqrt(3.0) * config_.beam_jitter : 0.0;
  // lidar-intrinsics: each laser is cast along its true (erroneous) elevation and azimuth.
  std::vector<double> cos_el(n_rings), sin_el(n_rings), cos_el_true(n_rings), sin_el_true(n_rings), cos_daz(n_rings), sin_daz(n_rings);
  bool az_errors = false;
  for (std::size_t r = 0; r < n_rings; ++r) {
    cos_el[r] = std::cos(spec_.elevations[r]);
    sin_el[r] = std::sin(spec_.elevations[r]);
    cos_el_true[r] = std::cos(spec_.elevations[r] + d_el_[r]);
    sin_el_true[r] = std::sin(spec_.elevations[r] + d_el_[r]);
    cos_daz[r] = std::cos(d_az_[r]);
    sin_daz[r] = std::sin(d_az_[r]);
    az_errors = az_errors || d_az_[r] != 0.0;
  }
  std::vector<double> col_az(n_cols);
  const bool pattern = spec_.livox_pattern;
  if (pattern) ray_az_.resize(n_cols * n_rings);
  for (std::size_t c = 0; c < n_cols; ++c) {
    const long long k = k_begin + static_cast<long long>(c);
    const double t = firingTime(k);
    col_dt[c] = clock ? static_cast<float>(t + config_.time_offset + packetJitter(k) - scan.stamp) : static_cast<float>(t - scan.stamp);
    const double rev = revolutions(k);
    const double az = kTwoPi * (rev - std::floor(rev));  // encoder angle, clockwise from x_L
    col_az[c] = az;
    const double ca_col = std::cos(az), sa_col = std::sin(az);
    const Pose T_M_L = T_M_B(t) * T_B_L_;
    if (compensate) col_T_L0_L_[c] = T_L0_M * T_M_L;
    const Eigen::Vector3f origin = T_M_L.translation().cast<float>();
    const Mat3 R_M_L = T_M_L.linear();
    for (std::size_t r = 0; r < n_rings; ++r) {
      const std::size_t i = c * n_rings + r;
      // Spinning: the column's encoder azimuth and the ring's elevation. livox_pattern: the
      // line's own direction at the firing time.
      double ca = ca_col, sa = sa_col, cel = cos_el[r], sel = sin_el[r], ce = cos_el_true[r], se = sin_el_true[r];
      if (pattern) {
        const LivoxBeam b = LivoxMid360Pattern::beam(t, static_cast<int>(r));
        ray_az_[i] = b.azimuth;
        ca = std::cos(b.azimuth);
        sa = std::sin(b.azimuth);
        cel = std::cos(b.elevation);
        sel = std::sin(b.elevation);
        ce = std::cos(b.elevation + d_el_[r]);
        se = std::sin(b.elevation + d_el_[r]);
      }
      dir_L[i] = Eigen::Vector3f(static_cast<float>(cel * ca), static_cast<float>(-cel * sa), static_cast<float>(sel));
      const double cat = az_errors ? ca * cos_daz[r] - sa * sin_daz[r] : ca;  // cos(az + d_az)
      const double sat = az_errors ? sa * cos_daz[r] + ca * sin_daz[r] : sa;  // sin(az + d_az)
      // Jitter to first order in the (0.2 mrad) angle errors: d/daz and d/del of the
      // direction (still unit length to 1e-7). Uniform jitter with the configured std.
      double da = 0.0, de = 0.0;
      if (jitter_half_width > 0.0) {
        da = jitter_half_width * (2.0 * rng_.uniform() - 1.0);
        de = jitter_half_width * (2.0 * rng_.uniform() - 1.0);
      }
      const Vec3 d_L(ce * cat - da * ce * sat - de * se * cat, -ce * sat - da * ce * cat + de * se * sat, se + de * ce);
      Ray& ray = rays_[castIndex(c, r)];
      ray.origin_W = origin;
      ray.dir_W = (R_M_L * d_L).cast<float>();
      ray.max_range = static_cast<float>(max_range_);
    }
  }
  world.castRays(rays_, hits_);
  rays_cast_ += rays_.size();

  // lidar-mixed-pixels: at a depth step between neighbouring beams (same ring, adjacent
  // columns; same column, adjacent rings) the edge lies somewhere between the two beam
  // centres (uniform); the part of each footprint beyond it lies on the other surface.
  const bool mixed = config_.beam_divergence_h > 0.0 || config_.beam_divergence_v > 0.0;
  if (mixed) {
    mixed_range_.assign(rays_.size(), -1.0f);
    mixed_f_.assign(rays_.size(), 0.0f);
    constexpr double kMinStep = 0.1;  // [m] smaller steps mix into errors below the range noise
    const auto energy = [this](std::size_t j) {
      const RayHit& h = hits_[j];
      const double cos_inc = std::clamp(static_cast<double>(-h.normal_W.dot(rays_[j].dir_W)), 0.0, 1.0);
      return reflectivity(h.material) * cos_inc / (static_cast<double>(h.range) * h.range);
    };
    const auto mix = [&](std::size_t j, std::size_t o, double f) {
      if (f <= 0.0 || f <= mixed_f_[j]) return;
      const double e_s = (1.0 - f) * energy(j), e_o = f * energy(o);
      if (e_s + e_o <= 0.0) return;
      const double r_s = hits_[j].range, r_o = hits_[o].range;
      double r;
      if (std::abs(r_s - r_o) < config_.mixed_pixel_merge_distance) {
        r = (e_s * r_s + e_o * r_o) / (e_s + e_o);  // one merged echo: a point between the surfaces
      } else {
        r = e_o > e_s ? r_o : r_s;  // two echoes: the strongest is reported
      }
      mixed_f_[j] = static_cast<float>(f);
      mixed_range_[j] = static_cast<float>(r);
    };
    const auto pair = [&](std::size_t a, std::size_t b, double spacing, double half_width) {
      const RayHit &ha = hits_[a], &hb = hits_[b];
      if (!ha.hit || !hb.hit || std::abs(ha.range - hb.range) < kMinStep) return;
      // A depth step, not one slanted surface (a floor or a wall seen at grazing incidence,
      // whose neighbouring hits also differ in range): each hit lies off the other's plane.
      const Eigen::Vector3f pa = rays_[a].origin_W + rays_[a].dir_W * ha.range, pb = rays_[b].origin_W + rays_[b].dir_W * hb.range;
      if (std::abs(ha.normal_W.dot(pb - pa)) < kMinStep || std::abs(hb.normal_W.dot(pa - pb)) < kMinStep) return;
      const double x = spacing * mixed_rng_.uniform();  // edge, from beam a towards beam b [rad]
      mix(a, b, chordFraction(x / half_width));
      mix(b, a, chordFraction((spacing - x) / half_width));
    };
    // Spinning: the encoder step; livox_pattern: the step between consecutive firings of a line.
    const double h_spacing = pattern ? LivoxMid360Pattern::firingStep() : kTwoPi * rev_rate_ * spec_.firing_period;
    if (config_.beam_divergence_h > 0.0) {
      for (std::size_t r = 0; r < n_rings; ++r) {
        for (std::size_t c = 0; c + 1 < n_cols; ++c) pair(castIndex(c, r), castIndex(c + 1, r), h_spacing, 0.5 * config_.beam_divergence_h);
      }
    }
    if (config_.beam_divergence_v > 0.0 && !pattern) {  // the lines of a pattern are no vertical neighbours
      for (std::size_t c = 0; c < n_cols; ++c) {
        for (std::size_t r = 0; r + 1 < n_rings; ++r) {
          pair(castIndex(c, r), castIndex(c, r + 1), spec_.elevations[r + 1] - spec_.elevations[r], 0.5 * config_.beam_divergence_v);
        }
      }
    }
  }

  // lidar-dust: a cloud (burst) raised around the robot, more often when it drives, blocks
  // beams in a sector of azimuth with returns close to the sensor; drips block short
  // vertical streaks of beams. spurious_[i] > 0: the range of the spurious return of ray i.
  const bool dust = config_.dust_rate > 0.0 || config_.dust_rate_per_metre > 0.0 || config_.drip_points > 0.0;
  std::vector<float>& spurious = spurious_;
  if (dust) {
    spurious.assign(rays_.size(), -1.0f);
    const double t_last = firingTime(k_end - 1);
    const double dt_sweep = std::max(t_last - t_first, 1e-6);
    if (config_.dust_rate > 0.0 || config_.dust_rate_per_metre > 0.0) {
      const double speed = (T_M_B(t_last).translation() - T_M_B(t_first).translation()).norm() / dt_sweep;
      if (dust_active_) {
        if (dust_rng_.uniform() < 1.0 - std::exp(-dt_sweep / config_.dust_duration)) dust_active_ = false;
      } else {
        const double rate = config_.dust_rate + config_.dust_rate_per_metre * speed;
        if (dust_rng_.uniform() < 1.0 - std::exp(-rate * dt_sweep)) {
          dust_active_ = true;
          dust_az_ = kTwoPi * dust_rng_.uniform();
        }
      }
      if (dust_active_) {
        for (std::size_t c = 0; c < n_cols; ++c) {
          const double d_az = std::remainder(col_az[c] - dust_az_, kTwoPi);
          if (!pattern && std::abs(d_az) > 0.5 * config_.dust_sector) continue;
          for (std::size_t r = 0; r < n_rings; ++r) {
            if (pattern && std::abs(std::remainder(ray_az_[c * n_rings + r] - dust_az_, kTwoPi)) > 0.5 * config_.dust_sector) continue;
            if (dust_rng_.uniform() >= config_.dust_density) continue;
            spurious[c * n_rings + r] = static_cast<float>(dust_rng_.uniform(config_.dust_min_range, config_.dust_max_range));
          }
        }
      }
    }
    const int drips = poisson(dust_rng_, config_.drip_points);
    for (int d = 0; d < drips; ++d) {
      const std::size_t c = std::min(n_cols - 1, static_cast<std::size_t>(dust_rng_.uniform() * static_cast<double>(n_cols)));
      const std::size_t r0 = std::min(n_rings - 1, static_cast<std::size_t>(dust_rng_.uniform() * static_cast<double>(n_rings)));
      const std::size_t len = 1 + static_cast<std::size_t>(3.0 * dust_rng_.uniform());
      const double range = dust_rng_.uniform(0.3, 1.5);
      for (std::size_t r = r0; r < std::min(n_rings, r0 + len); ++r) spurious[c * n_rings + r] = static_cast<float>(range);
    }
  }

  const bool patches = dark_threshold_ <= 1.0 || wet_threshold_ <= 1.0;
  const double cos_wet_max = std::cos(config_.wet_max_incidence);
  const bool range_bias = config_.range_walk > 0.0 || config_.grazing_bias > 0.0;
  const bool snr_needed = config_.snr_range_noise || config_.range_walk > 0.0;
  const Vec3 body_lo(config_.body_min[0], config_.body_min[1], config_.body_min[2]);
  const Vec3 body_hi(config_.body_max[0], config_.body_max[1], config_.body_max[2]);
  const Vec3 o_B = T_B_L_.translation();
  if (patches) {
    // lidar-dark-surfaces: the patch tests of every hit, in cast order (adjacent columns of
    // one ring: consecutive hits mostly share a noise cell, which the cell cache keeps; in
    // the point order below consecutive hits fan out over the rings of a column). Pure
    // functions of the hit point: the same flags as testing each point where it is used.
    patch_flags_.assign(rays_.size(), 0);
    for (std::size_t j = 0; j < rays_.size(); ++j) patch_flags_[j] = patchFlags(rays_[j], hits_[j], cos_wet_max);
  }
  scan.points.reserve(rays_.size());
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    const std::size_t j = castIndex(i / n_rings, i % n_rings);
    const RayHit& h = hits_[j];
    const std::size_t ring = i % n_rings;
    if (dust && spurious[i] > 0.0f && (!h.hit || spurious[i] < h.range)) {
      // A dust or drip return replaces the beam's true return (it blocks the beam).
      if (spurious[i] < config_.min_range) continue;
      LidarPoint p;
      const double r_meas = spurious[i];
      if (compensate) {
        p.p_L = (col_T_L0_L_[i / n_rings] * (dir_L[i].cast<double>() * r_meas)).cast<float>();
        p.dt = 0.0f;
      } else {
        p.p_L = dir_L[i] * static_cast<float>(r_meas);
        p.dt = col_dt[i / n_rings];
      }
      p.ring = static_cast<std::uint16_t>(ring);
      p.intensity = static_cast<float>(5.0 * dust_rng_.uniform());  // dust returns are weak
      scan.points.push_back(p);
      continue;
    }
    if (!h.hit) continue;
    const double u_drop = noisy ? rng_.uniform() : 0.0;
    const double n_range = noisy ? rng_.normal() : 0.0;
    const double n_int = noisy ? 2.0 * rng_.uniform() - 1.0 : 0.0;
    double range = h.range;
    if (range < config_.min_range || range > max_range_) continue;
    if (config_.mask_body) {
      const Vec3 d_B = R_B_L * dir_L[i].cast<double>();
      // Only rays heading down from above the box (or any ray from beside it) can enter it.
      if (!(o_B.z() >= body_hi.z() && d_B.z() >= 0.0)) {
        const double entry = rayBoxEntry(o_B, d_B, body_lo, body_hi);
        if (entry >= 0.0 && entry < range) continue;
      }
    }
    if (mixed && mixed_range_[j] >= 0.0f) range = mixed_range_[j];
    const double cos_inc = std::clamp(static_cast<double>(-h.normal_W.dot(rays_[j].dir_W)), 0.0, 1.0);
    double refl = reflectivity(h.material);
    if (patches) {
      // lidar-dark-surfaces: persistent dark patches (low reflectivity) and wet floor
      // patches (specular: no return away from normal incidence).
      if (patch_flags_[j] & kWetPatch) continue;
      if (patch_flags_[j] & kDarkPatch) refl *= config_.dark_reflectivity_scale;
    }
    const double detect = max_range_ * std::sqrt(std::min(1.0, refl * cos_inc / config_.detection_reflectivity));
    double p_keep = range <= 0.85 * detect ? 1.0 : range >= detect ? 0.0 : (detect - range) / (0.15 * detect);
    if (noisy) {
      p_keep *= 1.0 - config_.dropout;
      if (u_drop >= p_keep) continue;
    } else if (p_keep < 0.5) {
      continue;
    }
    double sigma = config_.range_noise;
    double bias = d_range_[ring];  // lidar-intrinsics: per-laser range offset
    if (snr_needed) {
      // lidar-range-bias: SNR ~ reflectivity * cos(incidence) / range^2, scaled to
      // snr_at_detection at the detection limit.
      const double snr = config_.snr_at_detection * refl * cos_inc / config_.detection_reflectivity * (max_range_ / range) * (max_range_ / range);
      if (config_.snr_range_noise) sigma *= snrNoiseFactor(snr);
      if (config_.range_walk > 0.0 && snr < 250.0) bias += config_.range_walk * std::clamp(std::log(250.0 / std::max(snr, 1e-6)) / std::log(250.0 / 12.0), 0.0, 1.5);
    }
    if (range_bias && config_.grazing_bias > 0.0) {
      const double tan_inc = std::min(10.0, std::sqrt(std::max(0.0, 1.0 - cos_inc * cos_inc)) / std::max(cos_inc, 1e-6));
      bias -= config_.grazing_bias * range * tan_inc;
    }
    double r_meas = noisy ? range + sigma * n_range : range;
    r_meas += bias;
    if (r_meas <= 0.0) continue;
    LidarPoint p;
    if (compensate) {
      // Deskewed: the point in the lidar frame at the stamp, from its column's exact pose.
      p.p_L = (col_T_L0_L_[i / n_rings] * (dir_L[i].cast<double>() * r_meas)).cast<float>();
      p.dt = 0.0f;
    } else {
      p.p_L = dir_L[i] * static_cast<float>(r_meas);
      p.dt = col_dt[i / n_rings];
    }
    p.ring = static_cast<std::uint16_t>(ring);
    const double intensity = 100.0 * refl * (0.3 + 0.7 * cos_inc) + (noisy ? 2.5 * n_int : 0.0);
    p.intensity = static_cast<float>(std::clamp(intensity, 0.0, 255.0));
    scan.points.push_back(p);
  }
  return scan;
}

}  // namespace lion::sim
