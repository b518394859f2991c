#pragma once
/// @file Plain data types of the URG-04LX driver: PP geometry, VV identity, II status, scans.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rover_turn_assist::scip
{
/// The PP reply (§8, §9). Steps count counter-clockwise (ROS +z); AFRT is straight ahead (+x).
struct SensorParameters
{
  std::string model;
  int dmin_mm = 0;   ///< smallest distance; smaller values are error codes
  int dmax_mm = 0;   ///< largest distance
  int ares = 0;      ///< steps per full turn
  int amin = 0;      ///< first measurable step
  int amax = 0;      ///< last measurable step
  int afrt = 0;      ///< front step
  int scan_rpm = 0;  ///< motor speed [rev/min]

  /// Angle between adjacent steps [rad].
  double angleIncrementRad() const;
  /// Angle of a step in the laser frame [rad], 0 = +x, counter-clockwise positive.
  double stepAngleRad(double step) const;
  /// Time between adjacent steps [s] (60 / (SCAN * ARES)).
  double stepTimeS() const;
  /// Time of one turn [s] (60 / SCAN).
  double scanPeriodS() const;
  /// @return true if the values are a usable geometry (positive, AMIN <= AFRT <= AMAX < ARES).
  bool plausible() const;
};

/// The VV reply.
struct VersionInfo
{
  std::string vendor;
  std::string product;
  std::string firmware;
  std::string protocol;
  std::string serial;
  bool serial_checksum_ok = true;  ///< false for the known firmware quirk (§13), which is tolerated
};

/// The II reply: every KEY:value pair, values as sent (TIME is hex on the URG-04LX).
struct StatusInfo
{
  std::map<std::string, std::string> fields;
  /// @return true if STAT reads "Sensor works well." (the URG-04LX's healthy state).
  bool sensorWorksWell() const;
};

/// What to measure: an MD/MS (streaming) or GD/GS (single) request.
struct ScanRequest
{
  int start_step = 44;
  int end_step = 725;
  int cluster = 1;        ///< 1..99; the sensor reports the minimum valid value of each group
  int interval = 0;       ///< MD/MS: scans skipped between transmitted ones (0..9)
  int scans = 0;          ///< MD/MS: scans to send, 0 = until stopped (0..99)
  bool two_char = false;  ///< MS/GS (12-bit, capped at 4095 mm) instead of MD/GD (18-bit)

  /// Number of values per scan: ceil((end - start + 1) / cluster).
  int valueCount() const;
  /// The command characters before the scan count (e.g. "MD0044072501" + interval).
  std::string streamPrefix() const;
};

/// One decoded scan message.
struct RawScan
{
  std::uint32_t timestamp_ms = 0;     ///< sensor clock at step 0, 24 bits
  std::vector<std::uint32_t> values;  ///< one per cluster group, from start_step on; < DMIN = code
  int start_step = 0;
  int cluster = 1;
  int remaining = 0;            ///< the echoed countdown (MD/MS), 0 when unlimited
  double host_receipt_s = 0.0;  ///< host clock when the reply's last line was read
};
}  // namespace rover_turn_assist::scip
