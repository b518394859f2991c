#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/config.h"
#include "rover_turn_assist/elevation/filters.h"
#include "../../../src/elevation/window_ops.h"  // internal: windowMin

using namespace rover_turn_assist;
using namespace rover_turn_assist::elevation;

namespace
{
const float NaN = std::nanf("");

ElevationMap randomMap(int w, int h, unsigned seed)
{
  GridGeometry g;
  g.resolution_m = 0.01;
  g.width = w;
  g.height = h;
  ElevationMap m(g);
  auto& e = m.add(layer::ELEVATION);
  auto& v = m.add(layer::VARIANCE);
  auto& c = m.add(layer::COUNT);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(-0.2f, 0.5f);
  for (std::size_t i = 0; i < e.size(); ++i)
  {
    e[i] = d(rng);
    v[i] = 1e-3f;
    c[i] = 5.0f;
  }
  return m;
}

cv::Mat toMat(const ElevationMap& m, const std::vector<float>& v)
{
  return cv::Mat(m.geometry().height, m.geometry().width, CV_32FC1, const_cast<float*>(v.data())).clone();
}

/// Max |ours - opencv| over the cells whose window lies inside the map.
double interiorError(const ElevationMap& m, const std::vector<float>& ours, const cv::Mat& ref, int r)
{
  double err = 0.0;
  for (int y = r; y < m.geometry().height - r; ++y)
    for (int x = r; x < m.geometry().width - r; ++x)
      err = std::max(err, static_cast<double>(std::fabs(ours[static_cast<std::size_t>(y) * m.geometry().width + x] -
                                                        ref.at<float>(y, x))));
  return err;
}

std::unique_ptr<MapFilter> make(const std::string& type, const ParamMap& p = ParamMap())
{
  auto f = builtinFilters().create(type);
  f->configure(p);
  return f;
}

std::vector<float> run(const MapFilter& f, const ElevationMap& m)
{
  std::vector<float> out;
  f.apply(m, m.layer(layer::ELEVATION), out);
  return out;
}

ParamMap params(std::initializer_list<std::pair<std::string, ParamMap::Value>> kv)
{
  ParamMap p("test");
  for (const auto& e : kv)
    p.set(e.first, e.second);
  return p;
}
}  // namespace

TEST(Filters, MeanMatchesOpenCvBlur)
{
  const ElevationMap m = randomMap(37, 23, 1);
  for (long size : {3L, 5L})
  {
    const auto out = run(*make("mean", params({{"size", size}})), m);
    cv::Mat ref;
    cv::blur(toMat(m, m.layer(layer::ELEVATION)), ref, cv::Size(size, size));
    EXPECT_LT(interiorError(m, out, ref, static_cast<int>(size / 2)), 1e-5) << size;
  }
}

TEST(Filters, MedianMatchesOpenCvMedianBlur)
{
  const ElevationMap m = randomMap(41, 29, 2);
  for (long size : {3L, 5L})
  {
    const auto out = run(*make("median", params({{"size", size}})), m);
    cv::Mat ref;
    cv::medianBlur(toMat(m, m.layer(layer::ELEVATION)), ref, static_cast<int>(size));
    EXPECT_EQ(interiorError(m, out, ref, static_cast<int>(size / 2)), 0.0) << size;
  }
}

TEST(Filters, ConvolutionMatchesOpenCvFilter2DWithTheThesisKernel)
{
  const ElevationMap m = randomMap(30, 31, 3);
  const auto out = run(*make("convolution"), m);
  const cv::Mat kernel = (cv::Mat_<float>(3, 3) << 0.25f, 0.5f, 0.25f, 0.5f, 1.0f, 0.5f, 0.25f, 0.5f, 0.25f) / 4.0f;
  cv::Mat ref;
  cv::filter2D(toMat(m, m.layer(layer::ELEVATION)), ref, CV_32F, kernel);
  EXPECT_LT(interiorError(m, out, ref, 1), 1e-5);
}

TEST(Filters, WeightedConvolutionWithEqualVariancesIsTheThesisKernel)
{
  const ElevationMap m = randomMap(25, 19, 4);
  const auto out = run(*make("weighted_convolution"), m);
  const cv::Mat kernel = (cv::Mat_<float>(3, 3) << 1, 2, 1, 2, 4, 2, 1, 2, 1) / 16.0f;
  cv::Mat ref;
  cv::filter2D(toMat(m, m.layer(layer::ELEVATION)), ref, CV_32F, kernel);
  EXPECT_LT(interiorError(m, out, ref, 1), 1e-5);
}

