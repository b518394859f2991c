#pragma once
// Internal helpers shared by the grid snapshot and the traversability stage.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace rover_turn_assist::elevation::detail
{
/// Minimum over [i-r, i+r] (cropped) of a strided line, van Herk / Gil-Werman: three
/// comparisons per sample whatever the window size.
inline void slidingMinLine(const float* in, std::ptrdiff_t stride, int n, int r, float* out, std::vector<float>& g,
                           std::vector<float>& h)
{
  const int k = 2 * r + 1;
  g.resize(static_cast<std::size_t>(n));
  h.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    const float v = in[i * stride];
    g[static_cast<std::size_t>(i)] = (i % k == 0) ? v : std::min(g[static_cast<std::size_t>(i - 1)], v);
  }
  for (int i = n - 1; i >= 0; --i)
  {
    const float v = in[i * stride];
    h[static_cast<std::size_t>(i)] =
        (i == n - 1 || (i + 1) % k == 0) ? v : std::min(h[static_cast<std::size_t>(i + 1)], v);
  }
  for (int i = 0; i < n; ++i)
  {
    const int a = std::max(0, i - r), b = std::min(n - 1, i + r);
    out[i * stride] = std::min(h[static_cast<std::size_t>(a)], g[static_cast<std::size_t>(b)]);
  }
}

/// Square-window minimum of a w x h row-major layer; NaN counts as +infinity (so an all-NaN
/// window gives +infinity).
inline std::vector<float> windowMin(const std::vector<float>& v, int w, int h, int r)
{
  std::vector<float> tmp(v.size()), out(v.size()), gbuf, hbuf;
  for (std::size_t i = 0; i < v.size(); ++i)
    tmp[i] = v[i] == v[i] ? v[i] : std::numeric_limits<float>::infinity();
  for (int y = 0; y < h; ++y)
    slidingMinLine(tmp.data() + static_cast<std::size_t>(y) * w, 1, w, r, out.data() + static_cast<std::size_t>(y) * w,
                   gbuf, hbuf);
  for (int x = 0; x < w; ++x)
    slidingMinLine(out.data() + x, w, h, r, tmp.data() + x, gbuf, hbuf);
  return tmp;
}
}  // namespace rover_turn_assist::elevation::detail
