#include "lion/io/point_cloud_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <ostream>
#include <sstream>
#include <vector>

namespace lion {
namespace {

// ---- scalar fields --------------------------------------------------------------------

enum class Scalar { kI8, kU8, kI16, kU16, kI32, kU32, kF32, kF64 };

std::size_t scalarSize(Scalar s) {
  switch (s) {
    case Scalar::kI8: case Scalar::kU8: return 1;
    case Scalar::kI16: case Scalar::kU16: return 2;
    case Scalar::kI32: case Scalar::kU32: case Scalar::kF32: return 4;
    case Scalar::kF64: return 8;
  }
  return 0;
}

/// One field of a point record: where it is and how to read it.
struct Field {
  std::string name;
  Scalar type = Scalar::kF32;
  std::size_t offset = 0;  ///< bytes from the record start (binary point-major layouts)
  std::size_t count = 1;
};

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char b = 0;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

double readScalar(const unsigned char* p, Scalar s, bool swap) {
  unsigned char buf[8];
  const std::size_t n = scalarSize(s);
  if (swap) {
    for (std::size_t i = 0; i < n; ++i) buf[i] = p[n - 1 - i];
  } else {
    std::memcpy(buf, p, n);
  }
  switch (s) {
    case Scalar::kI8: { std::int8_t v; std::memcpy(&v, buf, 1); return v; }
    case Scalar::kU8: { std::uint8_t v; std::memcpy(&v, buf, 1); return v; }
    case Scalar::kI16: { std::int16_t v; std::memcpy(&v, buf, 2); return v; }
    case Scalar::kU16: { std::uint16_t v; std::memcpy(&v, buf, 2); return v; }
    case Scalar::kI32: { std::int32_t v; std::memcpy(&v, buf, 4); return v; }
    case Scalar::kU32: { std::uint32_t v; std::memcpy(&v, buf, 4); return v; }
    case Scalar::kF32: { float v; std::memcpy(&v, buf, 4); return v; }
    case Scalar::kF64: { double v; std::memcpy(&v, buf, 8); return v; }
  }
  return 0.0;
}

/// Indices of the fields a LidarScan takes (-1 when absent).
struct FieldMap {
  int x = -1, y = -1, z = -1, intensity = -1, time = -1, ring = -1;
};

FieldMap mapFields(const std::vector<Field>& fields, const std::string& name) {
  FieldMap m;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i].name;
    const int k = static_cast<int>(i);
    if (f == "x") m.x = k;
    else if (f == "y") m.y = k;
    else if (f == "z") m.z = k;
    else if (m.intensity < 0 && (f == "intensity" || f == "scalar_intensity" || f == "reflectivity" || f == "i"))
      m.intensity = k;
    else if (m.time < 0 && (f == "time" || f == "t" || f == "offset_time")) m.time = k;
    else if (f == "ring") m.ring = k;
  }
  if (m.x < 0 || m.y < 0 || m.z < 0) throw PointCloudError(name + ": the cloud has no x, y and z fields");
  return m;
}

/// Adds one point from its field values (values[i] = first element of field i).
void addPoint(LidarScan& scan, const FieldMap& m, const std::vector<double>& values) {
  LidarPoint p;
  p.p_L = Eigen::Vector3f(static_cast<float>(values[static_cast<std::size_t>(m.x)]),
                          static_cast<float>(values[static_cast<std::size_t>(m.y)]),
                          static_cast<float>(values[static_cast<std::size_t>(m.z)]));
  if (m.intensity >= 0) p.intensity = static_cast<float>(values[static_cast<std::size_t>(m.intensity)]);
  if (m.time >= 0) p.dt = static_cast<float>(values[static_cast<std::size_t>(m.time)]);
  if (m.ring >= 0) {
    const double r = values[static_cast<std::size_t>(m.ring)];
    p.ring = (std::isfinite(r) && r >= 0.0 && r <= 65535.0) ? static_cast<std::uint16_t>(r) : 0;
  }
  if (!p.p_L.allFinite() || !std::isfinite(p.dt)) {
    ++scan.dropped_invalid;
    return;
  }
  scan.points.push_back(p);
}

void finishScan(LidarScan& scan, const FieldMap& m) {
  scan.stamp = 0.0;
  scan.time_source = m.time >= 0 ? PointTimeSource::kMeasured : PointTimeSource::kNone;
}

