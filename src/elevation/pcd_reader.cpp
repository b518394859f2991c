#include "rover_turn_assist/elevation/pcd_reader.h"

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation
{
namespace
{
struct Field
{
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  ///< byte offset in a binary point
};

constexpr std::size_t MAX_POINTS = 200u * 1000u * 1000u;

std::vector<std::string> split(const std::string& line)
{
  std::istringstream is(line);
  std::vector<std::string> t;
  std::string s;
  while (is >> s)
    t.push_back(s);
  return t;
}

long toLong(const std::string& s, const std::string& what, const std::string& name)
{
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || end == s.c_str() || *end != '\0')
    throw DataError(name + ": bad number '" + s + "' in " + what);
  return v;
}

double readBinary(const unsigned char* p, const Field& f)
{
  switch (f.type)
  {
    case 'F':
      if (f.size == 4)
      {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      }
      else
      {
        double v;
        std::memcpy(&v, p, 8);
        return v;
      }
    case 'I':
      switch (f.size)
      {
        case 1: return static_cast<std::int8_t>(p[0]);
        case 2: {
          std::int16_t v;
          std::memcpy(&v, p, 2);
          return v;
        }
        case 4: {
          std::int32_t v;
          std::memcpy(&v, p, 4);
          return v;
        }
        default: {
          std::int64_t v;
          std::memcpy(&v, p, 8);
          return static_cast<double>(v);
        }
      }
    default:
      switch (f.size)
      {
        case 1: return p[0];
        case 2: {
          std::uint16_t v;
          std::memcpy(&v, p, 2);
          return v;
        }
        case 4: {
          std::uint32_t v;
          std::memcpy(&v, p, 4);
          return v;
        }
        default: {
          std::uint64_t v;
          std::memcpy(&v, p, 8);
          return static_cast<double>(v);
        }
      }
  }
}
}  // namespace