TEST(Filters, WeightedConvolutionHandComputedWithVariancesAndNaN)
{
  GridGeometry g;
  g.width = 3;
  g.height = 3;
  ElevationMap m(g);
  // Row-major, row 0 = lowest y.
  m.add(layer::ELEVATION) = {0.0f, 0.0f, 0.0f, 0.0f, 0.1f, 1.0f, NaN, 0.0f, 0.0f};
  m.add(layer::VARIANCE) = {1e-4f, 1e-4f, 1e-4f, 1e-4f, 1e-4f, 1e-2f, 1e-4f, 1e-4f, 0.0f};
  auto out = run(*make("weighted_convolution", params({{"min_variance_m2", 1e-4}})), m);
  // Centre: w = k / var; k = 1 centre, 1/2 edge neighbours, 1/4 corners; the NaN corner drops
  // out and the zero variance is floored at 1e-4.
  const double w_c = 1.0 / 1e-4, w_e = 0.5 / 1e-4, w_hi = 0.5 / 1e-2, w_k = 0.25 / 1e-4;
  const double num = w_c * 0.1 + w_hi * 1.0;
  const double den = w_c + 3 * w_e + w_hi + 3 * w_k;
  EXPECT_NEAR(out[4], num / den, 1e-6);
  EXPECT_TRUE(std::isnan(out[6]));
}

TEST(Filters, MeanIsNanAwareAndHonoursTheEdgePolicy)
{
  GridGeometry g;
  g.width = 4;
  g.height = 3;
  ElevationMap m(g);
  m.add(layer::ELEVATION) = {1, 2, 3, 4, 5, NaN, 7, 8, 9, 10, 11, 12};
  auto out = run(*make("mean"), m);
  EXPECT_TRUE(std::isnan(out[5]));
  // Cell (2,1) = 7: neighbours 2,3,4,8,10,11,12 + itself, the NaN excluded.
  EXPECT_NEAR(out[6], (2 + 3 + 4 + 7 + 8 + 10 + 11 + 12) / 8.0, 1e-6);
  // Corner (0,0): window cropped to 1, 2, 5 (NaN dropped).
  EXPECT_NEAR(out[0], (1 + 2 + 5) / 3.0, 1e-6);
  out = run(*make("mean", params({{"edge_handling", std::string("empty")}})), m);
  EXPECT_TRUE(std::isnan(out[0]));
  EXPECT_NEAR(out[6], (2 + 3 + 4 + 7 + 8 + 10 + 11 + 12) / 8.0, 1e-6);
}

TEST(Filters, MedianIsNanAware)
{
  GridGeometry g;
  g.width = 3;
  g.height = 3;
  ElevationMap m(g);
  m.add(layer::ELEVATION) = {5, 1, NaN, 9, 2, 8, 3, NaN, 4};
  const auto out = run(*make("median"), m);
  // Seven finite values 1 2 3 4 5 8 9 -> 4.
  EXPECT_FLOAT_EQ(out[4], 4.0f);
  EXPECT_TRUE(std::isnan(out[2]));
  // Corner (0,0): 5, 1, 9, 2 -> mean of 2 and 5.
  EXPECT_FLOAT_EQ(out[0], 3.5f);
}

TEST(Filters, SpikeMedianReplacesPulsesButKeepsEdges)
{
  GridGeometry g;
  g.width = 9;
  g.height = 9;
  ElevationMap m(g);
  auto& e = m.add(layer::ELEVATION, 0.0f);
  for (int y = 0; y < 9; ++y)
    for (int x = 5; x < 9; ++x)
      e[static_cast<std::size_t>(y) * 9 + x] = 0.2f;  // a box edge at x = 5
  e[2 * 9 + 2] = 0.5f;                                // a pulse
  const auto out = run(*make("spike_median_5x5"), m);
  EXPECT_FLOAT_EQ(out[2 * 9 + 2], 0.0f);  // the mean of the other 24 (all floor)
  for (int y = 0; y < 9; ++y)
    for (int x = 4; x < 9; ++x)
      EXPECT_FLOAT_EQ(out[static_cast<std::size_t>(y) * 9 + x], e[static_cast<std::size_t>(y) * 9 + x]);
}