/// Decodes `count` point-major binary records of `stride` bytes.
void decodeBinaryRecords(LidarScan& scan, const std::vector<Field>& fields, const FieldMap& m,
                         const unsigned char* data, std::size_t count, std::size_t stride, bool swap) {
  std::vector<double> values(fields.size(), 0.0);
  scan.points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const unsigned char* rec = data + i * stride;
    for (std::size_t f = 0; f < fields.size(); ++f) values[f] = readScalar(rec + fields[f].offset, fields[f].type, swap);
    addPoint(scan, m, values);
  }
}

/// Parses a number token of an ASCII body; throws with the line number.
double parseNumber(const std::string& tok, const std::string& name, std::size_t line) {
  if (tok == "nan" || tok == "NaN" || tok == "-nan") return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0') {
    throw PointCloudError(name + ": line " + std::to_string(line) + ": '" + tok + "' is not a number");
  }
  return v;
}

std::vector<std::string> splitWords(const std::string& line) {
  std::istringstream ss(line);
  return {std::istream_iterator<std::string>(ss), std::istream_iterator<std::string>()};
}

std::size_t parseCount(const std::string& tok, const std::string& name, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(tok.c_str(), &end, 10);
  if (end == tok.c_str() || *end != '\0' || v < 0 || errno != 0) {
    throw PointCloudError(name + ": bad " + what + " '" + tok + "'");
  }
  if (v > 10000000000LL) throw PointCloudError(name + ": implausibly large " + what + " '" + tok + "'");
  return static_cast<std::size_t>(v);
}

/// Reads one header line with a size bound, so binary junk cannot make it hang.
bool readHeaderLine(std::istream& in, std::string& line, const std::string& name) {
  line.clear();
  char c;
  while (in.get(c)) {
    if (c == '\n') break;
    if (line.size() > 4096) throw PointCloudError(name + ": header line too long (not a point cloud file?)");
    line.push_back(c);
  }
  if (!in && line.empty()) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::vector<unsigned char> readRest(std::istream& in) {
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// ---- PLY ------------------------------------------------------------------------------

Scalar plyType(const std::string& t, const std::string& name) {
  if (t == "char" || t == "int8") return Scalar::kI8;
  if (t == "uchar" || t == "uint8") return Scalar::kU8;
  if (t == "short" || t == "int16") return Scalar::kI16;
  if (t == "ushort" || t == "uint16") return Scalar::kU16;
  if (t == "int" || t == "int32") return Scalar::kI32;
  if (t == "uint" || t == "uint32") return Scalar::kU32;
  if (t == "float" || t == "float32") return Scalar::kF32;
  if (t == "double" || t == "float64") return Scalar::kF64;
  throw PointCloudError(name + ": unknown PLY property type '" + t + "'");
}

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<Field> fields;
  bool has_list = false;
  std::size_t stride = 0;
};

// ---- PCD ------------------------------------------------------------------------------

/// LZF decompression (the format PCL's binary_compressed uses). Returns false on corrupt input.
bool lzfDecompress(const unsigned char* in, std::size_t in_len, unsigned char* out, std::size_t out_len) {
  std::size_t ip = 0, op = 0;
  while (ip < in_len) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {  // literal run of ctrl + 1 bytes
      const std::size_t len = ctrl + 1;
      if (ip + len > in_len || op + len > out_len) return false;
      std::memcpy(out + op, in + ip, len);
      ip += len;
      op += len;
    } else {  // back reference
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_len) return false;
        len += in[ip++];
      }
      len += 2;
      if (ip >= in_len) return false;
      const std::size_t back = ((ctrl & 0x1Fu) << 8) + in[ip++] + 1;
      if (back > op || op + len > out_len) return false;
      for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];
    }
  }
  return op == out_len;
}

Scalar pcdType(char type, std::size_t size, const std::string& name) {
  if (type == 'F' && size == 4) return Scalar::kF32;
  if (type == 'F' && size == 8) return Scalar::kF64;
  if (type == 'I' && size == 1) return Scalar::kI8;
  if (type == 'I' && size == 2) return Scalar::kI16;
  if (type == 'I' && size == 4) return Scalar::kI32;
  if (type == 'U' && size == 1) return Scalar::kU8;
  if (type == 'U' && size == 2) return Scalar::kU16;
  if (type == 'U' && size == 4) return Scalar::kU32;
  throw PointCloudError(name + ": unsupported PCD field type " + std::string(1, type) + " of size " +
                        std::to_string(size));
}

std::string fmtFloat(float v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", static_cast<double>(v));
  return buf;
}