std::vector<Point3f> parsePcd(const std::string& bytes, const std::string& name)
{
  if (bytes.empty())
    throw DataError(name + ": empty file");
  std::vector<Field> fields;
  std::vector<std::string> sizes, types, counts;
  long width = -1, height = 1, points = -1;
  std::string data_kind;
  std::size_t pos = 0;
  while (data_kind.empty())
  {
    if (pos >= bytes.size())
      throw DataError(name + ": header ends before the DATA line");
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos)
      eol = bytes.size();
    std::string line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    const auto tok = split(line);
    if (tok.empty() || tok[0][0] == '#')
      continue;
    const std::string& key = tok[0];
    const std::vector<std::string> rest(tok.begin() + 1, tok.end());
    if (key == "VERSION" || key == "VIEWPOINT")
      continue;
    if (key == "FIELDS" || key == "COLUMNS")
    {
      fields.clear();
      for (const auto& r : rest)
        fields.push_back(Field{r});
    }
    else if (key == "SIZE")
      sizes = rest;
    else if (key == "TYPE")
      types = rest;
    else if (key == "COUNT")
      counts = rest;
    else if (key == "WIDTH" && rest.size() == 1)
      width = toLong(rest[0], "WIDTH", name);
    else if (key == "HEIGHT" && rest.size() == 1)
      height = toLong(rest[0], "HEIGHT", name);
    else if (key == "POINTS" && rest.size() == 1)
      points = toLong(rest[0], "POINTS", name);
    else if (key == "DATA" && rest.size() == 1)
      data_kind = rest[0];
    else
      throw DataError(name + ": unexpected header line '" + line.substr(0, 60) + "'");
  }
  if (fields.empty())
    throw DataError(name + ": no FIELDS line");
  if (sizes.size() != fields.size() || types.size() != fields.size())
    throw DataError(name + ": SIZE and TYPE must list one entry per field");
  if (!counts.empty() && counts.size() != fields.size())
    throw DataError(name + ": COUNT must list one entry per field");
  if (width < 0 || height < 0)
    throw DataError(name + ": WIDTH/HEIGHT missing or negative");
  if (points < 0)
    points = width * height;
  if (static_cast<std::size_t>(points) > MAX_POINTS ||
      (height > 0 && width > static_cast<long>(MAX_POINTS) / std::max(height, 1L)))
    throw DataError(name + ": POINTS = " + std::to_string(points) + " is too large");
  if (points != width * height)
    throw DataError(name + ": POINTS " + std::to_string(points) + " != WIDTH x HEIGHT");
  std::size_t point_bytes = 0;
  int values_per_point = 0;
  int ix = -1, iy = -1, iz = -1;
  for (std::size_t i = 0; i < fields.size(); ++i)
  {
    Field& f = fields[i];
    f.size = static_cast<int>(toLong(sizes[i], "SIZE", name));
    if (types[i].size() != 1)
      throw DataError(name + ": bad TYPE '" + types[i] + "'");
    f.type = types[i][0];
    f.count = counts.empty() ? 1 : static_cast<int>(toLong(counts[i], "COUNT", name));
    const bool ok_type =
        (f.type == 'F' && (f.size == 4 || f.size == 8)) ||
        ((f.type == 'I' || f.type == 'U') && (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8));
    if (!ok_type)
      throw DataError(name + ": field '" + f.name + "' has unsupported TYPE " + types[i] + " SIZE " + sizes[i]);
    if (f.count < 1 || f.count > 4096)
      throw DataError(name + ": field '" + f.name + "' has bad COUNT");
    f.offset = point_bytes;
    point_bytes += static_cast<std::size_t>(f.size) * f.count;
    values_per_point += f.count;
    if (f.name == "x" && f.count == 1)
      ix = static_cast<int>(i);
    if (f.name == "y" && f.count == 1)
      iy = static_cast<int>(i);
    if (f.name == "z" && f.count == 1)
      iz = static_cast<int>(i);
  }
  if (ix < 0 || iy < 0 || iz < 0)
    throw DataError(name + ": fields x, y and z are required");

  std::vector<Point3f> out;
  const std::size_t n = static_cast<std::size_t>(points);
  if (data_kind == "binary")
  {
    if (pos > bytes.size() || (bytes.size() - pos) / point_bytes < n)
      throw DataError(name + ": binary data truncated (" + std::to_string(n) + " points of " +
                      std::to_string(point_bytes) + " bytes expected)");
    out.resize(n);
    const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + pos;
    for (std::size_t i = 0; i < n; ++i)
    {
      const unsigned char* p = base + i * point_bytes;
      out[i].x = static_cast<float>(
          readBinary(p + fields[static_cast<std::size_t>(ix)].offset, fields[static_cast<std::size_t>(ix)]));
      out[i].y = static_cast<float>(
          readBinary(p + fields[static_cast<std::size_t>(iy)].offset, fields[static_cast<std::size_t>(iy)]));
      out[i].z = static_cast<float>(
          readBinary(p + fields[static_cast<std::size_t>(iz)].offset, fields[static_cast<std::size_t>(iz)]));
    }
  }
  else if (data_kind == "ascii")
  {
    // Value index of x, y, z within a line.
    int vx = 0, vy = 0, vz = 0, v = 0;
    for (std::size_t i = 0; i < fields.size(); ++i)
    {
      if (static_cast<int>(i) == ix)
        vx = v;
      if (static_cast<int>(i) == iy)
        vy = v;
      if (static_cast<int>(i) == iz)
        vz = v;
      v += fields[i].count;
    }
    out.reserve(std::min<std::size_t>(n, bytes.size() / 2 + 1));
    std::size_t line_no = 0;
    std::vector<double> vals(static_cast<std::size_t>(values_per_point));
    while (out.size() < n)
    {
      if (pos >= bytes.size())
        throw DataError(name + ": ascii data ends after " + std::to_string(out.size()) + " of " + std::to_string(n) +
                        " points");
      std::size_t eol = bytes.find('\n', pos);
      if (eol == std::string::npos)
        eol = bytes.size();
      const std::string line = bytes.substr(pos, eol - pos);
      pos = eol + 1;
      ++line_no;
      const auto tok = split(line);
      if (tok.empty())
        continue;
      if (tok.size() != vals.size())
        throw DataError(name + ": data line " + std::to_string(line_no) + " has " + std::to_string(tok.size()) +
                        " values, expected " + std::to_string(vals.size()));
      for (std::size_t k = 0; k < tok.size(); ++k)
      {
        char* end = nullptr;
        vals[k] = std::strtod(tok[k].c_str(), &end);
        if (end == tok[k].c_str() || *end != '\0')
          throw DataError(name + ": data line " + std::to_string(line_no) + ": bad number '" + tok[k].substr(0, 40) +
                          "'");
      }
      out.push_back(Point3f{static_cast<float>(vals[static_cast<std::size_t>(vx)]),
                            static_cast<float>(vals[static_cast<std::size_t>(vy)]),
                            static_cast<float>(vals[static_cast<std::size_t>(vz)])});
    }
  }
  else
    throw DataError(name + ": DATA " + data_kind + " is not supported (use ascii or binary)");
  return out;
}

std::vector<Point3f> loadPcd(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw DataError(path + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad())
    throw DataError(path + ": read error");
  return parsePcd(ss.str(), path);
}
}  // namespace rover_turn_assist::elevation
