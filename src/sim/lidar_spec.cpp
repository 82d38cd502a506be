// Lidar presets and material reflectivities.
#include <cmath>
#include <stdexcept>

#include "lion/sim/lidar_model.h"
#include "lion/sim/livox_pattern.h"

namespace lion::sim {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

std::string LidarModelConfig::validate() const {
  for (int i = 0; i < 3; ++i) {
    if (body_max[static_cast<std::size_t>(i)] <= body_min[static_cast<std::size_t>(i)]) return "body_max must exceed body_min on every axis";
  }
  if (max_range > 0.0 && max_range <= min_range) return "max_range must be larger than min_range";
  if (dust_max_range <= dust_min_range) return "dust_max_range must be larger than dust_min_range";
  return "";
}

LidarSpec lidarSpec(const std::string& model, double rate, int columns) {
  LidarSpec s;
  s.name = model;
  if (model == "vlp16") {
    // 16 rings, -15..+15 deg every 2 deg; one firing cycle (16 lasers) every 55.296 us:
    // 0.199 deg azimuth step at 10 Hz.
    for (int i = 0; i < 16; ++i) s.elevations.push_back((-15.0 + 2.0 * i) * kDeg);
    s.firing_period = 55.296e-6;
    s.max_range = 100.0;
    s.packet_columns = 24;  // a data packet: 12 firing blocks of 2 firing sequences (VLP-16 user manual, data packet format)
  } else if (model == "os1-64") {
    // Ouster OS1-64 (gen 1): 64 rings evenly over 33.2 deg, 1024 columns per revolution.
    for (int i = 0; i < 64; ++i) s.elevations.push_back((-16.6 + 33.2 * i / 63.0) * kDeg);
    s.firing_period = 1.0 / (1024.0 * rate);
    s.max_range = 120.0;
    s.packet_columns = 16;  // a lidar packet: 16 measurement blocks (columns)
  } else if (model == "os0-64" || model == "os0-128") {
    // Ouster OS0 (wide view): 64 or 128 rings evenly over 90 deg (-45..+45), 1024 columns
    // per revolution, about 50 m range.
    const int n = model == "os0-64" ? 64 : 128;
    for (int i = 0; i < n; ++i) s.elevations.push_back((-45.0 + 90.0 * i / (n - 1.0)) * kDeg);
    s.firing_period = 1.0 / (1024.0 * rate);
    s.max_range = 50.0;
    s.packet_columns = 16;
  } else if (model == "hdl64") {
    // Velodyne HDL-64E: upper block of 32 lasers from +2.0 to -8.33 deg (1/3 deg apart),
    // lower block of 32 from -8.83 to -24.8 deg (about 0.52 deg apart): 26.8 deg; a firing
    // (all 64 lasers) every 48 us: 0.173 deg azimuth step at 10 Hz (2083 columns), 120 m.
    for (int i = 31; i >= 0; --i) s.elevations.push_back((-8.83 - (24.8 - 8.83) * i / 31.0) * kDeg);
    for (int i = 31; i >= 0; --i) s.elevations.push_back((2.0 - i / 3.0) * kDeg);
    s.firing_period = 48.0e-6;
    s.max_range = 120.0;
    s.packet_columns = 6;  // 12 blocks of 32 lasers, upper and lower block alternating: 6 firings
  } else if (model == "livox-mid360") {
    // Livox Mid-360: 4 lines, non-repetitive pattern over 360 x (-7..+52) deg, a firing of
    // the 4 lines every 20 us (200 000 points/s), 70 m at 80 % reflectivity (40 m at 10 %
    // with the scenario's detection_reflectivity) [Livox Mid-360 user manual].
    using P = LivoxMid360Pattern;
    for (int i = 0; i < P::kLines; ++i) s.elevations.push_back(0.5 * (P::kMinElevationDeg + P::kMaxElevationDeg) * kDeg);
    s.firing_period = P::kFiringPeriod;
    s.max_range = 70.0;
    s.packet_columns = 24;  // 96 points per UDP packet (Livox SDK2 point cloud data): 24 firings of 4 lines
    s.livox_pattern = true;
  } else {
    throw std::invalid_argument("unknown lidar model '" + model + "' (vlp16 | os1-64 | os0-64 | os0-128 | hdl64 | livox-mid360)");
  }
  if (columns > 0) s.firing_period = 1.0 / (static_cast<double>(columns) * rate);
  return s;
}

double reflectivity(Material m) {
  switch (m) {
    case Material::kRock: return 0.25;
    case Material::kFloor: return 0.2;
    case Material::kConcrete: return 0.35;
    case Material::kWall: return 0.6;
    case Material::kMetal: return 0.7;
    case Material::kWood: return 0.45;
    case Material::kGlass: return 0.08;
  }
  return 0.25;
}

}  // namespace lion::sim