void putLE(std::ostream& out, const void* v, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(v);
  if (hostIsLittleEndian()) {
    out.write(reinterpret_cast<const char*>(b), static_cast<std::streamsize>(n));
  } else {
    for (std::size_t i = 0; i < n; ++i) out.put(static_cast<char>(b[n - 1 - i]));
  }
}

void writeBinaryRecord(std::ostream& out, const LidarPoint& p) {
  const float v[5] = {p.p_L.x(), p.p_L.y(), p.p_L.z(), p.intensity, p.dt};
  for (float f : v) putLE(out, &f, 4);
  putLE(out, &p.ring, 2);
}

}  // namespace

LidarScan readPly(std::istream& in, const std::string& name) {
  std::string line;
  if (!readHeaderLine(in, line, name) || line != "ply") throw PointCloudError(name + ": not a PLY file (no 'ply' magic line)");
  enum class Fmt { kNone, kAscii, kLE, kBE } fmt = Fmt::kNone;
  std::vector<PlyElement> elements;
  bool ended = false;
  std::size_t lines = 0;
  while (readHeaderLine(in, line, name)) {
    if (++lines > 10000) throw PointCloudError(name + ": PLY header has no end_header");
    const auto w = splitWords(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      ended = true;
      break;
    }
    if (w[0] == "format") {
      if (w.size() < 2) throw PointCloudError(name + ": PLY format line without a format");
      if (w[1] == "ascii") fmt = Fmt::kAscii;
      else if (w[1] == "binary_little_endian") fmt = Fmt::kLE;
      else if (w[1] == "binary_big_endian") fmt = Fmt::kBE;
      else throw PointCloudError(name + ": unknown PLY format '" + w[1] + "'");
    } else if (w[0] == "element") {
      if (w.size() != 3) throw PointCloudError(name + ": malformed PLY element line '" + line + "'");
      PlyElement e;
      e.name = w[1];
      e.count = parseCount(w[2], name, "element count");
      elements.push_back(e);
    } else if (w[0] == "property") {
      if (elements.empty()) throw PointCloudError(name + ": PLY property before any element");
      PlyElement& e = elements.back();
      if (w.size() >= 2 && w[1] == "list") {
        if (w.size() != 5) throw PointCloudError(name + ": malformed PLY list property '" + line + "'");
        plyType(w[2], name);
        plyType(w[3], name);
        e.has_list = true;
        continue;
      }
      if (w.size() != 3) throw PointCloudError(name + ": malformed PLY property line '" + line + "'");
      Field f;
      f.type = plyType(w[1], name);
      f.name = w[2];
      f.offset = e.stride;
      e.stride += scalarSize(f.type);
      e.fields.push_back(f);
    } else {
      throw PointCloudError(name + ": unknown PLY header keyword '" + w[0] + "'");
    }
  }
  if (!ended) throw PointCloudError(name + ": PLY header has no end_header");
  if (fmt == Fmt::kNone) throw PointCloudError(name + ": PLY header has no format line");

  std::size_t skip_records = 0, skip_bytes = 0;
  const PlyElement* vertex = nullptr;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") {
      vertex = &e;
      break;
    }
    if (e.has_list) throw PointCloudError(name + ": PLY element '" + e.name + "' with lists before the vertices is not supported");
    skip_records += e.count;
    skip_bytes += e.count * e.stride;
  }
  if (!vertex) throw PointCloudError(name + ": PLY file has no vertex element");
  if (vertex->has_list) throw PointCloudError(name + ": PLY vertex element with list properties is not supported");
  const FieldMap m = mapFields(vertex->fields, name);

  LidarScan scan;
  if (fmt == Fmt::kAscii) {
    for (std::size_t i = 0; i < skip_records; ++i) {
      if (!std::getline(in, line)) throw PointCloudError(name + ": PLY file ends before its vertices");
    }
    std::vector<double> values(vertex->fields.size());
    std::size_t lineno = lines + 2 + skip_records;
    for (std::size_t i = 0; i < vertex->count; ++i, ++lineno) {
      if (!std::getline(in, line)) {
        throw PointCloudError(name + ": PLY file truncated: " + std::to_string(i) + " of " +
                              std::to_string(vertex->count) + " vertices");
      }
      const auto w = splitWords(line);
      if (w.size() != values.size()) {
        throw PointCloudError(name + ": line " + std::to_string(lineno) + ": expected " + std::to_string(values.size()) +
                              " values, found " + std::to_string(w.size()));
      }
      for (std::size_t f = 0; f < w.size(); ++f) values[f] = parseNumber(w[f], name, lineno);
      addPoint(scan, m, values);
    }
  } else {
    const std::vector<unsigned char> data = readRest(in);
    const std::size_t need = skip_bytes + vertex->count * vertex->stride;
    if (vertex->stride == 0 || data.size() < need) {
      throw PointCloudError(name + ": PLY file truncated: vertex data needs " + std::to_string(need) + " bytes, found " +
                            std::to_string(data.size()));
    }
    const bool swap = (fmt == Fmt::kLE) != hostIsLittleEndian();
    decodeBinaryRecords(scan, vertex->fields, m, data.data() + skip_bytes, vertex->count, vertex->stride, swap);
  }
  finishScan(scan, m);
  return scan;
}

