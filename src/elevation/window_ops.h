#pragma once
// Internal helpers shared by the grid snapshot, the filters and the traversability stage.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace rover_turn_assist::elevation::detail
{
/// Minimum over [x-r, x+r] (cropped) of a row of w values, by doubling spans: each pass is a
/// branch-free loop the compiler vectorises. pad and tmp are scratch.
inline void slidingMinRow(const float* in, int w, int r, float* out, std::vector<float>& pad, std::vector<float>& tmp)
{
  const float inf = std::numeric_limits<float>::infinity();
  const int k = 2 * r + 1, len = w + 2 * r;
  pad.assign(static_cast<std::size_t>(len), inf);
  tmp.resize(static_cast<std::size_t>(len));
  std::copy(in, in + w, pad.begin() + r);
  float* a = pad.data();
  float* b = tmp.data();
  int span = 1;  // a[i] = min of pad[i .. i+span)
  for (; 2 * span <= k; span *= 2)
  {
    const int n = len - 2 * span + 1;
    for (int i = 0; i < n; ++i)
      b[i] = std::min(a[i], a[i + span]);
    std::swap(a, b);
  }
  const int shift = k - span;  // [x, x+k) = [x, x+span) u [x+k-span, x+k)
  for (int x = 0; x < w; ++x)
    out[x] = std::min(a[x], a[x + shift]);
}

/// Square-window minimum of a w x h row-major layer into out (resized), the window cropped at
/// the border; NaN counts as +infinity (so an all-NaN window gives +infinity). Columns first by
/// van Herk / Gil-Werman on whole rows (three row passes whatever r), then rows by slidingMinRow.
/// The column pass runs one block of 2r+1 rows at a time and keeps two blocks (a window spans at
/// most two): its scratch stays in cache instead of two more layers streaming through memory.
inline void windowMin(const std::vector<float>& v, int w, int h, int r, std::vector<float>& out)
{
  const float inf = std::numeric_limits<float>::infinity();
  const int k = 2 * r + 1;
  const std::size_t W = static_cast<std::size_t>(w);
  const std::size_t block = static_cast<std::size_t>(std::min(k, h)) * W;
  // Scratch reused across calls: fresh pages cost more than the passes themselves.
  thread_local std::vector<float> fwd, bwd, row, pad, tmp;
  fwd.resize(2 * block);
  bwd.resize(2 * block);
  row.resize(W);
  // Row y of block y / k in fwd: minimum from the start of its block; in bwd: to the end of the
  // block (or of the layer).
  auto at = [&](std::vector<float>& a, int y) {
    return a.data() + static_cast<std::size_t>((y / k) % 2) * block + static_cast<std::size_t>(y % k) * W;
  };
  auto computeBlock = [&](int b) {
    const int y0 = b * k, y1 = std::min(h, y0 + k);
    for (int y = y0; y < y1; ++y)
    {
      const float* src = v.data() + y * W;
      float* f = at(fwd, y);
      if (y == y0)
        for (std::size_t x = 0; x < W; ++x)
          f[x] = src[x] == src[x] ? src[x] : inf;
      else
      {
        const float* prev = at(fwd, y - 1);
        for (std::size_t x = 0; x < W; ++x)
          f[x] = std::min(prev[x], src[x] == src[x] ? src[x] : inf);
      }
    }
    for (int y = y1 - 1; y >= y0; --y)
    {
      const float* src = v.data() + y * W;
      float* bk = at(bwd, y);
      if (y == y1 - 1)
        for (std::size_t x = 0; x < W; ++x)
          bk[x] = src[x] == src[x] ? src[x] : inf;
      else
      {
        const float* next = at(bwd, y + 1);
        for (std::size_t x = 0; x < W; ++x)
          bk[x] = std::min(next[x], src[x] == src[x] ? src[x] : inf);
      }
    }
  };
  out.resize(v.size());
  int computed = -1;  // the last block computed
  for (int y = 0; y < h; ++y)
  {
    // The cropped window [lo, hi] spans at most two blocks. Starting at row 0 it is a prefix
    // of block 0; within one block it ends at the block's or the layer's end.
    const int lo = y - r, hi = std::min(h - 1, y + r);
    while (computed < hi / k)
      computeBlock(++computed);
    if (lo < 0)
      std::copy_n(at(fwd, hi), W, row.begin());
    else if (lo / k == hi / k)
      std::copy_n(at(bwd, lo), W, row.begin());
    else
    {
      const float* b = at(bwd, lo);
      const float* f = at(fwd, hi);
      for (std::size_t x = 0; x < W; ++x)
        row[x] = std::min(b[x], f[x]);
    }
    slidingMinRow(row.data(), w, r, out.data() + y * W, pad, tmp);
  }
}

inline std::vector<float> windowMin(const std::vector<float>& v, int w, int h, int r)
{
  std::vector<float> out;
  windowMin(v, w, h, r, out);
  return out;
}
}  // namespace rover_turn_assist::elevation::detail
