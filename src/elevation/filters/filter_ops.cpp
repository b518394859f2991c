// The filters' shared row loops and parameter readers (filter_ops.h).
#include <string>

#include "filter_ops.h"
#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::elevation::filter_ops
{
namespace
{
RTA_ROW_LOOP int finiteCountRow(const float* row, int w)
{
  int n = 0;
  for (int x = 0; x < w; ++x)
    n += finite(row[x]);
  return n;
}

RTA_ROW_LOOP void weightedRowsRow(const float* const* rows, const float* k, int n, bool box, int w,
                                  float* __restrict out)
{
  if (n == 3)
  {
    const float* __restrict a = rows[0], * __restrict b = rows[1], * __restrict c = rows[2];
    if (box)
      for (int x = 0; x < w; ++x)
        out[x] = a[x] + b[x] + c[x];
    else
      for (int x = 0; x < w; ++x)
        out[x] = k[0] * a[x] + k[1] * b[x] + k[2] * c[x];
    return;
  }
  if (n == 5)
  {
    const float* __restrict a = rows[0], * __restrict b = rows[1], * __restrict c = rows[2], * __restrict d = rows[3], * __restrict e = rows[4];
    if (box)
      for (int x = 0; x < w; ++x)
        out[x] = a[x] + b[x] + c[x] + d[x] + e[x];
    else
      for (int x = 0; x < w; ++x)
        out[x] = k[0] * a[x] + k[1] * b[x] + k[2] * c[x] + k[3] * d[x] + k[4] * e[x];
    return;
  }
  std::fill(out, out + w, 0.0f);
  for (int t = 0; t < n; ++t)
  {
    const float* __restrict in = rows[t];
    const float kk = k[t];
    if (box)
      for (int x = 0; x < w; ++x)
        out[x] += in[x];
    else
      for (int x = 0; x < w; ++x)
        out[x] += kk * in[x];
  }
}
}  // namespace

int finiteCount(const float* row, int w) { return finiteCountRow(row, w); }

void weightedRows(const float* const* rows, const float* k, int n, bool box, int w, float* __restrict out)
{
  weightedRowsRow(rows, k, n, box, w, out);
}

void checkSize(const GridGeometry& g, const std::vector<float>& v, const char* what)
{
  if (v.size() != g.cells())
    throw DataError(std::string("filter input '") + what + "' has " + std::to_string(v.size()) + " cells, the grid " +
                    std::to_string(g.cells()));
}

EdgeHandling edgeParam(const ParamMap& p)
{
  return p.getString("edge_handling", "inside", {"inside", "empty"}) == "empty" ? EdgeHandling::EMPTY
                                                                                : EdgeHandling::INSIDE;
}

int oddSizeParam(const ParamMap& p, const char* key, long def)
{
  const long size = p.getInt(key, def, 3, 51);
  if (size % 2 == 0)
    throw ConfigError(p.context() + ": parameter '" + key + "' = " + std::to_string(size) + " must be odd");
  return static_cast<int>(size);
}
}  // namespace rover_turn_assist::elevation::filter_ops
