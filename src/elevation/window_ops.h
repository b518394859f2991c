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
inline void windowMin(const std::vector<float>& v, int w, int h, int r, std::vector<float>& out)
{
  const float inf = std::numeric_limits<float>::infinity();
  const int k = 2 * r + 1;
  const std::size_t W = static_cast<std::size_t>(w);
  // Scratch reused across calls: fresh pages cost more than the passes themselves.
  thread_local std::vector<float> fwd, bwd, row, pad, tmp;
  fwd.resize(v.size());
  bwd.resize(v.size());
  row.resize(W);
  // fwd: minimum from the start of the row's block of k rows; bwd: to the end of the block
  // (or of the layer).
  for (int y = 0; y < h; ++y)
  {
    const float* src = v.data() + y * W;
    float* f = fwd.data() + y * W;
    if (y % k == 0)
      for (std::size_t x = 0; x < W; ++x)
        f[x] = src[x] == src[x] ? src[x] : inf;
    else
    {
      const float* prev = f - W;
      for (std::size_t x = 0; x < W; ++x)
        f[x] = std::min(prev[x], src[x] == src[x] ? src[x] : inf);
    }
  }
  for (int y = h - 1; y >= 0; --y)
  {
    const float* src = v.data() + y * W;
    float* b = bwd.data() + y * W;
    if (y == h - 1 || (y + 1) % k == 0)
      for (std::size_t x = 0; x < W; ++x)
        b[x] = src[x] == src[x] ? src[x] : inf;
    else
    {
      const float* next = b + W;
      for (std::size_t x = 0; x < W; ++x)
        b[x] = std::min(next[x], src[x] == src[x] ? src[x] : inf);
    }
  }
  out.resize(v.size());
  for (int y = 0; y < h; ++y)
  {
    // The cropped window [lo, hi] spans at most two blocks. Starting at row 0 it is a prefix
    // of block 0; within one block it ends at the block's or the layer's end.
    const int lo = y - r, hi = std::min(h - 1, y + r);
    if (lo < 0)
      std::copy_n(fwd.data() + hi * W, W, row.begin());
    else if (lo / k == hi / k)
      std::copy_n(bwd.data() + lo * W, W, row.begin());
    else
    {
      const float* b = bwd.data() + lo * W;
      const float* f = fwd.data() + hi * W;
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