TEST(Filters, CertaintyCorrectsUncertainPhantomsAndLeavesCertainCells)
{
  GridGeometry g;
  g.width = 5;
  g.height = 5;
  ElevationMap m(g);
  auto& e = m.add(layer::ELEVATION, 0.0f);
  auto& c = m.add(layer::COUNT, 10.0f);
  m.add(layer::VARIANCE, 1e-4f);
  for (int y = 0; y < 5; ++y)
    e[static_cast<std::size_t>(y) * 5 + 4] = 0.3f;  // box face at x = 4
  e[2 * 5 + 2] = 0.15f;                             // phantom between floor and box, one point
  c[2 * 5 + 2] = 1.0f;
  e[0] = NaN;  // a hole with two certain neighbours: not enough to fill
  c[0] = 0.0f;
  e[1 * 5 + 1] = NaN;  // surrounded by certain cells: filled
  c[1 * 5 + 1] = 0.0f;
  const auto out = run(*make("certainty"), m);
  EXPECT_FLOAT_EQ(out[2 * 5 + 2], 0.0f);
  EXPECT_TRUE(std::isnan(out[0]));
  EXPECT_NEAR(out[1 * 5 + 1], 0.0f, 1e-6);
  for (int y = 0; y < 5; ++y)
  {
    EXPECT_FLOAT_EQ(out[static_cast<std::size_t>(y) * 5 + 4], 0.3f);
    EXPECT_FLOAT_EQ(out[static_cast<std::size_t>(y) * 5 + 3], 0.0f);
  }
}

TEST(Filters, FillHolesFillsSmallEnclosedHolesInFloat)
{
  GridGeometry g;
  g.resolution_m = 0.01;
  g.width = 12;
  g.height = 10;
  ElevationMap m(g);
  auto& e = m.add(layer::ELEVATION);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 12; ++x)
      e[static_cast<std::size_t>(y) * 12 + x] = 0.1234567f + 0.001f * x;
  auto hole = [&](int x, int y) { e[static_cast<std::size_t>(y) * 12 + x] = NaN; };
  hole(3, 3);
  hole(4, 3);  // 2-cell hole
  for (int y = 5; y < 9; ++y)
    for (int x = 6; x < 11; ++x)
      hole(x, y);  // 20-cell hole
  hole(0, 9);      // touches the border: unexplored, not a hole
  const auto out = run(*make("fill_holes", params({{"max_hole_area_m2", 0.0010}})), m);  // 10 cells at 1 cm
  // Filled from the rim: between the neighbours' heights, not quantised to 8 bits.
  const float a = out[3 * 12 + 3], b = out[3 * 12 + 4];
  EXPECT_GT(a, 0.1234567f + 0.001f * 1.5f);
  EXPECT_LT(a, 0.1234567f + 0.001f * 4.5f);
  EXPECT_NEAR(a, 0.1234567f + 0.003f, 0.0015f);
  EXPECT_NEAR(b, 0.1234567f + 0.004f, 0.0015f);
  EXPECT_TRUE(std::isnan(out[6 * 12 + 8]));
  EXPECT_TRUE(std::isnan(out[9 * 12 + 0]));
}