LidarScan readPcd(std::istream& in, const std::string& name) {
  std::vector<std::string> names, types;
  std::vector<std::size_t> sizes, counts;
  std::size_t width = 0, height = 1, points = 0;
  bool have_points = false, have_width = false;
  std::string data_kind;
  std::string line;
  std::size_t lines = 0;
  while (readHeaderLine(in, line, name)) {
    if (++lines > 1000) throw PointCloudError(name + ": PCD header has no DATA line");
    const auto w = splitWords(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string& key = w[0];
    const std::vector<std::string> args(w.begin() + 1, w.end());
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") names = args;
    else if (key == "SIZE") for (const auto& a : args) sizes.push_back(parseCount(a, name, "SIZE"));
    else if (key == "TYPE") types = args;
    else if (key == "COUNT") for (const auto& a : args) counts.push_back(parseCount(a, name, "COUNT"));
    else if (key == "WIDTH" && args.size() == 1) { width = parseCount(args[0], name, "WIDTH"); have_width = true; }
    else if (key == "HEIGHT" && args.size() == 1) height = parseCount(args[0], name, "HEIGHT");
    else if (key == "POINTS" && args.size() == 1) { points = parseCount(args[0], name, "POINTS"); have_points = true; }
    else if (key == "DATA" && args.size() == 1) { data_kind = args[0]; break; }
    else throw PointCloudError(name + ": unknown or malformed PCD header line '" + line + "'");
  }
  if (data_kind.empty()) throw PointCloudError(name + ": not a PCD file (no DATA line)");
  if (names.empty()) throw PointCloudError(name + ": PCD header has no FIELDS");
  if (counts.empty()) counts.assign(names.size(), 1);
  if (sizes.size() != names.size() || types.size() != names.size() || counts.size() != names.size()) {
    throw PointCloudError(name + ": PCD FIELDS, SIZE, TYPE and COUNT have different lengths");
  }
  if (!have_points) {
    if (!have_width) throw PointCloudError(name + ": PCD header has neither POINTS nor WIDTH");
    points = width * height;
  }
  std::vector<Field> fields;
  std::size_t stride = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (types[i].size() != 1) throw PointCloudError(name + ": bad PCD TYPE '" + types[i] + "'");
    if (counts[i] == 0) throw PointCloudError(name + ": PCD COUNT of '" + names[i] + "' is 0");
    Field f;
    f.name = names[i];
    f.type = pcdType(types[i][0], sizes[i], name);
    f.offset = stride;
    f.count = counts[i];
    stride += sizes[i] * counts[i];
    fields.push_back(f);
  }
  const FieldMap m = mapFields(fields, name);
  LidarScan scan;
  std::vector<double> values(fields.size());
  if (data_kind == "ascii") {
    std::size_t lineno = lines + 1;
    std::size_t tokens_per_point = 0;
    for (const auto& f : fields) tokens_per_point += f.count;
    for (std::size_t i = 0; i < points; ++i) {
      ++lineno;
      if (!std::getline(in, line)) {
        throw PointCloudError(name + ": PCD file truncated: " + std::to_string(i) + " of " + std::to_string(points) + " points");
      }
      const auto w = splitWords(line);
      if (w.size() != tokens_per_point) {
        throw PointCloudError(name + ": line " + std::to_string(lineno) + ": expected " + std::to_string(tokens_per_point) +
                              " values, found " + std::to_string(w.size()));
      }
      std::size_t t = 0;
      for (std::size_t f = 0; f < fields.size(); ++f) {
        values[f] = parseNumber(w[t], name, lineno);
        t += fields[f].count;
      }
      addPoint(scan, m, values);
    }
  } else if (data_kind == "binary") {
    const std::vector<unsigned char> data = readRest(in);
    if (data.size() < points * stride) {
      throw PointCloudError(name + ": PCD file truncated: data needs " + std::to_string(points * stride) +
                            " bytes, found " + std::to_string(data.size()));
    }
    decodeBinaryRecords(scan, fields, m, data.data(), points, stride, !hostIsLittleEndian());
  } else if (data_kind == "binary_compressed") {
    const std::vector<unsigned char> data = readRest(in);
    if (data.size() < 8) throw PointCloudError(name + ": PCD binary_compressed data too short");
    std::uint32_t csize = 0, usize = 0;
    std::memcpy(&csize, data.data(), 4);
    std::memcpy(&usize, data.data() + 4, 4);
    if (data.size() < 8 + static_cast<std::size_t>(csize) || usize != points * stride) {
      throw PointCloudError(name + ": PCD binary_compressed sizes do not match the header");
    }
    std::vector<unsigned char> raw(usize);
    if (usize > 0 && !lzfDecompress(data.data() + 8, csize, raw.data(), usize)) {
      throw PointCloudError(name + ": PCD binary_compressed data is corrupt");
    }
    // Field-major layout: all values of field 0, then field 1, ...
    std::size_t base = 0;
    std::vector<std::size_t> field_base(fields.size());
    for (std::size_t f = 0; f < fields.size(); ++f) {
      field_base[f] = base;
      base += points * scalarSize(fields[f].type) * fields[f].count;
    }
    scan.points.reserve(points);
    for (std::size_t i = 0; i < points; ++i) {
      for (std::size_t f = 0; f < fields.size(); ++f) {
        const std::size_t elem = scalarSize(fields[f].type) * fields[f].count;
        values[f] = readScalar(raw.data() + field_base[f] + i * elem, fields[f].type, !hostIsLittleEndian());
      }
      addPoint(scan, m, values);
    }
  } else {
    throw PointCloudError(name + ": unknown PCD DATA kind '" + data_kind + "'");
  }
  finishScan(scan, m);
  return scan;
}

