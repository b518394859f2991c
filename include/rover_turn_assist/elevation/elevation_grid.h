#pragma once
/// @file The accumulating elevation grid: thesis binning, optional inverse-variance fusion of
/// successive sweeps, Pfaff classes, and a circular buffer that follows the robot.
#include <cmath>
#include <cstdint>
#include <vector>

#include "rover_turn_assist/elevation/elevation_map.h"
#include "rover_turn_assist/elevation/traversability.h"

namespace rover_turn_assist::elevation
{
/// A point in the map frame [m].
struct Point3f
{
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
};

/// Binning, fusion and classification settings (YAML section elevation_mapper, see docs/elevation.md).
struct GridConfig
{
  double resolution_m = 0.01;  ///< cell edge (thesis: 1 cm)
  double length_x_m = 8.0;     ///< map extent along x (node; the CLI sizes the grid from the cloud)
  double length_y_m = 8.0;
  bool fuse_sweeps = false;            ///< false: each sweep replaces the map (thesis); true: inverse-variance fusion
  double mahalanobis_threshold = 2.5;  ///< gate |z - h| / sigma for fusion (elevation_mapping)
  double point_noise_m = 0.028;        ///< height noise of one point (URG-04LX range noise, libpointmatcher model)
  double min_variance_m2 = 9.0e-6;     ///< clamp of the estimate variance
  double max_variance_m2 = 9.0e-4;
  double multi_height_noise_m2 = 9.0e-6;  ///< added to a cell whose new sweep fails the gate
  double vertical_spread_m = 0.10;        ///< tau: max - min above this (and the variance test) -> not from above
  double vertical_std_m = 0.03;           ///< point-height standard deviation above which a spread cell is vertical
  double interval_join_m = 0.10;          ///< sorted heights closer than this form one interval
  double gap_clearance_m = 0.5;           ///< a gap taller than this is an overhang (rover height + margin)
  double overhang_search_m =
      0.10;  ///< a cell floating more than gap_clearance above the floor this close to a GAP cell is one too
  /// Fusion: a remembered or driven-over cell whose horizontal uncertainty relative to the rover
  /// (grown by the odometry since it was measured or driven over) exceeds this is forgotten.
  double max_remembered_sigma_m = 0.10;
  std::size_t max_cells = 16u * 1024u * 1024u;  ///< refuse grids larger than this (memory guard)

  /// @throw ConfigError naming the first bad field.
  void validate() const;
};

/// The odometry now (nav_msgs/Odometry): the pose in the map frame and the variances its dead
/// reckoning has accumulated since it started. The growth of their standard deviations between
/// two instants is the uncertainty of the motion in between (dead reckoning's errors, scale and
/// heading bias, are systematic: they add up linearly with the distance driven).
struct OdometrySample
{
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  double position_var_m2 = 0.0;  ///< larger of the x and y variances
  double yaw_var_rad2 = 0.0;
};

/// What happened to the points of one integrate() call.
struct BinningStats
{
  std::size_t accepted = 0;
  std::size_t non_finite = 0;  ///< NaN or infinite coordinates (skipped)
  std::size_t outside = 0;     ///< outside the grid (skipped)
  std::size_t cells_updated = 0;
  std::size_t cells_rejected = 0;    ///< fusion: sweep mean failed the Mahalanobis gate (lower than the estimate)
  std::size_t cells_overridden = 0;  ///< fusion: sweep mean above the gate, replaced the estimate
};

/// Per-cell statistics in a circular buffer. Not thread-safe.
class ElevationGrid
{
public:
  /// A grid of config.length_x_m x length_y_m centred near (center_x_m, center_y_m); the origin
  /// is a multiple of the resolution so cells keep their place when the grid moves.
  /// @throw ConfigError if the configuration is invalid or the grid exceeds max_cells.
  ElevationGrid(const GridConfig& config, double center_x_m, double center_y_m);
  /// A grid with an explicit geometry (config.length_* are ignored). @throw ConfigError
  ElevationGrid(const GridConfig& config, const GridGeometry& geometry);

  /// Bin one sweep (points in the map frame). Replace mode: cells hit by the sweep get the
  /// thesis average of its points, every other cell becomes empty. Fusion mode: the sweep's cell
  /// mean (variance point_noise^2 / n) is fused into the estimate (its variance grown by the
  /// motion since, see motionVariance) if |difference| / sqrt(both variances) passes the gate;
  /// a mean above the gate replaces the
  /// estimate (something appeared, or the remembered cell drifted: the obstacle wins), one below
  /// it grows the estimate's variance. Cells beyond max_remembered_sigma_m start afresh.
  /// Non-finite and outside points are skipped and counted.
  BinningStats integrate(const std::vector<Point3f>& points);