TEST(FilterChain, RejectsBadConfigurationsNamingTheFilter)
{
  auto expectError = [](const std::vector<FilterSpec>& specs, const std::string& needle) {
    try
    {
      FilterChain chain(specs);
      ADD_FAILURE() << "no error for " << needle;
    }
    catch (const ConfigError& e)
    {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError({{"a", "gaussian", ParamMap()}}, "unknown filter type 'gaussian'");
  expectError({{"a", "mean", ParamMap()}, {"a", "median", ParamMap()}}, "duplicate filter name 'a'");
  expectError({{"smooth", "mean", params({{"radius", 2L}})}}, "filter 'smooth' (mean): parameter 'radius' is unknown");
  expectError({{"smooth", "mean", params({{"size", 4L}})}}, "'size' = 4 must be odd");
  expectError({{"w", "weighted_convolution", params({{"variance_layer", std::string("count")}})}}, "variance_layer");
  expectError({{"s", "spike_median_5x5", params({{"ratio", std::string("half")}})}}, "must be a number");
}

TEST(FilterChain, AppliesInOrderAndLoadsTheDefaultChain)
{
  ElevationMap m = randomMap(20, 20, 5);
  FilterChain empty;
  empty.apply(m);
  EXPECT_EQ(m.layer(layer::FILTERED), m.layer(layer::ELEVATION));
  FilterChain chain({{"a", "median", ParamMap()}, {"b", "mean", ParamMap()}});
  chain.apply(m);
  std::vector<float> med, expected;
  medianFilter(m.geometry(), m.layer(layer::ELEVATION), 3, EdgeHandling::INSIDE, med);
  separableWeightedFilter(m.geometry(), med, {}, {1, 1, 1}, EdgeHandling::INSIDE, expected);
  EXPECT_EQ(m.layer(layer::FILTERED), expected);

  const auto specs = loadFilterChainFile(std::string(RTA_SOURCE_DIR) + "/config/elevation_filters.yaml");
  ASSERT_GE(specs.size(), 2u);
  FilterChain def(specs);
  EXPECT_EQ(def.size(), specs.size());
  def.apply(m);
  EXPECT_EQ(m.layer(layer::FILTERED).size(), m.geometry().cells());
}

// ---------------------------------------------------------------------------------------------
// The fast filters against direct per-cell definitions, on maps with unknown cells, full and
// empty rows and spikes, with both edge policies.
namespace
{
/// A map like a sweep's: rows that are empty, full or partly known; a floor with spikes.
ElevationMap sweepLikeMap(std::mt19937& rng)
{
  GridGeometry g;
  g.width = 1 + static_cast<int>(rng() % 40);
  g.height = 1 + static_cast<int>(rng() % 40);
  ElevationMap m(g);
  auto& e = m.add(layer::ELEVATION);
  auto& var = m.add(layer::VARIANCE);
  auto& est = m.add(layer::ESTIMATE_VARIANCE);
  auto& count = m.add(layer::COUNT);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int y = 0; y < g.height; ++y)
  {
    const float row_kind = u(rng);
    const float p_unknown = row_kind < 0.15f ? 1.0f : row_kind < 0.5f ? 0.0f : 0.8f * u(rng);
    for (int x = 0; x < g.width; ++x)
    {
      const std::size_t i = static_cast<std::size_t>(y) * g.width + x;
      e[i] = u(rng) < p_unknown ? NaN : (u(rng) < 0.1f ? 0.1f + 0.4f * u(rng) : 0.02f * u(rng));
      var[i] = u(rng) < 0.1f ? NaN : (u(rng) < 0.2f ? 0.0f : 1e-3f * u(rng));
      est[i] = 1e-5f + 1e-4f * u(rng);
      count[i] = std::isnan(e[i]) ? 0.0f : static_cast<float>(1 + rng() % 6);
    }
  }
  return m;
}

struct Window
{
  int x0, x1, y0, y1;  ///< cropped to the map
  bool leaves;         ///< the full window leaves the map
};

Window window(const GridGeometry& g, int x, int y, int r)
{
  return {std::max(0, x - r), std::min(g.width - 1, x + r), std::max(0, y - r), std::min(g.height - 1, y + r),
          x < r || y < r || x >= g.width - r || y >= g.height - r};
}

/// sum k(i) k(j) a v / sum k(i) k(j) a over the finite neighbours, in double.
float referenceWeighted(const ElevationMap& m, const std::vector<float>& a, const std::vector<float>& k,
                        EdgeHandling edge, int x, int y)
{
  const auto& g = m.geometry();
  const auto& v = m.layer(layer::ELEVATION);
  const int r = static_cast<int>(k.size() / 2);
  const Window win = window(g, x, y, r);
  if (!std::isfinite(v[static_cast<std::size_t>(y) * g.width + x]) || (edge == EdgeHandling::EMPTY && win.leaves))
    return NaN;
  double num = 0.0, den = 0.0;
  for (int j = win.y0; j <= win.y1; ++j)
    for (int i = win.x0; i <= win.x1; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(j) * g.width + i;
      const double ai = a.empty() ? 1.0 : a[c];
      if (!std::isfinite(v[c]) || !std::isfinite(ai))
        continue;
      const double kk =
          static_cast<double>(k[static_cast<std::size_t>(i - x + r)]) * k[static_cast<std::size_t>(j - y + r)];
      num += kk * ai * v[c];
      den += kk * ai;
    }
  return den > 0.0 ? static_cast<float>(num / den) : NaN;
}

float medianOfSorted(std::vector<float> s)
{
  if (s.empty())
    return NaN;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  return n % 2 ? s[n / 2] : 0.5f * (s[n / 2 - 1] + s[n / 2]);
}

float referenceMedian(const ElevationMap& m, int size, EdgeHandling edge, int x, int y)
{
  const auto& g = m.geometry();
  const auto& v = m.layer(layer::ELEVATION);
  const Window win = window(g, x, y, size / 2);
  if (!std::isfinite(v[static_cast<std::size_t>(y) * g.width + x]) || (edge == EdgeHandling::EMPTY && win.leaves))
    return NaN;
  std::vector<float> s;
  for (int j = win.y0; j <= win.y1; ++j)
    for (int i = win.x0; i <= win.x1; ++i)
      if (std::isfinite(v[static_cast<std::size_t>(j) * g.width + i]))
        s.push_back(v[static_cast<std::size_t>(j) * g.width + i]);
  return medianOfSorted(s);
}

/// Cai's rule as documented: the 5x5 window without the centre, heights above its minimum.
float referenceSpike(const ElevationMap& m, double ratio, double min_spike_m, int min_neighbours, int x, int y)
{
  const auto& g = m.geometry();
  const auto& v = m.layer(layer::ELEVATION);
  const float c = v[static_cast<std::size_t>(y) * g.width + x];
  if (!std::isfinite(c))
    return c;
  const Window win = window(g, x, y, 2);
  double sum = 0.0, low = c;
  int n = 0;
  for (int j = win.y0; j <= win.y1; ++j)
    for (int i = win.x0; i <= win.x1; ++i)
    {
      const float q = v[static_cast<std::size_t>(j) * g.width + i];
      if ((i == x && j == y) || !std::isfinite(q))
        continue;
      sum += q;
      low = std::min<double>(low, q);
      ++n;
    }
  if (n < min_neighbours)
    return c;
  const double rel_c = c - low, rel_sum = sum - n * low + rel_c;
  return rel_c > min_spike_m && rel_c > ratio * rel_sum ? static_cast<float>(sum / n) : c;
}

struct CasParams
{
  int size = 3;
  float min_count = 3.0f, ratio = 0.5f, min_deviation_m = 0.05f, k_sigma = 3.0f;
  bool fill = true;
  int min_fill = 5, min_certain = 5;
};

/// The CAS-style rule as documented (certain = known with count >= min_count).
float referenceCertainty(const ElevationMap& m, const CasParams& p, int x, int y)
{
  const auto& g = m.geometry();
  const auto& v = m.layer(layer::ELEVATION);
  const auto& count = m.layer(layer::COUNT);
  const auto& var = m.layer(layer::VARIANCE);
  const std::size_t c = static_cast<std::size_t>(y) * g.width + x;
  const Window win = window(g, x, y, p.size / 2);
  std::vector<float> heights;
  double csum = 0.0, whsum = 0.0;
  for (int j = win.y0; j <= win.y1; ++j)
    for (int i = win.x0; i <= win.x1; ++i)
    {
      const std::size_t k = static_cast<std::size_t>(j) * g.width + i;
      if (k == c || !std::isfinite(v[k]) || count[k] < p.min_count)
        continue;
      heights.push_back(v[k]);
      csum += count[k];
      whsum += static_cast<double>(count[k]) * v[k];
    }
  const int n = static_cast<int>(heights.size());
  const int scale = p.size * p.size - 1;
  if (!std::isfinite(v[c]))
    return p.fill && n >= p.min_fill * scale / 8 ? static_cast<float>(whsum / csum) : v[c];
  if (n < p.min_certain * scale / 8)
    return v[c];
  const float c_avg = static_cast<float>(csum / n);
  if (count[c] >= p.ratio * c_avg && count[c] >= p.min_count)
    return v[c];
  const float med = medianOfSorted(heights);
  const float sigma = std::isfinite(var[c]) ? std::sqrt(std::max(var[c], 0.0f)) : 0.0f;
  return std::fabs(v[c] - med) > std::max(p.k_sigma * sigma, p.min_deviation_m) ? med : v[c];
}

/// Cells (x, y) where ours differs from the reference by more than tol x (1 + |reference|)
/// or in being unknown.
int mismatches(const ElevationMap& m, const std::vector<float>& ours, const std::function<float(int, int)>& ref,
               double tol)
{
  int bad = 0;
  for (int y = 0; y < m.geometry().height; ++y)
    for (int x = 0; x < m.geometry().width; ++x)
    {
      const float a = ours[static_cast<std::size_t>(y) * m.geometry().width + x], b = ref(x, y);
      const bool same =
          std::isnan(a) ? std::isnan(b) : !std::isnan(b) && std::fabs(a - b) <= tol * (1.0 + std::fabs(b));
      bad += !same;
    }
  return bad;
}
}  // namespace

TEST(Filters, FastWindowFiltersMatchTheirDefinitionsOnSparseMaps)
{
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial)
  {
    const ElevationMap m = sweepLikeMap(rng);
    for (const std::string edge_name : {"inside", "empty"})
    {
      const EdgeHandling edge = edge_name == "empty" ? EdgeHandling::EMPTY : EdgeHandling::INSIDE;
      const std::string where = "trial " + std::to_string(trial) + " " + edge_name;
      for (long size : {3L, 5L, 11L})
      {
        const auto out = run(*make("mean", params({{"size", size}, {"edge_handling", edge_name}})), m);
        const std::vector<float> box(static_cast<std::size_t>(size), 1.0f);
        EXPECT_EQ(mismatches(
                      m, out, [&](int x, int y) { return referenceWeighted(m, {}, box, edge, x, y); }, 1e-5),
                  0)
            << where << " mean " << size;
      }
      for (long size : {3L, 5L})
      {
        const auto out = run(*make("median", params({{"size", size}, {"edge_handling", edge_name}})), m);
        EXPECT_EQ(
            mismatches(
                m, out, [&](int x, int y) { return referenceMedian(m, static_cast<int>(size), edge, x, y); }, 0.0),
            0)
            << where << " median " << size;
      }
      const std::vector<float> thesis{0.5f, 1.0f, 0.5f};
      auto out = run(*make("convolution", params({{"edge_handling", edge_name}})), m);
      EXPECT_EQ(mismatches(
                    m, out, [&](int x, int y) { return referenceWeighted(m, {}, thesis, edge, x, y); }, 1e-5),
                0)
          << where << " convolution";
      for (const std::string& var_layer : {layer::VARIANCE, layer::ESTIMATE_VARIANCE})
      {
        out =
            run(*make("weighted_convolution",
                      params({{"edge_handling", edge_name}, {"variance_layer", var_layer}, {"min_variance_m2", 1e-4}})),
                m);
        std::vector<float> a;
        for (float s : m.layer(var_layer))
          a.push_back(1.0f / std::max(std::isfinite(s) ? s : 1e-4f, 1e-4f));
        EXPECT_EQ(mismatches(
                      m, out, [&](int x, int y) { return referenceWeighted(m, a, thesis, edge, x, y); }, 1e-5),
                  0)
            << where << " weighted_convolution " << var_layer;
      }
    }
    const std::string where = "trial " + std::to_string(trial);
    auto out = run(*make("spike_median_5x5"), m);
    EXPECT_EQ(mismatches(
                  m, out, [&](int x, int y) { return referenceSpike(m, 0.5, 0.03, 8, x, y); }, 0.0),
              0)
        << where;
    out = run(*make("spike_median_5x5", params({{"ratio", 0.1}, {"min_spike_m", 0.0}, {"min_neighbours", 3L}})), m);
    EXPECT_EQ(mismatches(
                  m, out, [&](int x, int y) { return referenceSpike(m, 0.1, 0.0, 3, x, y); }, 0.0),
              0)
        << where;
    out = run(*make("certainty"), m);
    EXPECT_EQ(mismatches(
                  m, out, [&](int x, int y) { return referenceCertainty(m, CasParams{}, x, y); }, 0.0),
              0)
        << where;
    CasParams wide;
    wide.size = 5;
    wide.min_count = 2.0f;
    wide.ratio = 0.8f;
    wide.fill = false;
    wide.min_certain = 3;
    out = run(
        *make(
            "certainty",
            params({{"size", 5L}, {"min_count", 2L}, {"ratio", 0.8}, {"fill", false}, {"min_certain_neighbours", 3L}})),
        m);
    EXPECT_EQ(mismatches(
                  m, out, [&](int x, int y) { return referenceCertainty(m, wide, x, y); }, 0.0),
              0)
        << where;
  }
}

TEST(WindowOps, WindowMinMatchesBruteForceUpToEveryBorder)
{
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial)
  {
    const int w = 1 + static_cast<int>(rng() % 40), h = 1 + static_cast<int>(rng() % 40);
    const int r = static_cast<int>(rng() % 13);
    std::vector<float> v(static_cast<std::size_t>(w) * h);
    for (auto& q : v)
      q = rng() % 4 == 0 ? NaN : u(rng);
    const std::vector<float> out = detail::windowMin(v, w, h, r);
    int bad = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
      {
        float low = std::numeric_limits<float>::infinity();
        for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j)
          for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i)
            if (!std::isnan(v[static_cast<std::size_t>(j) * w + i]))
              low = std::min(low, v[static_cast<std::size_t>(j) * w + i]);
        bad += out[static_cast<std::size_t>(y) * w + x] != low;
      }
    EXPECT_EQ(bad, 0) << w << " x " << h << " r " << r;
  }
}