LidarScan readPointCloudFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PointCloudError("cannot open point cloud file '" + path + "'");
  char magic[3] = {0, 0, 0};
  in.read(magic, 3);
  in.clear();
  in.seekg(0);
  if (std::string(magic, 3) == "ply") return readPly(in, path);
  return readPcd(in, path);
}

void writePly(std::ostream& out, const LidarScan& scan, bool binary) {
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment written by lion\n"
      << "element vertex " << scan.points.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\nproperty float intensity\n"
      << "property float time\nproperty ushort ring\nend_header\n";
  for (const LidarPoint& p : scan.points) {
    if (binary) {
      writeBinaryRecord(out, p);
    } else {
      out << fmtFloat(p.p_L.x()) << ' ' << fmtFloat(p.p_L.y()) << ' ' << fmtFloat(p.p_L.z()) << ' '
          << fmtFloat(p.intensity) << ' ' << fmtFloat(p.dt) << ' ' << p.ring << '\n';
    }
  }
}

void writePcd(std::ostream& out, const LidarScan& scan, bool binary) {
  out << "# .PCD v0.7 - written by lion\nVERSION 0.7\nFIELDS x y z intensity time ring\n"
      << "SIZE 4 4 4 4 4 2\nTYPE F F F F F U\nCOUNT 1 1 1 1 1 1\n"
      << "WIDTH " << scan.points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
      << "POINTS " << scan.points.size() << "\nDATA " << (binary ? "binary" : "ascii") << "\n";
  for (const LidarPoint& p : scan.points) {
    if (binary) {
      writeBinaryRecord(out, p);
    } else {
      out << fmtFloat(p.p_L.x()) << ' ' << fmtFloat(p.p_L.y()) << ' ' << fmtFloat(p.p_L.z()) << ' '
          << fmtFloat(p.intensity) << ' ' << fmtFloat(p.dt) << ' ' << p.ring << '\n';
    }
  }
}

void writePointCloudFile(const std::string& path, const LidarScan& scan, PointCloudFileFormat format) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw PointCloudError("cannot write point cloud file '" + path + "'");
  switch (format) {
    case PointCloudFileFormat::kPlyAscii: writePly(out, scan, false); break;
    case PointCloudFileFormat::kPlyBinary: writePly(out, scan, true); break;
    case PointCloudFileFormat::kPcdAscii: writePcd(out, scan, false); break;
    case PointCloudFileFormat::kPcdBinary: writePcd(out, scan, true); break;
  }
  out.flush();
  if (!out) throw PointCloudError("error while writing point cloud file '" + path + "'");
}

}  // namespace lion
