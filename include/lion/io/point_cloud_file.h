#pragma once
/// Point cloud files: PLY (ascii, binary_little_endian, binary_big_endian) and PCD
/// (ascii, binary, binary_compressed) into a LidarScan, and back (PLY ascii/binary, PCD
/// ascii/binary).
///
/// Fields read: x y z (required, any numeric type), intensity (also "scalar_intensity",
/// "reflectivity", "i"), per-point time relative to the scan ("time", "t",
/// "offset_time", seconds) and "ring". Other fields are skipped. Non-finite points are
/// dropped and counted in LidarScan::dropped_invalid. The scan stamp is 0.
/// Malformed files throw PointCloudError naming the file and the problem.
#include <iosfwd>
#include <string>

#include "lion/core/types.h"
#include "lion/io/pointcloud2.h"

namespace lion {

enum class PointCloudFileFormat { kPlyAscii, kPlyBinary, kPcdAscii, kPcdBinary };

/// Reads a .ply or .pcd file (chosen by the file's magic line, not its name).
LidarScan readPointCloudFile(const std::string& path);
/// Reads from a stream; `name` appears in error messages.
LidarScan readPly(std::istream& in, const std::string& name = "<ply>");
LidarScan readPcd(std::istream& in, const std::string& name = "<pcd>");

/// Writes x y z intensity (float32), time (float32, dt [s]) and ring (uint16).
/// Throws PointCloudError when the file cannot be written.
void writePointCloudFile(const std::string& path, const LidarScan& scan, PointCloudFileFormat format);
void writePly(std::ostream& out, const LidarScan& scan, bool binary);
void writePcd(std::ostream& out, const LidarScan& scan, bool binary);

}  // namespace lion