  /// The odometry's latest pose and accumulated variances, which age every remembered cell.
  /// Variances lower than the previous sample mean the odometry restarted (its frame jumped):
  /// everything remembered is forgotten. Non-finite samples are ignored. @return false then.
  bool updateOdometry(const OdometrySample& odometry);
  /// Fusion mode: the cells under footprint placed at the latest odometry pose were driven over
  /// (the rover stands there). Each keeps how far inside the footprint it lies; toMap() counts
  /// it while that inset exceeds its grown horizontal uncertainty. No-op in replace mode.
  void markDrivenOver(const RobotBox& footprint);
  /// Horizontal variance [m^2] of a cell at (x, y) stamped with the odometry's standard
  /// deviations then: (growth of the position sigma since)^2 + (growth of the heading sigma
  /// since x the distance to the rover now)^2 (a heading error swings far cells more).
  double motionVariance(double x_m, double y_m, float position_sigma_then, float yaw_sigma_then) const;

  /// Move the grid so that (x, y) [m] is near its centre. Kept cells are not copied; cells
  /// that leave are cleared, cells that enter are empty. Cost O(cells that change).
  void moveTo(double center_x_m, double center_y_m);
  /// Change the gate, noise and class thresholds and keep the data. resolution, lengths and
  /// fuse_sweeps must be unchanged. @throw ConfigError if they differ or a value is invalid.
  void updateThresholds(const GridConfig& config);
  /// Forget everything.
  void clear();

  GridGeometry geometry() const;
  const GridConfig& config() const { return config_; }
  /// Unwrapped snapshot with layers mean, variance, count, min, max, estimate_variance,
  /// gap_floor, ceiling, class, elevation, motion_variance and knowledge (see elevation_map.h;
  /// knowledge: MEASURED for the last sweep's cells, in fusion mode REMEMBERED for earlier ones
  /// and DRIVEN_OVER where driving over is the newer evidence, else NEVER_SEEN). Fusion: remembered
  /// cells beyond max_remembered_sigma_m are left out; estimate_variance includes the motion
  /// variance (a horizontal error on a slope up to 45 deg is as large in height). A cell whose points all
  /// float more than gap_clearance above the lowest floor within overhang_search_m, next to a
  /// cell with a seen gap, becomes GAP too (the laser sees a bar's face and the floor under it
  /// in different cells).
  ElevationMap toMap() const;

private:
  void allocate();
  void resetCell(std::size_t s);
  std::size_t storageIndex(int cx, int cy) const;
  void classifySweepCell(const float* z_sorted, std::size_t n, float& gap_floor, float& ceiling,
                         std::int8_t& cls) const;
  /// Called by toMap() when a cell has class GAP.
  void inferOverhangs(ElevationMap& map) const;

  GridConfig config_;
  GridGeometry geometry_;
  int offset_x_ = 0;  ///< storage column of cell column 0
  int offset_y_ = 0;
  /// Everything about one cell in one cache line: a sweep touches scattered cells, so one
  /// miss per cell instead of one per layer.
  struct alignas(64) Cell
  {
    double pts_mean = 0.0;  ///< Welford accumulators of the point heights
    double pts_m2 = 0.0;
    float h = NAN, est_var = NAN, min = NAN, max = NAN, gap_floor = NAN, ceiling = NAN;
    std::uint32_t count = 0;
    float seen_pos_sigma = 0.0f, seen_yaw_sigma = 0.0f;  ///< odometry sigmas when last measured
    float drove_pos_sigma = NAN, drove_yaw_sigma = NAN;  ///< odometry sigmas when last driven over, NaN = never
    std::uint16_t drove_inset_mm = 0;                    ///< how far inside the footprint it lay then
    std::int8_t cls = -1;                                ///< CellClass, -1 = empty
    bool measured_now = false;                           ///< in the last sweep
  };
  static_assert(sizeof(Cell) == 64, "one cache line per cell");
  /// A point of the sweep by its cell (storage index).
  struct CellPoint
  {
    std::uint32_t cell;
    float z;
  };
  /// A kept cell's knowledge now and the motion variance of that evidence; height_motion_var is
  /// the motion variance of its heights, NaN if they are forgotten or it has none.
  Knowledge knowledgeOf(const Cell& c, double x_m, double y_m, double& motion_var, double& height_motion_var) const;

  OdometrySample odometry_;
  float pos_sigma_ = 0.0f, yaw_sigma_ = 0.0f;  ///< the odometry's standard deviations now (as cells store them)
  std::vector<Cell> cells_;                    ///< replace mode: only the cells in last_touched_ are current
  std::vector<std::uint32_t> last_touched_;    ///< the last sweep's cells, ascending
  /// Sweep scratch, sized by the largest sweep so far.
  std::vector<CellPoint> points_, points_tmp_;
  std::vector<float> cell_z_;
};
}  // namespace rover_turn_assist::elevation
